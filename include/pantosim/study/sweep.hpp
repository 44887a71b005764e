#pragma once
/// \file
/// Parameter sweeps: a grid over any case keys, run in parallel, results in grid order.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pantosim/analysis/contact_statistics.hpp"
#include "pantosim/case/case.hpp"

namespace pantosim {

/// One swept key and its values (TOML value text each).
struct Vary {
  std::string key;                  ///< case key, e.g. "run.speed_kmh"
  std::vector<std::string> values;  ///< e.g. {"150", "175", "200"}
  /// true: stepped together with the other zipped keys (--zip), value i with value i, as one
  /// axis of the grid; false: an axis of its own (--vary).
  bool zip = false;
};

/// Parse "KEY=START:STOP:STEP" (STOP included when the steps reach it; never passed) or "KEY=V1,V2,...".
/// Throws InputError naming the --vary text when it is malformed or the range is empty.
Vary parse_vary(std::string_view text);

/// One grid point: its overrides and, after the run, its statistics or its error.
struct SweepPoint {
  std::vector<Override> overrides;            ///< one per Vary, in Vary order
  std::vector<ContactStatistics> statistics;  ///< per pantograph; empty on error
  std::string error;  ///< message of the InputError/SimulationError, or empty
};

/// The overrides of every grid point (one per Vary, in Vary order): every non-zipped Vary is an
/// axis, and the zipped ones together are one axis where the first of them stands; first axis
/// slowest (odometer order: the last axis turns fastest). The points sweep() runs, in its
/// order. Throws InputError for a Vary without values, a key given twice, zipped keys of
/// different lengths or a grid of more than 100000 points.
std::vector<std::vector<Override>> sweep_grid(const std::vector<Vary>& vary);

/// Recording and resuming a sweep (pantosim sweep --out DIR --resume, docs/robustness.md).
struct SweepResume {
  /// Results already known, by grid index (empty, or one entry per grid point): a point with a
  /// value is not run and is returned as given (its overrides replaced by the grid's).
  std::vector<std::optional<SweepPoint>> known;
  /// Called once for each point that ran, as soon as it has finished, with its grid index.
  /// Calls come from worker threads but never two at once. An exception thrown here stops the
  /// sweep (running points finish, no new one starts) and sweep() rethrows it.
  std::function<void(std::size_t, const SweepPoint&)> finished;
};

/// The full grid (sweep_grid()), each point run with `threads` workers (0 = all cores: every
/// CPU of the process's affinity set, TaskTeam::available_cpus()). Each point runs on one thread
/// whatever its run.threads (the same results bit for bit): the sweep's parallelism is its
/// points.
/// Points are independent; results are in grid order and do not depend on `threads`, nor on
/// which points came from `resume.known`. `progress` is called with (points done, points total)
/// from the calling thread, known points counting as done.
std::vector<SweepPoint> sweep(const CaseSource& source, const std::vector<Vary>& vary,
                              int threads = 0, const std::function<void(int, int)>& progress = {},
                              const SweepResume& resume = {});

/// One statistic's spread over the points of a group: how many ran, mean, sample standard
/// deviation, extremes and the 5th, 50th and 95th percentiles (linear interpolation between
/// order statistics, as NumPy's default).
struct SpreadStatistic {
  std::string name;  ///< "max_n", "min_n", "mean_n", "std_n", "percent_variation", "loss_fraction"
  double mean = 0.0;
  double std = 0.0;  ///< sample standard deviation (n - 1); 0 for one point
  double min = 0.0;
  double p05 = 0.0;
  double median = 0.0;
  double p95 = 0.0;
  double max = 0.0;
};

/// The spread of every statistic of one pantograph over the values of one swept key (a Monte
/// Carlo sweep over a seed), for one combination of the other swept keys.
struct SweepSpread {
  std::vector<Override> group;  ///< the other keys' values (Vary order, without `key`)
  int pantograph = 0;           ///< 0-based
  int num_points = 0;           ///< points of the group that ran
  int num_failed = 0;           ///< points of the group that failed (left out)
  std::vector<SpreadStatistic> statistics;
};

/// The spread over swept key `key` of each statistic, per group of the other keys and per
/// pantograph, in grid order of the groups. Throws InputError ("--spread") when `key` is not
/// swept.
std::vector<SweepSpread> sweep_spread(const std::vector<Vary>& vary,
                                      const std::vector<SweepPoint>& points,
                                      const std::string& key);

}  // namespace pantosim
