#pragma once
/// \file
/// The checks of a run configuration that every integrator shares (modal RK4 and FE), and
/// the step counts, sampling and snapshot schedule they imply. prepare_simulation() and
/// prepare_fe_simulation() call validate_run() first, so both report the same error keys and
/// messages ("run.*", "pantographs").

#include <cstddef>
#include <functional>
#include <vector>

#include "pantosim/catenary/catenary_model.hpp"
#include "pantosim/simulation/run_config.hpp"

namespace pantosim {

/// What a checked run configuration implies.
struct RunPlan {
  double length = 0.0;                ///< m, length of the line L
  double end_position = 0.0;          ///< m, leading position at the end (run.end_m, default L)
  double duration = 0.0;              ///< s, (end - start) / speed
  long num_steps = 0;                 ///< steps of the run, ceil(duration / dt)
  long output_stride = 1;             ///< steps between history samples
  double end_time = 0.0;              ///< s, num_steps * dt
  std::vector<long> snapshot_steps;   ///< step of each snapshot, ascending, unique
  std::vector<double> snapshot_positions;  ///< m, where snapshots sample every wire
};

/// The schedule that both integrators advance (modal SimulationData and FeSimulationData
/// extend it): the run's constants, from RunConfig and its RunPlan, and the step counters.
struct RunClock {
  double length = 0.0;                ///< m, L
  double speed = 0.0;                 ///< m/s
  double start_position = 0.0;        ///< m, leading position at t = 0
  double time_step = 0.0;             ///< s
  long num_steps = 0;                 ///< steps of the whole run
  long output_stride = 1;             ///< steps between history samples
  std::vector<long> snapshot_steps;   ///< step index of each requested snapshot, ascending
  long step_index = 0;                ///< steps taken
  long next_snapshot = 0;             ///< snapshots recorded so far (index into snapshot_steps)

  double time() const { return static_cast<double>(step_index) * time_step; }
  bool done() const { return step_index >= num_steps; }
  /// m, the leading pantograph's position at time t.
  double leading_position(double t) const { return start_position + speed * t; }
};

/// The clock of a checked run, at step 0.
RunClock make_run_clock(const RunConfig& run, const RunPlan& plan);

/// Called with the run's time step after the generic step checks, before the output checks;
/// throws InputError ("run.time_step_s") if the integrator cannot take that step.
using TimeStepCheck = std::function<void(double time_step)>;

/// Check `run` against the line (speed, start and end, time step, output interval, snapshot
/// times, interval and points, statistics window) for `num_pantographs` pantographs (at
/// least one) and return the plan. Throws InputError naming the key, the value and what would
/// be valid. `check_time_step` adds an integrator's own step limit (the modal RK4 bound).
RunPlan validate_run(const CatenaryModel& model, const RunConfig& run, std::size_t num_pantographs,
                     const TimeStepCheck& check_time_step = {});

}  // namespace pantosim
