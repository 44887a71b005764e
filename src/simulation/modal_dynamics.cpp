// The modal method's side of a run: the kept modes of thesis Appendix A forced by the contact
// forces (B.5, B.6). The run loop (simulation.cpp) integrates them with the pantographs by RK4.

#include "pantosim/simulation/modal_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "../simd/kernels.hpp"
#include "pantosim/simulation/simulation.hpp"

namespace pantosim {
namespace {

// Largest value over the contact wire of sum_i phi_i(x)^2 / M_i: the inverse of the smallest
// effective point mass the kept modes give the wire (for the coupled step bound).
double max_point_flexibility(const ModalBasis& modes) {
  const int M = modes.sine_terms;
  const int num_points = 16 * M + 1;
  std::vector<double> s(static_cast<size_t>(M));
  const auto block = modes.wire_coefficients(modes.contact_wire);
  double best = 0.0;
  for (int k = 1; k + 1 < num_points; ++k) {
    sine_terms_at(modes.length * k / (num_points - 1), modes.length, M, s.data());
    const Eigen::Map<const Eigen::VectorXd> sv(s.data(), M);
    const Eigen::VectorXd phi = block.transpose() * sv;
    best = std::max(best, (phi.array().square() / modes.modal_mass.array()).sum());
  }
  return best;
}

}  // namespace

StepCheck check_step(const ModalBasis& modes, const std::vector<MovingPantograph>& pantographs) {
  StepCheck check;
  check.max_rate = modes.omega.size() > 0 ? modes.omega.maxCoeff() : 0.0;
  const double flexibility = max_point_flexibility(modes);
  for (const MovingPantograph& p : pantographs) {
    // Rigid-wire rates of the pantograph, raised by the wire's own flexibility under the strip.
    const double rigid = p.dynamics->max_rate();
    const double coupled = std::sqrt(rigid * rigid + p.dynamics->contact_stiffness() * flexibility);
    check.max_rate = std::max(check.max_rate, coupled);
  }
  check.max_stable_step = check.max_rate > 0.0 ? kRk4StabilityLimit / check.max_rate : 1.0;
  return check;
}

ModalDynamics make_modal_dynamics(const ModalLine& line,
                                  const std::vector<double>& snapshot_positions,
                                  const std::vector<double>& support_positions) {
  const ModalBasis& modes = line.modes;
  ModalDynamics d;
  d.length = line.model.length;
  d.num_modes = modes.num_modes();
  d.sine_terms = modes.sine_terms;
  d.num_wires = line.model.num_wires();
  d.contact_coefficients = modes.wire_coefficients(modes.contact_wire).transpose();
  d.wire_coefficients = modes.coefficients;
  d.inverse_modal_mass = modes.modal_mass.cwiseInverse();
  d.omega_squared = modes.omega.cwiseProduct(modes.omega);
  d.two_zeta_omega = 2.0 * modes.damping_ratio.cwiseProduct(modes.omega);
  const int M = d.sine_terms;
  const int num_points = static_cast<int>(snapshot_positions.size());
  d.snapshot_sines.resize(num_points, M);
  std::vector<double> s(static_cast<size_t>(M));
  for (int k = 0; k < num_points; ++k) {
    sine_terms_at(snapshot_positions[static_cast<size_t>(k)], d.length, M, s.data());
    for (int m = 0; m < M; ++m) d.snapshot_sines(k, m) = s[static_cast<size_t>(m)];
  }
  const int num_supports = static_cast<int>(support_positions.size());
  d.support_shapes.resize(num_supports, d.num_modes);
  for (int j = 0; j < num_supports; ++j) {
    for (int i = 0; i < d.num_modes; ++i) {
      d.support_shapes(j, i) =
          modes.shape(i, modes.contact_wire, support_positions[static_cast<size_t>(j)]);
    }
  }
  return d;
}

ModalScratch ModalDynamics::make_scratch(int num_points) const {
  ModalScratch s;
  s.sines = Eigen::VectorXd::Zero((sine_terms + 3) / 4 * 4);
  s.load = Eigen::MatrixXd::Zero(num_modes, num_points);
  s.located_at = Eigen::VectorXd::Constant(num_points, std::numeric_limits<double>::quiet_NaN());
  s.snapshot_work = Eigen::VectorXd::Zero(sine_terms);
  return s;
}

void ModalDynamics::locate(double x, int point, ModalScratch& s) const {
  double& located = s.located_at(point);
  if (x == located) return;
  located = x;
  double* load = s.load.col(point).data();
  if (x < 0.0 || x > length) {  // off the modelled line: the pinned ends hold the wire at zero
    for (int i = 0; i < num_modes; ++i) load[i] = 0.0;
    return;
  }
  // Mode shapes at the contact point: phi_i(x) = sum_m B_im sin(m pi x / L) (B.5).
  const double theta = std::numbers::pi * x / length;
  simd::simd_kernels().mode_shapes(num_modes, sine_terms, contact_coefficients.data(),
                                   std::sin(theta), std::cos(theta), s.sines.data(), load);
}

void ModalDynamics::wire_shape(const Eigen::VectorXd& y, int wire, ModalScratch& s,
                               std::span<double> out) const {
  // Sine amplitudes of the wire now: sum_i z_i A_im, then sampled along the line.
  const int N = num_modes;
  const int M = sine_terms;
  s.snapshot_work.noalias() =
      wire_coefficients.block(static_cast<Eigen::Index>(wire) * M, 0, M, N) * y.head(N);
  Eigen::Map<Eigen::VectorXd> values(out.data(), snapshot_sines.rows());
  values.noalias() = snapshot_sines * s.snapshot_work;
}

}  // namespace pantosim
