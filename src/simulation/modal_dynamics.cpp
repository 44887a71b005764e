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

// Largest value over the contact wire of F(x) = sum_i phi_i(x)^2 / M_i: the inverse of the
// smallest effective point mass the kept modes give the wire (for the coupled step bound), at
// the 16 M + 1 points x_k = k L / (16 M).
//
// With phi_i(x) = sum_m B_mi sin(m t), t = pi x / L, F = s^T G s where G = B D B^T, D =
// diag(1 / M_i), s_m = sin(m t); and sin(m t) sin(n t) = (cos((m - n) t) - cos((m + n) t)) / 2
// makes F a cosine polynomial of degree 2 M: F(t) = sum_q c_q cos(q t), c_q the sums of G
// along its diagonals |m - n| = q (plus) and anti-diagonals m + n = q (minus), halved. Forming
// G costs M^2 N (its lower triangle, by blocks of rows) and each point 2 M, instead of M N per
// point by the modes directly: at the default discretisation (M = 1024, N = 150) milliseconds
// instead of a third of a second.
double max_point_flexibility(const ModalBasis& modes) {
  const int M = modes.sine_terms;
  if (M <= 0 || modes.num_modes() == 0) return 0.0;
  const Eigen::MatrixXd scaled = modes.wire_coefficients(modes.contact_wire) *
                                 modes.modal_mass.cwiseSqrt().cwiseInverse().asDiagonal();
  // G's lower triangle by blocks of rows (M x 64 at a time, not M x M: 134 MB at M = 4096),
  // each pair m >= n once (0-based; terms m + 1 and n + 1).
  std::vector<double> c(static_cast<size_t>(2 * M + 1), 0.0);
  constexpr int kRows = 64;
  Eigen::MatrixXd rows;
  for (int m0 = 0; m0 < M; m0 += kRows) {
    const int count = std::min(kRows, M - m0);
    rows.noalias() = scaled.middleRows(m0, count) * scaled.topRows(m0 + count).transpose();
    for (int r = 0; r < count; ++r) {
      const int m = m0 + r;
      c[0] += 0.5 * rows(r, m);
      c[static_cast<size_t>(2 * m + 2)] -= 0.5 * rows(r, m);
      for (int n = 0; n < m; ++n) {  // G symmetric: (m, n) and (n, m) together
        c[static_cast<size_t>(m - n)] += rows(r, n);
        c[static_cast<size_t>(m + n + 2)] -= rows(r, n);
      }
    }
  }
  // F at a block of points at a time by Clenshaw's recurrence, b_q = c_q + 2 cos(t) b_{q+1} -
  // b_{q+2}, F = c_0 + cos(t) b_1 - b_2; the inner loop runs over the block's points.
  constexpr int kBlock = 64;
  const int intervals = 16 * M;
  double best = 0.0;
  double two_cos[kBlock], b1[kBlock], b2[kBlock];
  for (int first = 1; first < intervals; first += kBlock) {  // interior points: F = 0 at the ends
    const int count = std::min(kBlock, intervals - first);
    for (int k = 0; k < count; ++k) {
      two_cos[k] = 2.0 * std::cos(std::numbers::pi * (first + k) / intervals);
      b1[k] = 0.0;
      b2[k] = 0.0;
    }
    for (int q = 2 * M; q >= 1; --q) {
      const double cq = c[static_cast<size_t>(q)];
      for (int k = 0; k < count; ++k) {
        const double b0 = cq + two_cos[k] * b1[k] - b2[k];
        b2[k] = b1[k];
        b1[k] = b0;
      }
    }
    for (int k = 0; k < count; ++k) best = std::max(best, c[0] + 0.5 * two_cos[k] * b1[k] - b2[k]);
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
  d.support_shapes.resize(d.num_modes, num_supports);
  for (int j = 0; j < num_supports; ++j) {
    for (int i = 0; i < d.num_modes; ++i) {
      d.support_shapes(i, j) =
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
  s.motion = Eigen::VectorXd::Zero(2 * num_points);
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

void ModalDynamics::contact_motion(const Eigen::VectorXd& y, int point, const ModalScratch& s,
                                   double& height, double& velocity) const {
  double motion[2];
  simd::simd_kernels().modal_motion(num_modes, s.load.col(point).data(), y.data(),
                                    y.data() + num_modes, motion);
  height = motion[0];
  velocity = motion[1];
}

void ModalDynamics::stage(const Eigen::VectorXd& y, double c, const Eigen::VectorXd& k,
                          Eigen::VectorXd& stage, ModalScratch& s) const {
  simd::simd_kernels().rk4_stage_motion(static_cast<int>(y.size()), y.data(), c, k.data(),
                                        stage.data(), num_modes, static_cast<int>(s.load.cols()),
                                        s.load.data(), s.motion.data());
}

void ModalDynamics::rate(const Eigen::VectorXd& y, const ModalScratch& s,
                         const Eigen::VectorXd& forces, Eigen::VectorXd& dy) const {
  // M_i z'' + 2 zeta_i omega_i M_i z' + omega_i^2 M_i z = Q_i, Q_i = sum_c F_c phi_i(x_c)  (A.8, B.6)
  simd::simd_kernels().modal_rate(num_modes, static_cast<int>(s.load.cols()), s.load.data(),
                                  forces.data(), y.data(), inverse_modal_mass.data(),
                                  two_zeta_omega.data(), omega_squared.data(), dy.data());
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
