#pragma once
/// \file
/// The finite-element method's side of a run (catenary.method = "fe"; docs/fe-model.md,
/// "Dynamics"). The line moves about its static equilibrium: u, v, a are the dynamic
/// deviations of every DOF from solve_fe_statics(). The wire is integrated by HHT-alpha
/// (alpha = 0: Newmark average acceleration) with Rayleigh damping; the iteration matrix is
/// factorised once per run, and the slack droppers' change of it enters as a low-rank update
/// (BandedUpdatedSolver).
///
/// The run loop (simulation.hpp) couples it to the pantographs by its implicit scheme, in named
/// phases per step: predict() the wire; locate() every contact point at the end of the step;
/// then, while the droppers change state, solve_free() (the wire's motion at the contact points
/// without contact forces and its compliance between them), the loop's contact solve,
/// droppers_changed(); and accept() the step with the contact forces found.
///
/// Model/data split: FeDynamics holds the run's constants (read-only); FeData the wire's state
/// and the work space of a step. The state vectors hold the DOFs in the solver's order, not the
/// model's: DOF i is at storage[i] (the partitioned solver's interleaved blocks,
/// BandedPartitionedLdlt; a few padding entries stay zero). natural() and set_natural() convert.

#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "pantosim/catenary/line.hpp"
#include "pantosim/simulation/run_config.hpp"

namespace pantosim {

struct RunStatistics;
class TaskTeam;

/// m, the height above the reference given to a contact point whose wire does not reach it:
/// far above any pantograph, so that it carries no force.
inline constexpr double kAbsentHeight = 1.0e3;

/// Where one contact point touches the line during a step.
struct FeContactPoint {
  int wire = -1;     ///< contact wire under the point; -1 = none (absent, or the rigid fallback)
  int element = -1;  ///< element of that wire
  std::array<int, 4> dofs{{-1, -1, -1, -1}};    ///< its DOFs (-1 = fixed)
  std::array<int, 4> stored{{-1, -1, -1, -1}};  ///< where they are in the state vectors
  std::array<double, 4> shape{};                ///< Hermite shape functions at the point
};

/// The wire's state during a run and the work space of a step; sized by make_data(), advanced
/// by the phases of FeDynamics without allocation.
struct FeData {
  // ---- state ----
  /// Stored; m, m/s, m/s^2: deviations from statics. u and v are current only while
  /// `state_stored`: the fused corrector/predictor pass leaves them out, and they follow from
  /// the next predictors and a (FeDynamics::displacement(), velocity(), sync_state()).
  Eigen::VectorXd u, v, a;
  bool state_stored = true;
  Eigen::VectorXd internal;  ///< stored; scratch of predict() (the HHT internal force follows
                             ///< from the state: the fused pass forms alpha r1 itself)
  // The linear internal force at the next step's predictors, K0 (up + bR vp) + aR M vp, and
  // K0 vp, kept by the Newmark recursion itself (K0 a1 follows from the solved equation, and
  // with a consistent mass one product M a1 per step), so that no product with K0 is needed per
  // step; made exact again from u, v, a every kStiffnessResync steps, at step 0 (tests may set
  // the state after preparation) and after a moving window's move.
  Eigen::VectorXd linear_force, stiffness_vp;  ///< stored
  /// Stored: the predictors of the next step and the part of its right-hand side that does not
  /// depend on the contact forces; valid while `predicted` (the previous step's corrector pass
  /// computed them).
  Eigen::VectorXd up, vp, rhs_base;
  /// up, vp and rhs_base already hold the next step's predictors; a test that changes u, v or a
  /// between steps must clear it.
  bool predicted = false;
  std::vector<unsigned char> slack;           ///< dropper states at the current time
  std::vector<unsigned char> factored_slack;  ///< states the solver's updates were made for
  std::vector<double> dropper_applied;        ///< N, slack correction (1+alpha) c_d in rhs_base now
  BandedUpdatedSolver solver;  ///< the run's factor of S0, updated for `factored_slack`
  std::vector<int> slot;  ///< per contact point: its contact wire, FeModel::contact_wires[slot]
  std::vector<FeContactPoint> contact;  ///< per contact point, at the current time
  /// The threads that share the coming step's full solve and vector pass, one per group of the
  /// solver's lanes, or nullptr: one thread (docs/fe-model.md, "Threads"). Not owned: step()
  /// sets it before each step to RunData::team or nullptr, as RunData::team_choice says.
  TaskTeam* team = nullptr;

