#pragma once
/// \file
/// The coupled pantograph - FE catenary simulation (catenary.method = "fe"; docs/fe-model.md,
/// "Dynamics"). The line moves about its static equilibrium: u, v, a are the dynamic
/// deviations of every DOF from solve_fe_statics(). Time integration is HHT-alpha (alpha = 0:
/// Newmark average acceleration) with Rayleigh damping; the iteration matrix is factorised once,
/// and the slack droppers' change of it enters as a low-rank update (BandedUpdatedSolver). Each pantograph is integrated by the
/// trapezoidal rule, coupled implicitly to the wire through its contact force (penalty contact
/// at the moving point, Hermite shape functions) by Newton iterations on a few unknowns.
///
/// The outputs are those of the modal method (SimulationResult), with these meanings for FE:
/// `wire_height` and `support_uplift` are the dynamic displacement of the contact wire from
/// its static position; body displacements are from the pantograph's static equilibrium at
/// the static contact-wire height where it starts. The pantograph sees the static profile of
/// the wire (pre-sag, sag between droppers) as well as its motion.

#include <array>
#include <vector>

#include "pantosim/catenary/fe_statics.hpp"
#include "pantosim/simulation/run_plan.hpp"
#include "pantosim/simulation/simulate.hpp"

namespace pantosim {

/// What the integrator did over a run (for benchmarks and diagnostics).
struct FeRunStatistics {
  long steps = 0;                     ///< steps taken
  long factorizations = 0;            ///< factorisations of the iteration matrix (one per run)
  long solver_updates = 0;            ///< low-rank updates of it (slack dropper sets)
  long solves = 0;                    ///< full solves with it
  long dropper_iterations = 0;        ///< extra passes because a dropper changed state
  long newton_iterations = 0;         ///< contact Newton iterations over the run
  long unconverged_steps = 0;         ///< steps that hit catenary.fe.max_iterations
  int max_slack = 0;                  ///< most droppers slack at once
};

/// Where one pantograph touches the line during a step.
struct FeContactPoint {
  int wire = -1;                      ///< contact wire touched; -1 = off every contact wire
  int element = -1;                   ///< element of that wire
  std::array<int, 4> dofs{{-1, -1, -1, -1}};  ///< its DOFs (-1 = fixed)
  std::array<int, 4> stored{{-1, -1, -1, -1}};  ///< where they are in the state vectors
  std::array<double, 4> shape{};      ///< Hermite shape functions at the point
  double static_offset = 0.0;         ///< m, static wire height there minus the reference
};

/// The work space of one FE run (like SimulationData): sized by prepare_fe_simulation(), then
/// advanced by fe_step() without allocation. The state vectors (u, v, a and the step buffers
/// marked "stored") hold the DOFs in the solver's order, not the model's: DOF i is at
/// storage[i] (the partitioned solver's interleaved blocks, BandedPartitionedLdlt; a few padding
/// entries stay zero). natural() and set_natural() convert.
struct FeSimulationData : RunClock {
  // Constants of the run (the schedule: RunClock).
  double alpha = 0.0;                 ///< HHT alpha (0 = average acceleration)
  double beta = 0.25;                 ///< Newmark beta = (1 - alpha)^2 / 4
  double gamma = 0.5;                 ///< Newmark gamma = 1/2 - alpha
  double rayleigh_mass = 0.0;         ///< 1/s
  double rayleigh_stiffness = 0.0;    ///< s
  int max_iterations = 30;            ///< per step
  bool lumped = true;                 ///< diagonal mass matrix
  BandedMatrix stiffness;             ///< K0, every dropper taut
  BandedRows stiffness_rows;          ///< K0 by full rows, for the product each step
  BandedMatrix mass;                  ///< M, with dropper masses
  BandedMatrix iteration_base;        ///< S0 = M + (1+alpha)(gamma dt C + beta dt^2 K0)
  BandedUpdatedSolver solver;         ///< S0 factorised once, updated for `factored_slack`
  std::vector<int> storage;           ///< model DOF -> index in the stored vectors
  Eigen::VectorXd mass_diagonal;      ///< stored: diagonal of M (lumped mass)
  Eigen::VectorXd natural_in, natural_out;  ///< model order, scratch of products with K0 and M
  Eigen::VectorXd offsets;            ///< m, per pantograph
  std::vector<int> state_offset;      ///< start of each pantograph's state in `panto_state`
  std::vector<double> reference_height;  ///< m, static wire height each pantograph starts at
  Eigen::VectorXd static_displacement;  ///< m, the static solution (for the wire's profile)

