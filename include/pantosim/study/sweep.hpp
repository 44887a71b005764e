#pragma once
/// \file
/// Parameter sweeps: a grid over any case keys, run in parallel, results in grid order.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "pantosim/analysis/contact_statistics.hpp"
#include "pantosim/io/case.hpp"

namespace pantosim {

/// One swept key and its values (TOML value text each).
struct Vary {
  std::string key;                    ///< case key, e.g. "run.speed_kmh"
  std::vector<std::string> values;    ///< e.g. {"150", "175", "200"}
};

/// Parse "KEY=START:STOP:STEP" (STOP included when the steps reach it; never passed) or "KEY=V1,V2,...".
/// Throws InputError naming the --vary text when it is malformed or the range is empty.
Vary parse_vary(std::string_view text);

/// One grid point: its overrides and, after the run, its statistics or its error.
struct SweepPoint {
  std::vector<Override> overrides;    ///< one per Vary, in Vary order
  std::vector<ContactStatistics> statistics;  ///< per pantograph; empty on error
  std::string error;                  ///< message of the InputError/SimulationError, or empty
};

/// The full grid (first Vary slowest), each point run with `threads` workers (0 = all cores).
/// Points are independent; results are in grid order and do not depend on `threads`.
/// `progress` is called with (points done, points total) from the calling thread's view.
std::vector<SweepPoint> sweep(const CaseSource& source, const std::vector<Vary>& vary,
                              int threads = 0,
                              const std::function<void(int, int)>& progress = {});

}  // namespace pantosim