  // ---- scratch of one step ----
  Eigen::VectorXd rhs;                     ///< stored step buffer
  Eigen::VectorXd work;                    ///< model order, zero between uses (local solves)
  std::vector<unsigned char> trial_slack;  ///< dropper states assumed for the step being solved
  std::vector<double> update_coefficient;  ///< per dropper, its term in the solver
  std::vector<Eigen::VectorXd> response;   ///< per contact point, S^{-1} n_c (local, model order)
  std::vector<int> response_first, response_last;  ///< its written range
  /// S0^{-1} e_dof for the DOFs of the contact elements met lately (model order, rows
  /// [first, first + values.size())): each step's responses are their combinations by the
  /// shape functions, corrected for the slack droppers (BandedUpdatedSolver::correct_local). A
  /// contact point stays in one element for several steps, and the next element shares a node.
  struct UnitResponse {
    int dof = -1;
    int first = 0;
    long used = 0;  ///< unit_response_clock (one tick per pass) when last used
    std::vector<double> values;
  };
  std::vector<UnitResponse> unit_responses;
  long unit_response_clock = 0;
  Eigen::VectorXd unit_scratch;              ///< model order, zero between uses
  std::vector<FeContactPoint> next_contact;  ///< per contact point, at the end of the step
};

/// The constants of one FE run. Holds a pointer to the line it was made from, which must
/// outlive it.
struct FeDynamics {
  const FeLine* line = nullptr;           ///< mesh and statics
  double alpha = 0.0;                     ///< HHT alpha (0 = average acceleration)
  double beta = 0.25;                     ///< Newmark beta = (1 - alpha)^2 / 4
  double gamma = 0.5;                     ///< Newmark gamma = 1/2 - alpha
  double rayleigh_mass = 0.0;             ///< 1/s
  double rayleigh_stiffness = 0.0;        ///< s
  int max_iterations = 30;                ///< dropper-state passes and contact iterations per step
  bool lumped = true;                     ///< diagonal mass matrix
  double time_step = 0.0;                 ///< s
  BandedMatrix stiffness;                 ///< K0, every dropper taut
  StoredBandedProduct stiffness_product;  ///< K0 x for stored x (the exact K0 up, K0 vp)
  BandedMatrix mass;                      ///< M, with dropper masses
  StoredBandedProduct mass_product;       ///< M x for stored x (consistent mass only)
  BandedMatrix iteration_base;    ///< S0 = M + (1+alpha)(gamma dt C + beta dt^2 K0), C with dampers
  BandedUpdatedSolver solver;     ///< S0 factorised, no updates (each run data copies it)
  std::vector<int> storage;       ///< model DOF -> index in the stored vectors
  Eigen::VectorXd mass_diagonal;  ///< stored: diagonal of M (lumped mass)
  Eigen::VectorXd static_displacement;  ///< model order: the static solution (the wire's profile)
  // Droppers: DOFs (-1 = fixed), stiffness in tension and while slack, static elongation and
  // force, whether they can go slack, and their states at static equilibrium.
  std::vector<int> dropper_upper, dropper_lower;
  std::vector<int> dropper_upper_stored, dropper_lower_stored;
  std::vector<double> dropper_k, dropper_kc, dropper_e0, dropper_f0;
  std::vector<unsigned char> dropper_can_slack;
  std::vector<unsigned char> static_slack;
  // Viscous dampers to ground (FeModel::dampers on a free DOF): force -c v at the DOF, part of
  // C and so of the iteration matrix S0.
  std::vector<int> damper_stored;          ///< stored index of each damper's DOF
  std::vector<double> damper_coefficient;  ///< N s/m
  // Output sampling.
  std::vector<std::vector<int>> snapshot_element;  ///< [wire][point], -1 = off the wire
  std::vector<std::vector<std::array<double, 4>>> snapshot_shape;  ///< [wire][point]
  std::vector<int>
      support_dof;  ///< stored index of the contact-wire w DOF at each support, -1 = none

  /// Index of model DOF `dof` in the stored vectors (-1 for -1).
  int stored(int dof) const { return dof < 0 ? -1 : storage[static_cast<size_t>(dof)]; }
  /// A stored vector in model DOF order.
  Eigen::VectorXd natural(const Eigen::VectorXd& x) const;
  /// Set a stored vector from values in model DOF order.
  void set_natural(Eigen::VectorXd& x, const Eigen::VectorXd& values) const;

  /// The wire at rest in its static equilibrium, with room for the contact points: point p
  /// touches contact wire FeModel::contact_wires[slots[p]] (empty = every point the first).
  FeData make_data(int num_points, const std::vector<int>& slots = {}) const;
  /// m, static height of the contact wire under a contact point at x where a run's reference
  /// is taken: the wire reaching x (or the nearest end of the first contact wire).
  double reference_height(double x) const;
  /// The contact wire under x where a run's reference is taken (the first that reaches x), or
  /// -1 when none does.
  int reference_wire(double x) const;