  // Droppers: dofs (-1 = fixed), stiffness in tension and while slack, static elongation and
  // force, whether they can go slack.
  std::vector<int> dropper_upper, dropper_lower;
  std::vector<int> dropper_upper_stored, dropper_lower_stored;
  std::vector<double> dropper_k, dropper_kc, dropper_e0, dropper_f0;
  std::vector<unsigned char> dropper_can_slack;
  std::vector<unsigned char> slack;          ///< state at the current time
  std::vector<unsigned char> trial_slack;    ///< state assumed for the step being solved
  std::vector<unsigned char> factored_slack; ///< state the solver's updates were made for
  std::vector<double> update_coefficient;    ///< per dropper, its term in the solver (scratch)
  std::vector<double> dropper_applied;       ///< N, slack correction (1+alpha) c_d in rhs_base now

  // Output sampling.
  std::vector<std::vector<int>> snapshot_element;  ///< [wire][point], -1 = off the wire
  std::vector<std::vector<std::array<double, 4>>> snapshot_shape;  ///< [wire][point]
  std::vector<int> support_dof;       ///< stored index of the contact-wire w DOF at each interior boundary, -1 = none

  // Time-varying numbers (and RunClock's step counters).
  Eigen::VectorXd u, v, a;            ///< stored; m, m/s, m/s^2: deviations from statics
  Eigen::VectorXd internal;           ///< stored; N, C v + f_int(u) at the current time (HHT)
  // K0 up and K0 vp at the next step's predictors, kept by the Newmark recursion itself (K0 a1
  // follows from the solved equation), so that no product with K0 is needed per step; made
  // exact again from u, v, a every kStiffnessResync steps, and at step 0 (tests may set the
  // state after preparation).
  Eigen::VectorXd stiffness_up, stiffness_vp;  ///< stored
  Eigen::VectorXd up, vp, rhs_base, rhs;       ///< stored step buffers
  Eigen::VectorXd scratch, work;               ///< model order, step buffers
  /// up, vp and rhs_base already hold the next step's predictors (computed in the
  /// previous step's corrector pass); a test that changes u, v or a between steps must clear it.
  bool predicted = false;
  std::vector<Eigen::VectorXd> response;  ///< per pantograph, S^{-1} n_p (local, model order)
  std::vector<int> response_first, response_last;  ///< its written range
  std::vector<FeContactPoint> contact;      ///< per pantograph, at the current time
  std::vector<FeContactPoint> next_contact; ///< per pantograph, at the end of the step
  Eigen::VectorXd contact_force;      ///< N per pantograph, at the current time
  Eigen::VectorXd wire_height;        ///< m per pantograph, dynamic displacement at the point
  Eigen::VectorXd panto_state;        ///< all pantograph states, concatenated
  Eigen::VectorXd panto_rate;         ///< their derivatives at the current time
  // Newton work space on z = [pantograph states, contact forces].
  Eigen::VectorXd z, z_trial, residual, residual_trial, dz;
  Eigen::MatrixXd jacobian;
  Eigen::MatrixXd compliance;         ///< m/N, n_p^T S^{-1} n_q
  Eigen::VectorXd height0, velocity0; ///< m, m/s: contact-point wire motion without contact forces
  FeRunStatistics statistics;         ///< counters
  SimulationResult result;            ///< filled as the run goes

  /// Index of model DOF `dof` in the stored vectors (-1 for -1).
  int stored(int dof) const { return dof < 0 ? -1 : storage[static_cast<size_t>(dof)]; }
  /// A stored vector in model DOF order.
  Eigen::VectorXd natural(const Eigen::VectorXd& x) const;
  /// Set a stored vector from values in model DOF order.
  void set_natural(Eigen::VectorXd& x, const Eigen::VectorXd& values) const;
};

/// Check `run` (throws InputError naming the "run.*" key), size every buffer, factorise, and
/// record the state at t = 0.
FeSimulationData prepare_fe_simulation(const FeModel& model, const FeStatics& statics,
                                       const std::vector<MovingPantograph>& pantographs,
                                       const RunConfig& run);

/// Advance one step. Does not allocate. Throws SimulationError if the state stops being finite.
void fe_step(const FeModel& model, const std::vector<MovingPantograph>& pantographs,
             FeSimulationData& data);

/// prepare_fe_simulation(), then fe_step() to the end. `statistics`, if given, receives the
/// integrator's counters.
SimulationResult fe_simulate(const FeModel& model, const FeStatics& statics,
                             const std::vector<MovingPantograph>& pantographs, const RunConfig& run,
                             const ProgressCallback& progress = {},
                             FeRunStatistics* statistics = nullptr);

}  // namespace pantosim
