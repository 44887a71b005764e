#pragma once
/// \file
/// The modal method's side of a run (thesis Appendix B): the kept modes (eq. A.8) forced by
/// the contact forces (eqs. B.5, B.6). The run loop (simulation.hpp) integrates the modal
/// coordinates and the pantographs together by classical fixed-step RK4 (B.3), the method's
/// explicit scheme: it asks this part where each contact point is, how the wire moves there,
/// and the modal accelerations under the contact forces.
///
/// Model/data split: ModalDynamics holds the run's constants (read-only); the modal state
/// [z (N), dz/dt (N)] is the head of the run's state vector (RunData::state) and ModalScratch
/// the work space of one evaluation.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "pantosim/catenary/line.hpp"
#include "pantosim/pantograph/pantograph.hpp"

namespace pantosim {

struct MovingPantograph;

/// Step check of a run: the largest rate the RK4 step must resolve and the step limit.
struct StepCheck {
  double max_rate = 0.0;         ///< 1/s, max |lambda| over modes and pantographs
  double max_stable_step = 0.0;  ///< s, kRk4StabilityLimit / max_rate
};

/// |lambda dt| below which classical RK4 is stable for the oscillatory and damped rates here
/// (its stability region holds the disc of this radius about the origin's left half; docs/model.md).
inline constexpr double kRk4StabilityLimit = 2.5;

/// Largest rates of the coupled system and the step limit they give.
StepCheck check_step(const ModalBasis& modes, const std::vector<MovingPantograph>& pantographs);

/// Work space of one modal evaluation; nothing in it is resized while stepping.
struct ModalScratch {
  Eigen::VectorXd sines;          ///< M rounded up to 4: sine terms at one position
  Eigen::MatrixXd load;           ///< N x points, mode shapes at each contact point
  Eigen::VectorXd located_at;     ///< m per point: where its column of `load` was made (NaN: none)
  Eigen::VectorXd motion;         ///< 2 per point: wire height (m) and velocity (m/s) by stage()
  Eigen::VectorXd snapshot_work;  ///< M, modal sum per wire for a snapshot
};

/// The constants of one modal run.
struct ModalDynamics {
  double length = 0.0;                   ///< m, L
  int num_modes = 0;                     ///< N
  int sine_terms = 0;                    ///< M
  int num_wires = 0;                     ///< W
  Eigen::MatrixXd contact_coefficients;  ///< N x M, row i = contact-wire sine amplitudes of mode i
  Eigen::MatrixXd wire_coefficients;     ///< (W M) x N, the mode shapes of every wire
  Eigen::VectorXd inverse_modal_mass;    ///< 1/kg, N
  Eigen::VectorXd omega_squared;         ///< 1/s^2, N
  Eigen::VectorXd two_zeta_omega;        ///< 1/s, N, 2 zeta_i omega_i
  Eigen::MatrixXd snapshot_sines;        ///< snapshot points x M, sines at the snapshot points
  Eigen::MatrixXd support_shapes;        ///< N x supports, contact-wire mode shapes at the supports

  /// Length of the modal state [z, dz/dt]: 2 N.
  int state_size() const { return 2 * num_modes; }
  /// A work space for `num_points` contact points.
  ModalScratch make_scratch(int num_points) const;
  /// Mode shapes of the contact wire at x into column `point` of the load (zero off the line:
  /// the pinned ends hold the wire at zero there). Nothing to do when the point was last located
  /// at the same x: the shapes depend on x alone, and RK4 asks for each x twice (its two
  /// midpoint stages; its last stage and the next step's first).
  void locate(double x, int point, ModalScratch& scratch) const;
  /// Displacement (m) and velocity (m/s) of the contact wire at contact point `point` (located
  /// by locate()) for the modal state `y`.
  void contact_motion(const Eigen::VectorXd& y, int point, const ModalScratch& scratch,
                      double& height, double& velocity) const;
  /// stage = y + c k for a run state `y` whose head is the modal state (RK4's stage), and at
  /// once the contact wire's motion at every located point for it into scratch.motion (as
  /// contact_motion() on the stage gives: the same sums in the same order).
  void stage(const Eigen::VectorXd& y, double c, const Eigen::VectorXd& k, Eigen::VectorXd& stage,
             ModalScratch& scratch) const;
  /// d[z, dz/dt]/dt into the head of `dy` under `forces` (N, one per located contact point):
  /// M_i z_i'' + 2 zeta_i omega_i M_i z_i' + omega_i^2 M_i z_i = sum_c F_c phi_i(x_c) (A.8, B.6).
  void rate(const Eigen::VectorXd& y, const ModalScratch& scratch, const Eigen::VectorXd& forces,
            Eigen::VectorXd& dy) const;
  /// m, contact-wire displacement at support j.
  double support_uplift(const Eigen::VectorXd& y, int support) const;
  /// m, displacement of wire w at every snapshot point into `out`.
  void wire_shape(const Eigen::VectorXd& y, int wire, ModalScratch& scratch,
                  std::span<double> out) const;
};

inline double ModalDynamics::support_uplift(const Eigen::VectorXd& y, int support) const {
  return support_shapes.col(support).dot(y.head(num_modes));
}

/// The constants of a modal run on `line`, sampling snapshots at `snapshot_positions` and the
/// contact wire at `support_positions`.
ModalDynamics make_modal_dynamics(const ModalLine& line,
                                  const std::vector<double>& snapshot_positions,
                                  const std::vector<double>& support_positions);

}  // namespace pantosim