  // ---- the phases of a step ----
  /// Predictors up, vp and the contact-independent right-hand side of the coming step (HHT:
  /// with `forces`, the contact forces at the current time, at the current contact points).
  void predict(FeData& d, std::span<const double> forces) const;
  /// Contact point `point` at x at the end of the step: its contact wire's element and shape
  /// functions there. Returns the static height of the wire there minus `reference` (m). A
  /// point whose wire does not reach x is absent (no element, kAbsentHeight above), except that
  /// where no contact wire reaches x the first slot's point runs against a rigid line at the
  /// anchored ends' height (as the modal method holds the wire at zero off the line).
  double locate(FeData& d, int point, double x, double reference) const;
  /// Locate contact point `point` at the current time (t = 0, for the start of a run).
  double locate_now(FeData& d, int point, double x, double reference) const;
  /// Before the dropper passes of a step: the dropper states the step starts from.
  void begin_passes(FeData& d, RunStatistics& statistics) const;
  /// One dropper pass: the free solve with the slack corrections at the predictor, the local
  /// responses to unit loads at every contact point, their motion without contact forces
  /// (`height0` m, `velocity0` m/s at the end of the step) and the compliance between them
  /// (`compliance(p, q)`, m/N: displacement at p per unit load at q).
  void solve_free(FeData& d, int pass, std::span<double> height0, std::span<double> velocity0,
                  Eigen::MatrixXd& compliance, RunStatistics& statistics) const;
  /// S0^{-1} e_dof from `d.unit_responses`, computed there (in place of the least recently
  /// used) when it is not kept.
  const FeData::UnitResponse& unit_response(FeData& d, int dof) const;
  /// Dropper states at the end of the step under the contact `forces`; returns true (and
  /// updates the solver when `update` is set) when one changed.
  bool droppers_changed(FeData& d, std::span<const double> forces, bool update,
                        RunStatistics& statistics) const;
  /// After the last pass: when the states did not settle, the solver's states stand.
  void end_passes(FeData& d, bool settled) const;
  /// Accept the step with the contact `forces` (N per point): Newmark updates, the next step's
  /// predictors, the dropper states. Returns a sum that is finite exactly when the new state is.
  double accept(FeData& d, long step, std::span<const double> forces,
                RunStatistics& statistics) const;
  /// Initial accelerations consistent with the contact `forces` at t = 0: M a = sum F n.
  void start(FeData& d, std::span<const double> forces) const;
  /// A moving window's step to the next window (docs/fe-model.md, "Moving window"): this
  /// window's data with the state of `old`, a run on the window `from` of the same line. The
  /// DOFs both windows share keep u, v and a, the new ones start at
  /// rest; the droppers both share keep their states. The contact points must then be located
  /// again (locate_now()).
  FeData carry_over(const FeDynamics& from, FeData& old) const;

  // ---- state ----
  /// m and m/s, displacement and velocity of stored DOF i now: u_i and v_i, or when the last
  /// step did not store them, v = vp - (1 - gamma) dt a and u = up - dt v - (1/2 - beta) dt^2 a
  /// from the next predictors up, vp and the acceleration a.
  double displacement(const FeData& d, int i) const;
  double velocity(const FeData& d, int i) const;
  /// Make d.u and d.v current (O(n); before reading them whole).
  void sync_state(FeData& d) const;

  // ---- outputs ----
  /// m, dynamic displacement of the wire at contact point `point` (current time).
  double contact_displacement(const FeData& d, int point) const;
  /// m, contact-wire displacement at support j.
  double support_uplift(const FeData& d, int support) const;
  /// m, dynamic displacement of wire w at every snapshot point into `out`.
  void wire_shape(const FeData& d, int wire, std::span<double> out) const;
};

/// The constants of an FE run on `line` with `integrator` (scheme "hht" or "newmark", already
/// checked) and step `time_step`, sampling snapshots at `snapshot_positions` and the contact wire
/// at `support_positions`, with `threads` (1 or more; 2 are used at most, and 1 where the
/// iteration matrix is too small to be partitioned) sharing each step. Factorises the iteration
/// matrix (throws SimulationError if it is not positive definite).
FeDynamics make_fe_dynamics(const FeLine& line, const IntegratorConfig& integrator,
                            double time_step, const std::vector<double>& snapshot_positions,
                            const std::vector<double>& support_positions, int threads = 1);

}  // namespace pantosim
