#include "pantosim/catenary/modes.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "../simd/kernels.hpp"
#include "pantosim/error.hpp"

namespace pantosim {

void sine_terms_at(double x, double length, int num_terms, double* out) {
  if (num_terms <= 0) return;
  const double theta = std::numbers::pi * x / length;
  const double s1 = std::sin(theta);
  out[0] = s1;
  if (num_terms == 1) return;
  // sin((m+1) t) = 2 cos(t) sin(m t) - sin((m-1) t)
  const double two_cos = 2.0 * std::cos(theta);
  out[1] = two_cos * s1;
  for (int m = 2; m < num_terms; ++m) out[m] = two_cos * out[m - 1] - out[m - 2];
}

double bare_wire_frequency_hz(const WireSpec& wire, double length, int m) {
  const double k = m * std::numbers::pi / length;  // wave number of term m
  const double omega = k * std::sqrt(wire.tension / wire.linear_density +
                                     wire.bending_stiffness * k * k / wire.linear_density);
  return omega / (2.0 * std::numbers::pi);
}

FourierLagrangeMatrices assemble_fourier_lagrange(const CatenaryModel& model, int sine_terms) {
  const int M = sine_terms;
  const int n = model.num_wires() * M;
  const double L = model.length;
  const double pi = std::numbers::pi;
  FourierLagrangeMatrices out;
  out.sine_terms = M;
  out.mass = Eigen::MatrixXd::Zero(n, n);
  out.stiffness = Eigen::MatrixXd::Zero(n, n);

  // Wire terms (A.15, A.30, A.37 with the pi^4 restored): orthogonal sines give diagonals.
  for (int w = 0; w < model.num_wires(); ++w) {
    const WireSpec& wire = model.wires[static_cast<size_t>(w)];
    for (int m = 1; m <= M; ++m) {
      const int i = w * M + (m - 1);
      const double mm = static_cast<double>(m) * m;
      out.mass(i, i) = wire.linear_density * L / 2.0;
      out.stiffness(i, i) = wire.tension * pi * pi * mm / (2.0 * L) +
                            wire.bending_stiffness * std::pow(pi, 4) * mm * mm / (2.0 * L * L * L);
    }
  }

  // Point elements (A.41, A.43): a spring of stiffness k stretched by d = g . a, g the sine
  // vector of wire a minus that of wire b, adds k g g^T to the stiffness; a point mass m adds
  // m s s^T to the mass, s the sine vector of its wire. Summed as G G^T with columns sqrt(k) g
  // (k, m > 0: build_catenary checks them), kBlock elements at a time: one matrix product per
  // block instead of one rank-1 update per element. Lower triangles, mirrored at the end.
  constexpr int kBlock = 128;
  Eigen::MatrixXd G(n, kBlock);
  std::vector<double> s(static_cast<size_t>(M));
  int filled = 0;
  const auto flush = [&](Eigen::MatrixXd& target) {
    if (filled > 0) target.selfadjointView<Eigen::Lower>().rankUpdate(G.leftCols(filled));
    filled = 0;
  };
  const auto add = [&](Eigen::MatrixXd& target, int wire_a, int wire_b, double x, double weight) {
    sine_terms_at(x, L, M, s.data());
    const double root = std::sqrt(weight);
    auto g = G.col(filled);
    g.setZero();
    for (int m = 0; m < M; ++m) {
      g(wire_a * M + m) += root * s[static_cast<size_t>(m)];
      if (wire_b >= 0) g(wire_b * M + m) -= root * s[static_cast<size_t>(m)];
    }
    if (++filled == kBlock) flush(target);
  };
  for (const PointSpring& p : model.supports)
    add(out.stiffness, p.wire_a, p.wire_b, p.position, p.stiffness);
  for (const PointSpring& p : model.droppers)
    add(out.stiffness, p.wire_a, p.wire_b, p.position, p.stiffness);
  flush(out.stiffness);
  for (const PointMass& p : model.point_masses) add(out.mass, p.wire, -1, p.position, p.mass);
  flush(out.mass);
  for (Eigen::MatrixXd* target : {&out.stiffness, &out.mass}) {
    for (int j = 1; j < n; ++j) {
      for (int i = 0; i < j; ++i) (*target)(i, j) = (*target)(j, i);
    }
  }
  return out;
}

double ModalBasis::frequency_hz(int i) const { return omega(i) / (2.0 * std::numbers::pi); }

Eigen::Block<const Eigen::MatrixXd> ModalBasis::wire_coefficients(int wire) const {
  return coefficients.block(wire * sine_terms, 0, sine_terms, coefficients.cols());
}

double ModalBasis::shape(int mode, int wire, double x) const {
  if (x < 0.0 || x > length) return 0.0;
  double y = 0.0;
  for (int m = 1; m <= sine_terms; ++m) {
    y += coefficients(wire * sine_terms + (m - 1), mode) *
         std::sin(m * std::numbers::pi * x / length);
  }
  return y;
}

ModalBasis compute_modes(const CatenaryModel& model) { return compute_modes(model, model.modal); }

namespace {

/// Hz, the spurious-mode threshold of the series with M terms (docs/model.md).
double spurious_threshold_hz(const CatenaryModel& model, int M) {
  double highest_term = 0.0;
  for (const WireSpec& w : model.wires)
    highest_term = std::max(highest_term, bare_wire_frequency_hz(w, model.length, M));
  return 2.0 * highest_term;
}

/// The physical frequencies (Hz, ascending: the candidates below the spurious threshold) of the
/// series with M sine terms, without vectors.
Eigen::VectorXd physical_frequencies(const CatenaryModel& model, int M) {
  const FourierLagrangeMatrices fl = assemble_fourier_lagrange(model, M);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(
      fl.stiffness, fl.mass, Eigen::EigenvaluesOnly | Eigen::Ax_lBx);
  if (solver.info() != Eigen::Success) {
    throw InputError("catenary", "",
                     "the modal eigenproblem did not converge; check the wire data");
  }
  const Eigen::VectorXd f =
      solver.eigenvalues().cwiseMax(0.0).cwiseSqrt() / (2.0 * std::numbers::pi);
  const double threshold = spurious_threshold_hz(model, M);
  Eigen::Index n = 0;
  while (n < f.size() && f(n) <= threshold) ++n;
  return f.head(n);
}

/// The kept modes at M sine terms, and every candidate frequency (Hz, ascending) for the next
/// level's estimate. `kept_ok` is false (and the basis empty) when the level cannot give what
/// the spec asks (too few physical modes, none below the cut-off); with `must` such a level
/// throws the InputError instead.
struct Level {
  ModalBasis basis;
  Eigen::VectorXd frequencies;
  std::vector<int> kept;  ///< indices of the kept modes among the candidates
  bool kept_ok = false;
};

Level solve_level(const CatenaryModel& model, const ModalSpec& modal, int M, bool must) {
  const int W = model.num_wires();
  const FourierLagrangeMatrices fl = assemble_fourier_lagrange(model, M);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(fl.stiffness, fl.mass);
  if (solver.info() != Eigen::Success) {
    throw InputError("catenary", "",
                     "the modal eigenproblem did not converge; check the wire data");
  }
  const Eigen::VectorXd& lambda = solver.eigenvalues();  // ascending
  Level level;
  level.frequencies = lambda.cwiseMax(0.0).cwiseSqrt() / (2.0 * std::numbers::pi);

  // Spurious family: candidates far above what the truncated series can represent on any wire
  // (docs/model.md, "Which modes are physical").
  const double threshold = spurious_threshold_hz(model, M);

  std::vector<int>& keep = level.kept;
  int num_physical = 0;
  for (int i = 0; i < lambda.size(); ++i) {
    const double f = level.frequencies(i);
    if (f > threshold) continue;
    ++num_physical;
    if (modal.cutoff_frequency > 0.0 && f > modal.cutoff_frequency) continue;
    keep.push_back(i);
  }
  if (modal.num_modes > 0) {
    if (static_cast<int>(keep.size()) < modal.num_modes) {
      if (!must) return level;
      throw InputError(
          "catenary.modal.num_modes", std::to_string(modal.num_modes),
          fmt::format("only {} physical modes exist{} with {} sine terms; ask for at "
                      "most {} or use more sine terms",
                      keep.size(),
                      modal.cutoff_frequency > 0.0
                          ? fmt::format(" below {} Hz", format_value(modal.cutoff_frequency))
                          : "",
                      M, keep.size()));
    }
    keep.resize(static_cast<size_t>(modal.num_modes));
  }
  if (keep.empty()) {
    if (!must) return level;
    throw InputError("catenary.modal.cutoff_hz", format_value(modal.cutoff_frequency),
                     "keeps no mode; raise the cut-off");
  }
  level.kept_ok = true;
  level.frequencies.conservativeResize(num_physical);  // physical ones: a prefix, ascending

  ModalBasis& basis = level.basis;
  basis.length = model.length;
  basis.num_wires = W;
  basis.sine_terms = M;
  basis.contact_wire = model.contact_wire;
  basis.num_candidates = static_cast<int>(lambda.size());
  basis.num_physical = num_physical;
  basis.spurious_threshold = threshold;
  basis.tolerance = modal.tolerance;
  const int N = static_cast<int>(keep.size());
  basis.omega.resize(N);
  basis.modal_mass.resize(N);
  basis.damping_ratio = Eigen::VectorXd::Constant(N, modal.damping_ratio);
  basis.coefficients.resize(W * M, N);

  // Sample every wire at 16 points per half-wave of the highest term to scale each shape to a
  // largest displacement of +1 (per mode, the first sample of largest magnitude over the wires
  // in order sets the sign). All kept modes of a wire at a point at once, by the SIMD kernel the
  // run's contact-point query uses.
  const int num_samples = 16 * M + 1;
  const simd::Kernels& kernels = simd::simd_kernels();
  Eigen::MatrixXd shapes_of_wire(N, M);  // row i: mode i's sine amplitudes on one wire
  std::vector<double> sines(static_cast<size_t>((M + 3) / 4 * 4));
  Eigen::VectorXd at_point(N);
  Eigen::VectorXd peak = Eigen::VectorXd::Zero(N);
  for (int w = 0; w < W; ++w) {
    for (int j = 0; j < N; ++j) {
      shapes_of_wire.row(j) =
          solver.eigenvectors().col(keep[static_cast<size_t>(j)]).segment(w * M, M).transpose();
    }
    for (int k = 0; k < num_samples; ++k) {
      const double theta = std::numbers::pi * k / (num_samples - 1);
      kernels.mode_shapes(N, M, shapes_of_wire.data(), std::sin(theta), std::cos(theta),
                          sines.data(), at_point.data());
      for (int j = 0; j < N; ++j) {
        if (std::abs(at_point(j)) > std::abs(peak(j))) peak(j) = at_point(j);
      }
    }
  }
  for (int j = 0; j < N; ++j) {
    const int i = keep[static_cast<size_t>(j)];
    const Eigen::VectorXd phi = solver.eigenvectors().col(i) / peak(j);
    basis.coefficients.col(j) = phi;
    basis.omega(j) = std::sqrt(std::max(lambda(i), 0.0));
    basis.modal_mass(j) = phi.dot(fl.mass * phi);
  }
  return level;
}

/// The estimated error of the kept modes of `level` against the physical modes at M/2: the i-th
/// frequency of the smaller series is never below the i-th of the larger one (the sine terms of
/// M/2 are a subspace of those of M: Cauchy interlacing), so the change is compared index by
/// index; a kept mode that the smaller series has no physical counterpart for is not resolved
/// there (an infinite error).
void estimate_error(Level& level, const Eigen::VectorXd& coarse, int coarse_terms) {
  ModalBasis& basis = level.basis;
  basis.reference_sine_terms = coarse_terms;
  basis.estimated_error = 0.0;
  basis.error_mode = -1;
  for (size_t j = 0; j < level.kept.size(); ++j) {
    const int i = level.kept[j];
    const double f = level.frequencies(i);
    const double change = i < coarse.size() && f > 0.0 ? std::abs(coarse(i) - f) / f
                                                       : std::numeric_limits<double>::infinity();
    if (basis.error_mode < 0 || change > basis.estimated_error) {
      basis.estimated_error = change;
      basis.error_mode = static_cast<int>(j);
    }
  }
}

}  // namespace

int first_sine_terms(const CatenaryModel& model, const ModalSpec& modal) {
  double terms = 0.0;
  if (modal.cutoff_frequency > 0.0) {
    double slowest = std::numeric_limits<double>::infinity();
    for (const WireSpec& w : model.wires) {
      slowest = std::min(slowest, std::sqrt(w.tension / w.linear_density));
    }
    terms = 2.0 * model.length * modal.cutoff_frequency / slowest;
  }
  if (modal.num_modes > 0) {
    terms = std::max(terms, 2.0 * modal.num_modes / std::max(1, model.num_wires()));
  }
  int M = 8;
  while (M < terms && 2 * M * model.num_wires() <= kMaxChosenModalUnknowns) M *= 2;
  return M;
}

ModalBasis compute_modes(const CatenaryModel& model, const ModalSpec& modal) {
  const int W = model.num_wires();
  const int max_terms = kMaxModalUnknowns / std::max(1, W);
  if (modal.sine_terms < 0 || modal.sine_terms > max_terms) {
    throw InputError("catenary.modal.sine_terms", std::to_string(modal.sine_terms),
                     fmt::format("must be an integer in 0..{} (0 = chosen from the line; at most "
                                 "{} sine-term unknowns over the {} wire{})",
                                 max_terms, kMaxModalUnknowns, W, W == 1 ? "" : "s"));
  }
  if (modal.sine_terms > 0) {
    // The case's own M, with its estimated error against M/2.
    const int M = modal.sine_terms;
    Level level = solve_level(model, modal, M, true);
    if (M >= 2) estimate_error(level, physical_frequencies(model, M / 2), M / 2);
    return std::move(level.basis);
  }
  if (modal.cutoff_frequency <= 0.0 && modal.num_modes <= 0) {
    throw InputError("catenary.modal.sine_terms", "0",
                     "choosing the sine terms needs the modes that must converge: give "
                     "cutoff_hz > 0 or num_modes > 0, or give sine_terms");
  }
  // Double M until the kept frequencies change by less than the tolerance since M/2, or the
  // automatic choice's budget is reached.
  int M = first_sine_terms(model, modal);
  Eigen::VectorXd coarse = physical_frequencies(model, M / 2);
  for (;;) {
    const bool last = 2 * M * W > kMaxChosenModalUnknowns;
    Level level = solve_level(model, modal, M, last);
    if (level.kept_ok) {
      estimate_error(level, coarse, M / 2);
      if (last || level.basis.converged()) {
        level.basis.sine_terms_chosen = true;
        return std::move(level.basis);
      }
    }
    if (!level.kept_ok) {  // the basis was not filled: keep only the physical prefix
      const double threshold = spurious_threshold_hz(model, M);
      Eigen::Index n = 0;
      while (n < level.frequencies.size() && level.frequencies(n) <= threshold) ++n;
      level.frequencies.conservativeResize(n);
    }
    coarse = std::move(level.frequencies);
    M *= 2;
  }
}

std::vector<Diagnostic> modal_convergence_diagnostics(const ModalBasis& modes,
                                                      const ModalSpec& modal) {
  std::vector<Diagnostic> out;
  if (modes.converged() || modes.reference_sine_terms == 0) return out;
  if (!modes.sine_terms_chosen && modal.unconverged_on_purpose) return out;
  const std::string error =
      std::isinf(modes.estimated_error)
          ? fmt::format("mode {} ({:.4g} Hz) has no physical counterpart at {} terms",
                        modes.error_mode + 1, modes.frequency_hz(modes.error_mode),
                        modes.reference_sine_terms)
          : fmt::format("estimated error {:.2g} % (mode {}, {:.4g} Hz, against {} terms)",
                        100.0 * modes.estimated_error, modes.error_mode + 1,
                        modes.frequency_hz(modes.error_mode), modes.reference_sine_terms);
  Diagnostic d;
  d.key = "catenary.modal.sine_terms";
  d.value = std::to_string(modes.sine_terms);
  if (modes.sine_terms_chosen) {
    d.value += " (chosen)";
    d.message = fmt::format(
        "the kept frequencies are not converged to {} %: {}; the automatic choice stops at {} "
        "sine-term unknowns; give sine_terms (up to {} unknowns), fewer modes (cutoff_hz, "
        "num_modes), or use catenary.method = \"fe\"",
        format_value(100.0 * modal.tolerance), error, kMaxChosenModalUnknowns, kMaxModalUnknowns);
  } else {
    d.message = fmt::format(
        "the kept frequencies are not converged to {} %: {}; leave sine_terms out to choose "
        "it from the line, or set unconverged_on_purpose = true if this M is meant",
        format_value(100.0 * modal.tolerance), error);
  }
  out.push_back(std::move(d));
  return out;
}

}  // namespace pantosim
