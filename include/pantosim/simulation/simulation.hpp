#pragma once
/// \file
/// One run of pantographs on a catenary, whatever the catenary method (docs/architecture.md,
/// "One run, several methods"). The run loop owns time, the pantograph states, the contact
/// solution, recording, progress and the finite-state check; the catenary method answers for
/// the wire through its dynamics (the contract of modal_dynamics.hpp and fe_dynamics.hpp):
///
///  - explicit methods (modal, RK4) are integrated together with the pantographs: the loop
///    asks the method where each contact point is, how the wire moves there and the wire's
///    rate under the contact forces, at every RK4 stage;
///  - implicit methods (finite elements, HHT-alpha/Newmark) advance the wire themselves: the
///    loop asks for the wire's motion at the contact points without contact forces and the
///    compliance between them, solves the contact forces and the pantographs' trapezoidal step
///    together (Newton on a few unknowns), and hands the forces back.
///
/// A pantograph meets the line at each of its collector strips: one contact point per strip.
/// Data flow (MuJoCo/Pinocchio style): prepare_run() checks everything and builds the read-only
/// RunModel; make_run_data() sizes the mutable RunData and records t = 0; step() advances one
/// step without allocating; simulate() does all of it.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "pantosim/catenary/line.hpp"
#include "pantosim/pantograph/controller.hpp"
#include "pantosim/pantograph/pantograph.hpp"
#include "pantosim/simulation/fe_dynamics.hpp"
#include "pantosim/simulation/history.hpp"
#include "pantosim/simulation/modal_dynamics.hpp"
#include "pantosim/simulation/run_config.hpp"
#include "pantosim/simulation/run_plan.hpp"
#include "pantosim/task_team.hpp"

namespace pantosim {

/// One pantograph on the line: its dynamics, its distance behind the leading position, the
/// uplift it applies, and (an active pantograph) its controller and actuator.
struct MovingPantograph {
  std::unique_ptr<Pantograph> dynamics{};  ///< the model
  std::string name{};                      ///< for the history
  double offset = 0.0;                     ///< m, behind the leading position
  UpliftRecord uplift{};                   ///< the uplift it applies, for the reports
  /// The controller (each run uses its own clone), or nullptr for a passive pantograph. A C++
  /// or Python controller of the caller's may replace the case's.
  std::unique_ptr<Controller> controller{};
  ControlSpec control{};       ///< the actuator: rate, delay, lag, saturation, sensor
  double working_width = 0.0;  ///< m, the strips' working width (lateral contact check)
};

/// Build the MovingPantograph list from specs (keys "pantographs[i]") for a run at `speed`
/// (m/s): each uplift law is evaluated there, and each named controller built.
std::vector<MovingPantograph> make_pantographs(const std::vector<PantographSpec>& specs,
                                               double speed = 0.0);

/// Called now and then with the fraction of the run done, in [0, 1].
using ProgressCallback = std::function<void(double fraction)>;

/// What the integrator did over a run (for benchmarks and diagnostics). Implicit methods fill
/// every counter; the modal RK4 only `steps`.
struct RunStatistics {
  long steps = 0;               ///< steps taken
  long factorizations = 0;      ///< factorisations of the iteration matrix (one per run)
  long solver_updates = 0;      ///< low-rank updates of it (slack dropper sets)
  long solves = 0;              ///< full solves with it
  long dropper_iterations = 0;  ///< extra passes because a dropper changed state
  long newton_iterations = 0;   ///< contact Newton iterations over the run
  long contact_jacobians = 0;   ///< contact Jacobians made (the iterations in between reuse one)
  long window_moves = 0;        ///< FE moving window: moves to the next window
  long unconverged_steps = 0;   ///< steps that hit run.integrator.max_iterations
  long team_steps = 0;          ///< FE, run.threads > 1: steps shared with the team (TeamChoice)
  int max_slack = 0;            ///< most droppers slack at once
};

/// Where the pantographs meet the line: one contact point per collector strip and contact wire
/// (an overlap has two contact wires, each with its own penalty contact), numbered pantograph
/// by pantograph, strip by strip, contact wire by contact wire.
struct ContactLayout {
  int num_slots = 1;              ///< contact wires each strip can touch (the method's)
  std::vector<int> pantograph;    ///< per point: its pantograph
  std::vector<int> strip;         ///< per point: its strip on that pantograph
  std::vector<int> slot;          ///< per point: its contact wire, 0..num_slots-1
  std::vector<double> offset;     ///< m per point: behind the leading position
  std::vector<int> first_point;   ///< per pantograph, then the total: its points' range
  std::vector<int> state_offset;  ///< per pantograph: start of its state in RunData::state
  std::vector<int> state_size;    ///< per pantograph: length of its state

