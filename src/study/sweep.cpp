#include "pantosim/study/sweep.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

#include <fmt/format.h>

#include "pantosim/study/run_case.hpp"
#include "pantosim/task_team.hpp"

namespace pantosim {

namespace {

/// Most values one --vary may give (a guard against a mistyped step such as 1e-9).
constexpr long kMaxVaryValues = 100000;

constexpr const char* kVaryGrammar =
    "KEY=START:STOP:STEP (inclusive, numbers) or KEY=V1,V2,... (TOML values)";

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

[[noreturn]] void bad_vary(std::string_view text, const std::string& why) {
  throw InputError("--vary", std::string(text), fmt::format("{}; expected {}", why, kVaryGrammar));
}

/// The whole of `s` as a finite double, or false.
bool parse_number(std::string_view s, double& out) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(out);
}

/// Split `s` at `sep` where it is not inside a TOML string, array or inline table.
std::vector<std::string_view> split_top_level(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  int depth = 0;
  char quote = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    if (quote != 0) {
      if (ch == '\\' && quote == '"') {
        ++i;  // skip the escaped character
      } else if (ch == quote) {
        quote = 0;
      }
    } else if (ch == '"' || ch == '\'') {
      quote = ch;
    } else if (ch == '[' || ch == '{') {
      ++depth;
    } else if (ch == ']' || ch == '}') {
      --depth;
    } else if (ch == sep && depth == 0) {
      parts.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  }
  parts.push_back(s.substr(start));
  return parts;
}

/// A range value as TOML text: 15 significant digits drop the rounding noise of start + i step
/// (0.1 + 2 x 0.1 prints as 0.3); integers print without a point, so integer keys accept them.
std::string range_value(double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  return fmt::format("{:.15g}", v);
}

/// Run one grid point; its statistics or its error.
void run_point(const CaseSource& source, SweepPoint& point) {
  try {
    Case c = load_case(source, point.overrides);
    // A sweep's parallelism is its points: each runs on one thread, whatever run.threads says
    // (the results are the same bit for bit, docs/fe-model.md "Threads"). Teams of points run
    // at once would bind their helpers to the same CPUs, and a sweep on an executor cannot
    // know how many of its points run at once.
    c.run.threads = 1;
    point.statistics = run_case(c).statistics;
  } catch (const std::exception& e) {
    point.statistics.clear();
    point.error = e.what();
    if (point.error.empty()) point.error = "unknown error";
  }
}

}  // namespace

Vary parse_vary(std::string_view text) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos) bad_vary(text, "no '='");
  Vary vary;
  vary.key = std::string(trim(text.substr(0, eq)));
  if (vary.key.empty()) bad_vary(text, "empty key");
  const std::string_view rhs = trim(text.substr(eq + 1));
  if (rhs.empty()) bad_vary(text, "no values");

  const std::vector<std::string_view> range = split_top_level(rhs, ':');
  if (range.size() > 1) {
    // START:STOP:STEP
    double start = 0.0, stop = 0.0, step = 0.0;
    if (range.size() != 3 || !parse_number(range[0], start) || !parse_number(range[1], stop) ||
        !parse_number(range[2], step)) {
      bad_vary(text, "a range needs three finite numbers START:STOP:STEP");
    }
    if (step == 0.0) bad_vary(text, "the step is zero");
    // Number of steps: values never pass STOP, which is included when the range reaches it
    // to within rounding (1e-9 of a step).
    const double span = (stop - start) / step;
    if (span < -1e-9) bad_vary(text, "the range is empty (the step points away from STOP)");
    const double last = std::floor(span + 1e-9);
    if (last + 1 > static_cast<double>(kMaxVaryValues)) {
      bad_vary(text, fmt::format("the range has more than {} values", kMaxVaryValues));
    }
    const long num_values = static_cast<long>(last) + 1;
    for (long i = 0; i < num_values; ++i) {
      vary.values.push_back(range_value(start + static_cast<double>(i) * step));
    }
    return vary;
  }

  // V1,V2,...
  for (std::string_view v : split_top_level(rhs, ',')) {
    v = trim(v);
    if (v.empty()) bad_vary(text, "an empty value in the list");
    vary.values.emplace_back(v);
  }
  if (static_cast<long>(vary.values.size()) > kMaxVaryValues) {
    bad_vary(text, fmt::format("the list has more than {} values", kMaxVaryValues));
  }
  return vary;
}

