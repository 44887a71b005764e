#pragma once
/// \file
/// The coupled pantograph-catenary simulation of thesis Appendix B: the kept modes (eq. A.8)
/// forced by the contact forces of every pantograph (eqs. B.5, B.6), integrated together with
/// the pantographs by classical fixed-step RK4 (B.3).

#include <functional>
#include <memory>
#include <vector>

#include "pantosim/catenary/catenary_model.hpp"
#include "pantosim/catenary/modes.hpp"
#include "pantosim/pantograph/pantograph.hpp"
#include "pantosim/simulation/history.hpp"
#include "pantosim/simulation/run_config.hpp"
#include "pantosim/simulation/run_plan.hpp"

namespace pantosim {

/// One pantograph on the line: its dynamics and its distance behind the leading position.
struct MovingPantograph {
  std::unique_ptr<Pantograph> dynamics;  ///< the model
  std::string name;                      ///< for the history
  double offset = 0.0;                   ///< m, behind the leading position
};

/// Step check of a run: the largest rate the RK4 step must resolve and the step limit.
struct StepCheck {
  double max_rate = 0.0;              ///< 1/s, max |lambda| over modes and pantographs
  double max_stable_step = 0.0;       ///< s, kRk4StabilityLimit / max_rate
};

/// |lambda dt| below which classical RK4 is stable for the oscillatory and damped rates here
/// (its stability region holds the disc of this radius about the origin's left half; docs/model.md).
inline constexpr double kRk4StabilityLimit = 2.5;

/// Largest rates of the coupled system and the step limit they give.
StepCheck check_step(const ModalBasis& modes, const std::vector<MovingPantograph>& pantographs);

/// Called now and then with the fraction of the run done, in [0, 1].
using ProgressCallback = std::function<void(double fraction)>;

/// The mutable work space of one run (MuJoCo's mjData): state, stage buffers, the result
/// being recorded. Made by prepare_simulation(), advanced by step(); nothing in it is resized
/// after preparation, so stepping does not allocate.
struct SimulationData : RunClock {
  // Constants of the run, in SI (the schedule: RunClock).
  int num_modes = 0;                  ///< N
  int sine_terms = 0;                 ///< M
  Eigen::MatrixXd contact_coefficients;  ///< N x M, row i = contact-wire sine amplitudes of mode i
  Eigen::MatrixXd wire_coefficients;    ///< (W M) x N, the mode shapes of every wire
  Eigen::VectorXd inverse_modal_mass;   ///< 1/kg, N
  Eigen::VectorXd omega_squared;        ///< 1/s^2, N
  Eigen::VectorXd two_zeta_omega;       ///< 1/s, N, 2 zeta_i omega_i
  Eigen::VectorXd offsets;            ///< m, per pantograph
  std::vector<int> state_offset;      ///< start of each pantograph's state in `state`
  Eigen::MatrixXd snapshot_sines;     ///< points x M, sines at the snapshot points
  Eigen::MatrixXd support_shapes;     ///< supports x N, contact-wire mode shapes at the supports

  // Time-varying numbers (and RunClock's step counters).
  Eigen::VectorXd state;              ///< [z (N), dz/dt (N), pantograph states...]
  Eigen::VectorXd k1, k2, k3, k4, stage;  ///< RK4 stage buffers; k1 = f(t, state) between steps
  Eigen::VectorXd sines;              ///< M, sine terms at one position
  Eigen::MatrixXd load;               ///< N x pantographs, mode shapes at each contact point
  Eigen::VectorXd contact_force;      ///< N per pantograph, at the last evaluation
  Eigen::VectorXd wire_height;        ///< m per pantograph, at the last evaluation
  Eigen::VectorXd snapshot_work;      ///< M, modal sum per wire for a snapshot
  SimulationResult result;            ///< filled as the run goes
};

/// Check `run` against the model (throws InputError naming the "run.*" key: speed, positions,
/// step against check_step(), output interval, snapshots, window), size every buffer, and
/// record the state at t = 0.
SimulationData prepare_simulation(const CatenaryModel& model, const ModalBasis& modes,
                                  const std::vector<MovingPantograph>& pantographs,
                                  const RunConfig& run);

/// Advance one RK4 step and record history samples and snapshots that fall on it. Does not
/// allocate. Throws SimulationError if the state becomes non-finite.
void step(const ModalBasis& modes, const std::vector<MovingPantograph>& pantographs,
          SimulationData& data);

/// Run the coupled simulation: prepare_simulation(), then step() to the end.
SimulationResult simulate(const CatenaryModel& model, const ModalBasis& modes,
                          const std::vector<MovingPantograph>& pantographs, const RunConfig& run,
                          const ProgressCallback& progress = {});

/// An empty history for one pantograph with room for `num_samples` samples, so that
/// record_sample() does not allocate.
PantographHistory make_history(const MovingPantograph& pantograph, size_t num_samples);

/// Append one sample to a pantograph's history (both the modal and the FE method record
/// through this): time t (s), contact position x (m), contact force (N), wire height at the
/// contact (m) and every body's displacement from `state`. Does not allocate when the history
/// was reserved.
void record_sample(PantographHistory& history, const Pantograph& pantograph,
                   std::span<const double> state, double t, double x, double force,
                   double wire_height);

/// Build the MovingPantograph list from specs (keys "pantographs[i]").
std::vector<MovingPantograph> make_pantographs(const std::vector<PantographSpec>& specs);

}  // namespace pantosim