  int num_points() const { return static_cast<int>(pantograph.size()); }
};

/// The catenary method's part of a run model.
using LineDynamics = std::variant<ModalDynamics, FeDynamics>;

/// One position of an FE run's moving window (catenary.fe.window_*; docs/fe-model.md, "Moving
/// window"): the part of the line it integrates and the step it is first used for.
struct FeWindow {
  long first_step = 0;  ///< the window is in use from the start of this step
  double start = 0.0;   ///< m, its cut at the low end (-inf: none, the line's own end)
  double end = 0.0;     ///< m, its cut at the high end (+inf: none)
};

/// How the run drives one pantograph's actuator (from its ControlSpec and the step).
struct ActuatorPlan {
  bool active = false;       ///< a controller drives it
  bool at_head = false;      ///< between frame and head (else base and frame)
  long control_every = 1;    ///< steps between control instants
  long delay_instants = 0;   ///< control instants from sensor to actuator
  double lag = 0.0;          ///< exp(-dt / time constant); 0 = no lag
  double max_force = 0.0;    ///< N, saturation
  double sensor_gain = 1.0;  ///< first-order low-pass gain per step; 1 = none
};

/// The mutable side of one actuator.
struct ActuatorState {
  std::unique_ptr<Controller> controller;  ///< this run's clone
  std::vector<double> pending;             ///< commands on their way (the delay), a ring
  long next = 0;                           ///< ring position of the oldest command
  double demand = 0.0;                     ///< N, the command now reaching the actuator
  double force = 0.0;                      ///< N, the actuator force over the current step
  double sensed_force = 0.0;               ///< N, the force sensor's low-passed reading
};

/// The read-only constants of one run: the line's dynamics, the pantographs, the schedule and
/// what is sampled. Holds a pointer to the line, which must outlive it.
struct RunModel {
  RunModel() = default;
  RunModel(RunModel&&) = default;
  RunModel& operator=(RunModel&&) = default;
  RunModel(const RunModel&) = delete;  // owns the pantographs
  RunModel& operator=(const RunModel&) = delete;

  const CatenaryLine* line = nullptr;  ///< the catenary
  RunSchedule schedule;                ///< speed, step, step counts, output stride, snapshots
  IntegratorConfig integrator;         ///< the scheme in use (defaults resolved)
  int threads = 1;                     ///< RunConfig::threads (the FE step uses up to 2)
  std::vector<MovingPantograph> pantographs;  ///< in input order
  ContactLayout contacts;                     ///< every contact point
  int state_size = 0;                         ///< length of RunData::state
  int pantograph_state_begin = 0;             ///< start of the pantograph states in RunData::state
  int pantograph_state_size = 0;              ///< their total length
  std::vector<double> snapshot_positions;     ///< m, where snapshots sample every wire
  std::vector<double> support_positions;      ///< m, interior span boundaries (towers)
  std::vector<ActuatorPlan> actuators;        ///< per pantograph
  std::vector<int> contact_wires;             ///< wire index of each contact slot
  bool surface_offsets = false;               ///< the line has surface irregularities
  bool stagger = false;                       ///< the line has a stagger (lateral histories)
  LineDynamics dynamics;                      ///< the catenary method's constants
  /// FE moving window: the windows in the order the run uses them (empty: the whole line), and
  /// the first one's line, which `dynamics` is then made from.
  std::vector<FeWindow> fe_windows;
  std::shared_ptr<const FeLine> fe_window_line;

  /// True when the method is integrated with the pantographs by RK4 (modal).
  bool is_explicit() const { return std::holds_alternative<ModalDynamics>(dynamics); }
};

/// Work space of the loop's schemes; sized by make_run_data(), never resized while stepping.
struct RunScratch {
  // Explicit scheme (RK4 on RunData::state).
  Eigen::VectorXd k1, k2, k3, k4, stage;  ///< stage buffers; k1 = f(t, state) between steps
  // Implicit scheme: the contact solve on z = [pantograph states, contact forces].
  Eigen::VectorXd rate;        ///< pantograph state derivatives at the current time
  Eigen::VectorXd rate_trial;  ///< the same, scratch of the residual
  Eigen::VectorXd z, z_trial, residual, residual_trial, dz;
  Eigen::VectorXd z_start, residual_start;  ///< the predictor and its residual
  /// LU factors of the contact Jacobian, kept between iterations, passes and steps while it
  /// serves (solve_contact in simulation.cpp).
  Eigen::MatrixXd jacobian;
  std::vector<int> jacobian_pivot;
  bool jacobian_factored = false;
  Eigen::MatrixXd compliance;          ///< m/N, between contact points
  Eigen::VectorXd height0, velocity0;  ///< m, m/s: contact-point wire motion without contact forces
  Eigen::VectorXd static_offset;       ///< m per point: static wire height minus its reference
  Eigen::VectorXd reference_height;    ///< m per point: static wire height where it started
  Eigen::VectorXd surface_reference;   ///< m per point: surface offset where its pantograph started
  std::vector<double> strip_forces;    ///< N, per strip of one pantograph
  std::vector<double> snapshot_row;    ///< one wire's snapshot
};

/// The mutable part of one run (MuJoCo's mjData): the state, the method's own state and work
/// space, the loop's scratch and the result being recorded.
struct RunData {
  RunData() = default;
  RunData(RunData&&) = default;
  RunData& operator=(RunData&&) = default;
  RunData(const RunData&) = delete;  // owns the controllers of the run
  RunData& operator=(const RunData&) = delete;