std::vector<std::vector<Override>> sweep_grid(const std::vector<Vary>& vary) {
  // The axes: each non-zipped Vary, and the zipped ones together where the first stands.
  std::vector<std::vector<std::size_t>> axes;
  int zip_axis = -1;
  for (std::size_t k = 0; k < vary.size(); ++k) {
    const char* option = vary[k].zip ? "--zip" : "--vary";
    if (vary[k].values.empty()) throw InputError(option, vary[k].key, "at least one value");
    for (std::size_t j = 0; j < k; ++j) {
      if (vary[j].key == vary[k].key)
        throw InputError(option, vary[k].key, "each key at most once");
    }
    if (!vary[k].zip) {
      axes.push_back({k});
    } else if (zip_axis < 0) {
      zip_axis = static_cast<int>(axes.size());
      axes.push_back({k});
    } else {
      const std::size_t first = axes[static_cast<std::size_t>(zip_axis)].front();
      if (vary[k].values.size() != vary[first].values.size()) {
        throw InputError("--zip", fmt::format("{} ({} values)", vary[k].key, vary[k].values.size()),
                         fmt::format("every zipped key needs as many values as {} ({})",
                                     vary[first].key, vary[first].values.size()));
      }
      axes[static_cast<std::size_t>(zip_axis)].push_back(k);
    }
  }
  std::size_t num_points = 1;
  for (const std::vector<std::size_t>& axis : axes) {
    num_points *= vary[axis.front()].values.size();
    if (num_points > static_cast<std::size_t>(kMaxVaryValues)) {
      throw InputError("--vary", fmt::format("{} keys", vary.size()),
                       fmt::format("a grid of at most {} points", kMaxVaryValues));
    }
  }
  std::vector<std::vector<Override>> grid(num_points);
  for (std::size_t i = 0; i < num_points; ++i) {
    std::size_t rest = i;
    grid[i].resize(vary.size());
    for (std::size_t a = axes.size(); a-- > 0;) {
      const std::size_t length = vary[axes[a].front()].values.size();
      const std::size_t position = rest % length;
      for (std::size_t k : axes[a]) grid[i][k] = Override{vary[k].key, vary[k].values[position]};
      rest /= length;
    }
  }
  return grid;
}

std::vector<SweepPoint> sweep(const CaseSource& source, const std::vector<Vary>& vary, int threads,
                              const std::function<void(int, int)>& progress,
                              const SweepResume& resume) {
  if (threads < 0) {
    throw InputError("threads", fmt::format("{}", threads), "0 (all cores) or a count >= 1");
  }
  std::vector<std::vector<Override>> grid = sweep_grid(vary);
  const std::size_t num_points = grid.size();
  if (!resume.known.empty() && resume.known.size() != num_points) {
    throw InputError("known points", fmt::format("{}", resume.known.size()),
                     fmt::format("none or one per grid point ({})", num_points));
  }
  // Known points are copied; the others are queued in grid order.
  std::vector<SweepPoint> points(num_points);
  std::vector<std::size_t> queue;
  for (std::size_t i = 0; i < num_points; ++i) {
    if (!resume.known.empty() && resume.known[i])
      points[i] = *resume.known[i];
    else
      queue.push_back(i);
    points[i].overrides = std::move(grid[i]);
  }

  // Worker pool: each worker takes the next unclaimed point. Each point is computed alone from
  // its own inputs, so neither the thread count nor the order of completion changes a result.
  const int total = static_cast<int>(num_points);
  const int num_known = static_cast<int>(num_points - queue.size());
  // 0: every CPU the process may run on (its affinity set, as taskset or a container gives it).
  int num_workers = threads > 0 ? threads : TaskTeam::available_cpus();
  num_workers = std::max(1, std::min(num_workers, static_cast<int>(queue.size())));
  if (queue.empty()) num_workers = 0;

  std::mutex mutex;
  std::condition_variable changed;
  std::mutex finished_mutex;  // serialises resume.finished
  std::size_t next = 0;
  int done = num_known;
  bool stop = false;  // set when a callback throws: the workers finish early
  std::exception_ptr failure;
  auto worker = [&] {
    for (;;) {
      std::size_t i = 0;
      {
        std::lock_guard lock(mutex);
        if (stop || next == queue.size()) return;
        i = queue[next++];
      }
      run_point(source, points[i]);
      if (resume.finished) {
        std::lock_guard serial(finished_mutex);
        try {
          resume.finished(i, points[i]);
        } catch (...) {
          std::lock_guard lock(mutex);
          if (!failure) failure = std::current_exception();
          stop = true;
        }
      }
      {
        std::lock_guard lock(mutex);
        ++done;
      }
      changed.notify_one();
    }
  };

  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(num_workers));
  try {
    for (int t = 0; t < num_workers; ++t) pool.emplace_back(worker);
  } catch (const std::system_error&) {
    // Fewer threads than asked: the ones running take every point; with none, give up.
    if (pool.empty()) throw;
  }

  // The calling thread reports progress while the workers run. A stopped sweep ends when every
  // started point has finished (the workers then leave; `done` stops growing).
  {
    std::unique_lock lock(mutex);
    int reported = num_known;
    bool first = reported > 0;  // report the known points before waiting for the first new one
    while (reported < total && !stop) {
      if (!first) changed.wait(lock, [&] { return done > reported || stop; });
      first = false;
      if (stop) break;
      reported = done;
      if (progress) {
        lock.unlock();
        std::exception_ptr thrown;
        try {
          progress(reported, total);
        } catch (...) {
          thrown = std::current_exception();
        }
        lock.lock();
        if (thrown) {
          if (!failure) failure = thrown;
          stop = true;
        }
      }
    }
  }
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return points;
}

