#pragma once
/// \file
/// RunConfig: how a coupled run is made (speed, travel, step, integrator, output) and the
/// statistics window.

#include <limits>
#include <string>
#include <vector>

namespace pantosim {

/// Part of the run over which contact statistics are taken: by the pantograph's own position
/// (x_min, x_max) or by time (t_min, t_max), not both. Unset bounds default to the whole run.
struct StatisticsWindow {
  double x_min = std::numeric_limits<double>::quiet_NaN();  ///< m
  double x_max = std::numeric_limits<double>::quiet_NaN();  ///< m
  double t_min = std::numeric_limits<double>::quiet_NaN();  ///< s
  double t_max = std::numeric_limits<double>::quiet_NaN();  ///< s
};

/// The time integration of the coupled run (`[run.integrator]`). Each catenary method has its
/// schemes and a default: the modal method integrates the kept modes and the pantographs
/// together by classical RK4 (thesis B.3); the finite elements by HHT-alpha or Newmark average
/// acceleration for the wire and the trapezoidal rule for the pantographs, coupled implicitly
/// through the contact forces (docs/fe-model.md, "Dynamics").
struct IntegratorConfig {
  std::string scheme;    ///< "rk4", "hht" or "newmark"; empty = the method's default
  double alpha = -0.05;  ///< HHT alpha in [-1/3, 0] (scheme "hht" only; 0 = average acceleration)
  int max_iterations = 30;  ///< implicit schemes: dropper-state and contact iterations per step
};

struct RunConfig {
  double speed = 0.0;           ///< m/s, > 0 (case file: km/h)
  double start_position = 0.0;  ///< m, leading pantograph position at t = 0
  double end_position = std::numeric_limits<double>::quiet_NaN();  ///< m; NaN = line length
  double time_step = 1.0e-3;           ///< s, fixed RK4 step (thesis: 1 ms)
  double output_interval = 0.0;        ///< s, history sampling; 0 = every step
  std::vector<double> snapshot_times;  ///< s, times of wire-shape snapshots
  double snapshot_interval = 0.0;      ///< s, > 0 adds snapshots every interval from t = 0
  int snapshot_points = 0;             ///< samples along the line per snapshot; 0 = 1 per metre + 1
  /// Threads of one run, >= 1: the FE step shares its full solve and its vector pass between
  /// two (more are not used; nor by the modal method). Results do not depend on it.
  int threads = 1;
  IntegratorConfig integrator;  ///< time integration (default: the method's own)
  StatisticsWindow window;      ///< statistics window
};

template <class V>
void visit_fields(V& v, StatisticsWindow& w) {
  v.field("x_min_m", w.x_min, "window start, pantograph position, m");
  v.field("x_max_m", w.x_max, "window end, pantograph position, m");
  v.field("t_min_s", w.t_min, "window start, time, s");
  v.field("t_max_s", w.t_max, "window end, time, s");
}

template <class V>
void visit_fields(V& v, IntegratorConfig& i) {
  v.field("scheme", i.scheme,
          "\"rk4\" (modal), \"hht\" or \"newmark\" (fe); empty = the method's default");
  v.field("alpha", i.alpha, "HHT alpha in [-1/3, 0] (scheme \"hht\" only)");
  v.field("max_iterations", i.max_iterations,
          "implicit schemes: dropper-state and contact iterations per step");
}

template <class V>
void visit_fields(V& v, RunConfig& r) {
  v.field("speed_kmh", r.speed, "train speed, km/h", 1.0 / 3.6);
  v.field("start_m", r.start_position, "leading pantograph position at t = 0, m");
  v.field("end_m", r.end_position, "leading pantograph position at the end, m");
  v.field("time_step_s", r.time_step, "fixed integration step, s");
  v.field("output_interval_s", r.output_interval, "history sampling interval, s (0 = every step)");
  v.field("snapshot_times_s", r.snapshot_times, "times of wire-shape snapshots, s");
  v.field("snapshot_interval_s", r.snapshot_interval, "snapshot every interval, s (0 = none)");
  v.field("snapshot_points", r.snapshot_points, "samples along the line per snapshot");
  v.field("threads", r.threads, "threads of one run (the FE step uses up to 2)");
  v.table("integrator", r.integrator);
  v.table("window", r.window);
}

}  // namespace pantosim
