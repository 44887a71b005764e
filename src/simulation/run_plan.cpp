#include "pantosim/simulation/run_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "pantosim/error.hpp"

namespace pantosim {
namespace {

constexpr double kKmh = 3.6;  // (km/h) per (m/s), for messages

[[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& valid) {
  throw InputError(key, value, valid);
}

// A duration the program computed (not one the user typed): six significant digits, so that
// 4.114800000000001 s reads 4.1148 s.
std::string format_duration(double seconds) { return fmt::format("{:.6g}", seconds); }

}  // namespace

RunPlan validate_run(const CatenaryModel& model, const RunConfig& run, std::size_t num_pantographs,
                     const TimeStepCheck& check_time_step) {
  if (num_pantographs == 0)
    fail("pantographs", "[]", "give at least one pantograph ([[pantographs]])");
  RunPlan plan;
  const double L = model.length;
  plan.length = L;
  if (!(std::isfinite(run.speed) && run.speed > 0.0)) {
    fail("run.speed_kmh", format_value(run.speed * kKmh), "must be a finite speed > 0 km/h");
  }
  if (!(run.start_position >= 0.0 && run.start_position < L)) {
    fail("run.start_m", format_value(run.start_position),
         fmt::format("must lie on the line, 0 <= start_m < {} m", format_value(L)));
  }
  const double end = std::isnan(run.end_position) ? L : run.end_position;
  if (!(end > run.start_position && end <= L)) {
    fail("run.end_m", format_value(end),
         fmt::format("must lie after start_m ({} m) and on the line (<= {} m)",
                     format_value(run.start_position), format_value(L)));
  }
  plan.end_position = end;
  const double duration = (end - run.start_position) / run.speed;
  plan.duration = duration;
  if (!(std::isfinite(run.time_step) && run.time_step > 0.0 && run.time_step <= duration)) {
    fail("run.time_step_s", format_value(run.time_step),
         fmt::format("must be > 0 and no longer than the run ({} s)", format_duration(duration)));
  }
  if (check_time_step) check_time_step(run.time_step);
  if (!(run.output_interval >= 0.0 && std::isfinite(run.output_interval))) {
    fail("run.output_interval_s", format_value(run.output_interval),
         "must be >= 0 (0 = every step)");
  }
  // The step count is checked as a double: a tiny step can give more steps than a long holds.
  const double steps = std::ceil(duration / run.time_step - 1e-9);
  if (!(steps <= 500'000'000.0)) {
    fail("run.time_step_s", format_value(run.time_step),
         fmt::format("gives {:.3g} steps; at most 5e8 steps per run", steps));
  }
  plan.num_steps = static_cast<long>(steps);
  if (run.output_interval > 0.0) {
    const double ratio = run.output_interval / run.time_step;
    if (!(ratio <= 1e15)) {
      fail("run.output_interval_s", format_value(run.output_interval),
           fmt::format("must be at most 1e15 steps of time_step_s ({} s)",
                       format_value(run.time_step)));
    }
    plan.output_stride = std::max(1L, std::lround(ratio));
    if (std::abs(ratio - static_cast<double>(plan.output_stride)) > 1e-6 * ratio) {
      fail("run.output_interval_s", format_value(run.output_interval),
           fmt::format("must be a whole multiple of time_step_s ({} s)",
                       format_value(run.time_step)));
    }
  }
  const double t_end = static_cast<double>(plan.num_steps) * run.time_step;
  plan.end_time = t_end;

  // Snapshots: explicit times plus every snapshot_interval from t = 0.
  std::vector<double> snapshot_times = run.snapshot_times;
  for (size_t i = 0; i < snapshot_times.size(); ++i) {
    const double t = snapshot_times[i];
    if (!(t >= 0.0 && t <= t_end)) {
      fail(fmt::format("run.snapshot_times_s[{}]", i), format_value(t),
           fmt::format("must lie within the run, 0..{} s", format_duration(t_end)));
    }
  }
  if (!(run.snapshot_interval >= 0.0 && std::isfinite(run.snapshot_interval))) {
    fail("run.snapshot_interval_s", format_value(run.snapshot_interval), "must be >= 0 (0 = none)");
  }
  if (run.snapshot_interval > 0.0) {
    const long count = static_cast<long>(std::floor(t_end / run.snapshot_interval + 1e-9));
    if (count > 100000) {
      fail("run.snapshot_interval_s", format_value(run.snapshot_interval),
           "gives more than 100000 snapshots");
    }
    for (long k = 0; k <= count; ++k)
      snapshot_times.push_back(static_cast<double>(k) * run.snapshot_interval);
  }
  for (double t : snapshot_times) plan.snapshot_steps.push_back(std::lround(t / run.time_step));
  std::sort(plan.snapshot_steps.begin(), plan.snapshot_steps.end());
  plan.snapshot_steps.erase(std::unique(plan.snapshot_steps.begin(), plan.snapshot_steps.end()),
                            plan.snapshot_steps.end());
  if (run.threads < 1 || run.threads > 256) {
    fail("run.threads", std::to_string(run.threads),
         "must be an integer in 1..256 (the FE step uses up to 2)");
  }
  if (run.snapshot_points < 0 || run.snapshot_points > 1000000) {
    fail("run.snapshot_points", std::to_string(run.snapshot_points),
         "must be in 0..1000000 (0 = one per metre)");
  }
  const int num_points =
      run.snapshot_points > 0 ? run.snapshot_points : static_cast<int>(std::floor(L)) + 1;
  plan.snapshot_positions.reserve(static_cast<size_t>(num_points));
  for (int k = 0; k < num_points; ++k)
    plan.snapshot_positions.push_back(num_points > 1 ? L * k / (num_points - 1) : 0.0);

  // Statistics window: by position or by time, inside the run.
  const StatisticsWindow& w = run.window;
  const bool by_x = !std::isnan(w.x_min) || !std::isnan(w.x_max);
  const bool by_t = !std::isnan(w.t_min) || !std::isnan(w.t_max);
  if (by_x && by_t)
    fail("run.window", "",
         "give the window by position (x_min_m, x_max_m) or by time (t_min_s, t_max_s), not both");
  if (by_x) {
    const double lo = std::isnan(w.x_min) ? run.start_position : w.x_min;
    const double hi = std::isnan(w.x_max) ? end : w.x_max;
    if (!(lo >= 0.0 && lo < end))
      fail("run.window.x_min_m", format_value(lo),
           fmt::format("must lie within the run, 0..{} m", format_value(end)));
    if (!(hi > lo && hi <= L))
      fail("run.window.x_max_m", format_value(hi),
           fmt::format("must lie after x_min_m ({} m) and on the line (<= {} m)", format_value(lo),
                       format_value(L)));
  }
  if (by_t) {
    const double lo = std::isnan(w.t_min) ? 0.0 : w.t_min;
    const double hi = std::isnan(w.t_max) ? t_end : w.t_max;
    if (!(lo >= 0.0 && lo < t_end))
      fail("run.window.t_min_s", format_value(lo),
           fmt::format("must lie within the run, 0..{} s", format_duration(t_end)));
    if (!(hi > lo && hi <= t_end + 1e-12))
      fail("run.window.t_max_s", format_value(hi),
           fmt::format("must lie after t_min_s and within the run (<= {} s)",
                       format_duration(t_end)));
  }
  return plan;
}

RunSchedule make_run_schedule(const RunConfig& run, const RunPlan& plan) {
  RunSchedule c;
  c.length = plan.length;
  c.speed = run.speed;
  c.start_position = run.start_position;
  c.time_step = run.time_step;
  c.num_steps = plan.num_steps;
  c.output_stride = plan.output_stride;
  c.snapshot_steps = plan.snapshot_steps;
  return c;
}

}  // namespace pantosim