std::vector<SweepSpread> sweep_spread(const std::vector<Vary>& vary,
                                      const std::vector<SweepPoint>& points,
                                      const std::string& key) {
  std::size_t at = vary.size();
  for (std::size_t i = 0; i < vary.size(); ++i) {
    if (vary[i].key == key) at = i;
  }
  if (at == vary.size()) {
    std::string keys;
    for (const Vary& v : vary) keys += (keys.empty() ? "" : ", ") + v.key;
    throw InputError("--spread", key, "must be one of the swept keys: " + keys);
  }
  // Groups: the other keys' values, in the order they first appear.
  std::vector<std::vector<Override>> groups;
  std::vector<std::vector<const SweepPoint*>> members;
  for (const SweepPoint& p : points) {
    std::vector<Override> group;
    for (std::size_t i = 0; i < p.overrides.size(); ++i) {
      if (i != at) group.push_back(p.overrides[i]);
    }
    std::size_t g = 0;
    for (; g < groups.size(); ++g) {
      bool same = groups[g].size() == group.size();
      for (std::size_t i = 0; same && i < group.size(); ++i)
        same = groups[g][i].key == group[i].key && groups[g][i].value == group[i].value;
      if (same) break;
    }
    if (g == groups.size()) {
      groups.push_back(group);
      members.emplace_back();
    }
    members[g].push_back(&p);
  }
  const auto spread = [](std::string name, std::vector<double> v) {
    SpreadStatistic s;
    s.name = std::move(name);
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    const auto quantile = [&v](double q) {
      const double r = q * static_cast<double>(v.size() - 1);
      const std::size_t lo = static_cast<std::size_t>(std::floor(r));
      const std::size_t hi = std::min(lo + 1, v.size() - 1);
      return v[lo] + (r - static_cast<double>(lo)) * (v[hi] - v[lo]);
    };
    double sum = 0.0;
    for (double x : v) sum += x;
    s.mean = sum / static_cast<double>(v.size());
    double ss = 0.0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.std = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
    s.min = v.front();
    s.max = v.back();
    s.p05 = quantile(0.05);
    s.median = quantile(0.5);
    s.p95 = quantile(0.95);
    return s;
  };
  std::vector<SweepSpread> out;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::size_t num_pantographs = 0;
    for (const SweepPoint* p : members[g])
      num_pantographs = std::max(num_pantographs, p->statistics.size());
    for (std::size_t k = 0; k < std::max<std::size_t>(num_pantographs, 1); ++k) {
      SweepSpread r;
      r.group = groups[g];
      r.pantograph = static_cast<int>(k);
      std::vector<double> max, min, mean, std, variation, loss;
      for (const SweepPoint* p : members[g]) {
        if (!p->error.empty() || k >= p->statistics.size()) {
          ++r.num_failed;
          continue;
        }
        const ContactStatistics& c = p->statistics[k];
        ++r.num_points;
        max.push_back(c.max);
        min.push_back(c.min);
        mean.push_back(c.mean);
        std.push_back(c.std);
        variation.push_back(c.percent_variation);
        loss.push_back(c.loss_fraction);
      }
      r.statistics = {spread("max_n", max),
                      spread("min_n", min),
                      spread("mean_n", mean),
                      spread("std_n", std),
                      spread("percent_variation", variation),
                      spread("loss_fraction", loss)};
      out.push_back(std::move(r));
    }
  }
  return out;
}

}  // namespace pantosim