  long step_index = 0;     ///< steps taken
  long next_snapshot = 0;  ///< snapshots recorded so far
  /// Explicit methods: [line state, pantograph states]; implicit methods: the pantograph states
  /// (the method keeps the wire's state in `line`).
  Eigen::VectorXd state;
  Eigen::VectorXd contact_force;            ///< N per contact point, at the current time
  Eigen::VectorXd wire_height;              ///< m per contact point: the wire's displacement there
  std::vector<int> point_wire;              ///< per contact point: the wire under it, -1 = none
  std::vector<PantographInput> inputs;      ///< per pantograph, over the coming step
  std::vector<ActuatorState> actuators;     ///< per pantograph
  std::variant<ModalScratch, FeData> line;  ///< the catenary method's state and work space
  /// FE moving window: the window in use (RunModel::fe_windows) and, from the second on, its
  /// line and constants, made when the run reaches it.
  size_t fe_window = 0;
  std::shared_ptr<const FeLine> fe_window_line;
  std::shared_ptr<const FeDynamics> fe_window_dynamics;
  /// FE: the threads that share each step (FeData::team), when RunModel::threads asks for more
  /// than one.
  std::shared_ptr<TaskTeam> team;
  /// FE with a team: whether each step uses it (adaptive unless a test sets another mode).
  TeamChoice team_choice;
  RunScratch scratch;        ///< the loop's work space
  RunStatistics statistics;  ///< counters
  SimulationResult result;   ///< filled as the run goes
};

/// Check `run` against the line and the pantographs (throws InputError naming the "run.*" or
/// "pantographs" key: speed, positions, step, integrator, output, snapshots, window) and build
/// the run model. Keep `line` alive while the model is used.
RunModel prepare_run(const CatenaryLine& line, std::vector<MovingPantograph> pantographs,
                     const RunConfig& run);
/// Same, building the pantographs from specs (keys "pantographs[i]"). `controllers[i]`, when
/// given and not null, replaces pantograph i's controller (it is cloned; a C++ class or a
/// Python callable); the pantograph's [pantographs.control] gives its actuator.
RunModel prepare_run(const CatenaryLine& line, const std::vector<PantographSpec>& pantographs,
                     const RunConfig& run, const std::vector<const Controller*>& controllers = {});

/// The state at t = 0 (everything at static equilibrium), every buffer sized, t = 0 recorded.
RunData make_run_data(const RunModel& model);

/// s, the time of the current state.
inline double run_time(const RunModel& model, const RunData& data) {
  return model.schedule.time(data.step_index);
}
/// True when every step of the run is taken.
inline bool run_done(const RunModel& model, const RunData& data) {
  return data.step_index >= model.schedule.num_steps;
}

/// Advance one step and record the history samples and snapshots that fall on it. Does not
/// allocate, except where an FE moving window moves on (it makes the next window's constants).
/// Throws SimulationError if the state stops being finite.
void step(const RunModel& model, RunData& data);

/// make_run_data(), then step() to the end; the result. `statistics`, if given, receives the
/// integrator's counters.
SimulationResult simulate(const RunModel& model, const ProgressCallback& progress = {},
                          RunStatistics* statistics = nullptr);
/// prepare_run() and simulate().
SimulationResult simulate(const CatenaryLine& line, const std::vector<PantographSpec>& pantographs,
                          const RunConfig& run, const ProgressCallback& progress = {},
                          RunStatistics* statistics = nullptr,
                          const std::vector<const Controller*>& controllers = {});
/// Same, with pantographs built by the caller (any Pantograph implementation).
SimulationResult simulate(const CatenaryLine& line, std::vector<MovingPantograph> pantographs,
                          const RunConfig& run, const ProgressCallback& progress = {},
                          RunStatistics* statistics = nullptr);

}  // namespace pantosim
