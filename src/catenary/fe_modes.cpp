#include "pantosim/catenary/fe_modes.hpp"

#include <Spectra/SymGEigsShiftSolver.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "pantosim/error.hpp"

namespace pantosim {
namespace {

// Below this size the eigenproblem is solved dense (every eigenpair at once).
constexpr int kDenseSize = 200;
// Wanted eigenvalues per slice of the spectrum (docs/fe-model.md, "Natural modes").
constexpr int kSliceModes = 40;

std::string hz(double lambda) {
  return std::to_string(std::sqrt(std::max(lambda, 0.0)) / (2.0 * std::numbers::pi));
}

// K - sigma M and its LDL^T (indefinite, no pivoting).
struct Shifted {
  BandedMatrix matrix;
  BandedLdlt factor;
};

bool factor_at(const BandedMatrix& k, const BandedMatrix& m, double sigma, Shifted& s) {
  s.matrix = k;
  s.matrix.add_scaled(m, -sigma);
  return s.factor.factor(s.matrix, false);
}

// The number of eigenvalues of K phi = lambda M phi below sigma (Sylvester's law of inertia:
// the negative pivots of K - sigma M). A pivot near zero means sigma (nearly) is an
// eigenvalue: sigma is moved up by a relative 1e-10, doubled at each try, and updated to the
// value used.
int count_below(const BandedMatrix& k, const BandedMatrix& m, double& sigma, Shifted& s) {
  const double start = sigma;
  for (int attempt = 0; attempt < 16; ++attempt) {
    if (factor_at(k, m, sigma, s)) return s.factor.negative_pivots();
    sigma = start + (std::abs(start) + std::numeric_limits<double>::min()) * 1e-10 *
                        std::ldexp(1.0, attempt);
  }
  throw SimulationError("FE modes: K - sigma M cannot be factorised near " + hz(start) + " Hz");
}

// Spectra's operator of the shift-and-invert mode: y = (K - sigma M)^{-1} x. Made with the
// factor of K - sigma M at one shift already (count_below's), which set_shift() reuses for it.
class ShiftInvert {
 public:
  using Scalar = double;
  ShiftInvert(const BandedMatrix& k, const BandedMatrix& m, Shifted&& factored, double sigma)
      : k_(k), m_(m), shifted_(std::move(factored)), sigma_(sigma) {}
  Eigen::Index rows() const { return k_.size(); }
  Eigen::Index cols() const { return k_.size(); }
  void set_shift(double sigma) {
    if (sigma == sigma_) return;
    if (!factor_at(k_, m_, sigma, shifted_))
      throw SimulationError("FE modes: K - sigma M cannot be factorised at " + hz(sigma) + " Hz");
    sigma_ = sigma;
  }
  void perform_op(const double* x, double* y) const {
    std::copy(x, x + k_.size(), y);
    shifted_.factor.solve(y);
  }

 private:
  const BandedMatrix& k_;
  const BandedMatrix& m_;
  Shifted shifted_;
  double sigma_;  ///< the shift shifted_ is factorised at
};

// Spectra's product with B = M (by its diagonal alone when it is diagonal, a lumped mass: the
// M-inner products of the Lanczos iteration take a product each).
class MassProduct {
 public:
  using Scalar = double;
  explicit MassProduct(const BandedMatrix& m)
      : m_(m),
        diagonal_(std::all_of(m.lower_entries().begin(), m.lower_entries().end(),
                              [](double v) { return v == 0.0; })) {}
  Eigen::Index rows() const { return m_.size(); }
  Eigen::Index cols() const { return m_.size(); }
  void perform_op(const double* x, double* y) const {
    if (!diagonal_) {
      m_.multiply(x, y);
      return;
    }
    const double* d = m_.diagonal_entries().data();
    for (int i = 0; i < m_.size(); ++i) y[i] = d[i] * x[i];
  }

 private:
  const BandedMatrix& m_;
  bool diagonal_;
};

Eigen::MatrixXd dense(const BandedMatrix& a) {
  const int n = a.size();
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - a.bandwidth()); j <= i; ++j) d(i, j) = d(j, i) = a(i, j);
  }
  return d;
}

// The eigenpairs with lambda in [low, high) (exactly `wanted` of them, by the counts), by
// shift-and-invert Lanczos about the middle: the eigenvalues of the slice are the `wanted`
// nearest the shift, and a quarter more (at least 4) beyond them are asked for too, so that
// the slice's own converge well. (An exactly repeated eigenvalue, which a Lanczos iteration in
// exact arithmetic finds once, is found as often as it occurs through round-off and the
// restarts: FeModes.RepeatedEigenvaluesAreFoundAsOftenAsTheyOccur. The count would tell if not.)
void solve_slice(const BandedMatrix& k, const BandedMatrix& m, double low, double high, int wanted,
                 double tolerance, std::vector<double>& values,
                 std::vector<Eigen::VectorXd>& vectors, int& iterations) {
  const int n = k.size();
  Shifted factored;
  double sigma = 0.5 * (low + high);
  count_below(k, m, sigma, factored);  // a shift at which K - sigma M factorises
  const int nev = std::min(wanted + std::max(4, wanted / 4), n - 2);
  const int ncv = std::min(n, std::max(2 * nev + 1, nev + 20));
  ShiftInvert op(k, m, std::move(factored), sigma);
  MassProduct mass(m);
  Spectra::SymGEigsShiftSolver<ShiftInvert, MassProduct, Spectra::GEigsMode::ShiftInvert> solver(
      op, mass, nev, ncv, sigma);
  std::mt19937 generator(12345);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd start(n);
  for (int i = 0; i < n; ++i) start(i) = uniform(generator);
  solver.init(start.data());
  solver.compute(Spectra::SortRule::LargestMagn, 500, tolerance, Spectra::SortRule::SmallestAlge);
  iterations += static_cast<int>(solver.num_iterations());
  const Eigen::VectorXd lambda = solver.eigenvalues();
  const Eigen::MatrixXd phi = solver.eigenvectors();
  // The slice's own: the `wanted` converged ones nearest the shift. Each must lie in the slice
  // (to 1e-8 of its bounds, so that round-off at a bound does not count a mode in neither or in
  // both slices); a mode the iteration missed would be replaced by one from outside, and so is
  // caught too.
  std::vector<Eigen::Index> nearest(static_cast<size_t>(lambda.size()));
  for (Eigen::Index j = 0; j < lambda.size(); ++j) nearest[static_cast<size_t>(j)] = j;
  std::stable_sort(nearest.begin(), nearest.end(), [&](Eigen::Index a, Eigen::Index b) {
    return std::abs(lambda(a) - sigma) < std::abs(lambda(b) - sigma);
  });
  int inside = 0;
  for (size_t i = 0; i < nearest.size() && i < static_cast<size_t>(wanted); ++i) {
    const double l = lambda(nearest[i]);
    if (l >= low * (1.0 - 1e-8) && l < high * (1.0 + 1e-8)) ++inside;
  }
  if (inside != wanted) {
    throw SimulationError("FE modes: the Lanczos iteration found " + std::to_string(inside) +
                          " of the " + std::to_string(wanted) + " modes between " + hz(low) +
                          " and " + hz(high) + " Hz");
  }
  for (int i = 0; i < wanted; ++i) {
    values.push_back(lambda(nearest[static_cast<size_t>(i)]));
    vectors.emplace_back(phi.col(nearest[static_cast<size_t>(i)]));
  }
}

}  // namespace

double FeModes::frequency_hz(int i) const { return omega(i) / (2.0 * std::numbers::pi); }

BandedEigenpairs lowest_eigenpairs(const BandedMatrix& k, const BandedMatrix& m, int max_count,
                                   double below, double tolerance) {
  const int n = k.size();
  if (m.size() != n || m.bandwidth() != k.bandwidth()) {
    throw std::invalid_argument("lowest_eigenpairs: K and M of different sizes or bandwidths");
  }
  BandedEigenpairs out;
  max_count = std::min(max_count, n);
  if (max_count < 1 || !(below > 0.0)) {
    if (!(below > 0.0)) out.counted = 0;  // K positive definite: no eigenvalue at or below 0
    out.vectors.resize(n, 0);
    return out;
  }
  Shifted s;
  double zero = 0.0;
  if (count_below(k, m, zero, s) != 0 || zero != 0.0) {
    throw SimulationError("FE modes: the stiffness matrix is not positive definite");
  }
  // The top of the spectrum wanted: `below`, or lower, where the count reaches max_count (by
  // doubling from the lowest diagonal ratio, then bisection in frequency).
  double top = below;
  int count = std::isfinite(below) ? count_below(k, m, top, s) : n + 1;
  if (std::isfinite(below)) out.counted = count;
  if (count > max_count) {
    double low = 0.0;
    double guess = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) guess = std::min(guess, k.diagonal(i) / m.diagonal(i));
    guess = std::min(guess, below);
    // Grow until at least max_count lie below (the count reaches n once the guess passes the
    // largest eigenvalue, so this ends).
    int c = count_below(k, m, guess, s);
    while (c < max_count && guess < below) {
      low = guess;
      guess = std::min(4.0 * guess, below);
      c = count_below(k, m, guess, s);
    }
    double high = guess;
    count = c;
    // Bisect in frequency until the top holds at most a slice's worth of modes too many.
    for (int it = 0; it < 60 && count > max_count + kSliceModes / 2; ++it) {
      double mid = std::pow(0.5 * (std::sqrt(low) + std::sqrt(high)), 2.0);
      const int cm = count_below(k, m, mid, s);
      if (cm >= max_count) {
        high = mid;
        count = cm;
      } else {
        low = mid;
      }
    }
    top = high;
  }
  if (count == 0) {
    out.vectors.resize(n, 0);
    return out;
  }

  std::vector<double> values;
  std::vector<Eigen::VectorXd> vectors;
  if (n <= kDenseSize) {
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(dense(k), dense(m));
    if (solver.info() != Eigen::Success) throw SimulationError("FE modes: dense solve failed");
    for (int j = 0; j < n; ++j) {
      if (solver.eigenvalues()(j) < top) {
        values.push_back(solver.eigenvalues()(j));
        vectors.emplace_back(solver.eigenvectors().col(j));
      }
    }
  } else {
    // Slices of [0, top) with at most kSliceModes eigenvalues each, cut in frequency (where a
    // line's modes lie about evenly), each counted.
    struct Slice {
      double low, high;
      int below_low, below_high;
    };
    std::vector<Slice> pending{{0.0, top, 0, count}};
    std::vector<Slice> slices;
    while (!pending.empty()) {
      Slice sl = pending.back();
      pending.pop_back();
      const int inside = sl.below_high - sl.below_low;
      if (inside == 0) continue;
      if (inside <= kSliceModes) {
        slices.push_back(sl);
        continue;
      }
      double mid = std::pow(0.5 * (std::sqrt(sl.low) + std::sqrt(sl.high)), 2.0);
      const int cm = count_below(k, m, mid, s);
      if (mid <= sl.low || mid >= sl.high) {  // cannot be cut further (a tight cluster)
        slices.push_back(sl);
        continue;
      }
      pending.push_back({mid, sl.high, cm, sl.below_high});
      pending.push_back({sl.low, mid, sl.below_low, cm});
    }
    for (const Slice& sl : slices) {
      solve_slice(k, m, sl.low, sl.high, sl.below_high - sl.below_low, tolerance, values, vectors,
                  out.iterations);
    }
    out.slices = static_cast<int>(slices.size());
  }
  // Ascending, the lowest max_count, each M-normalised with its largest entry positive.
  std::vector<int> order(values.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return values[static_cast<size_t>(a)] < values[static_cast<size_t>(b)];
  });
  const int kept = std::min(static_cast<int>(order.size()), max_count);
  out.values.resize(kept);
  out.vectors.resize(n, kept);
  Eigen::VectorXd mx(n);
  for (int j = 0; j < kept; ++j) {
    const size_t from = static_cast<size_t>(order[static_cast<size_t>(j)]);
    out.values(j) = values[from];
    Eigen::VectorXd v = vectors[from];
    m.multiply(v.data(), mx.data());
    v /= std::sqrt(v.dot(mx));
    Eigen::Index peak = 0;
    v.cwiseAbs().maxCoeff(&peak);
    if (v(peak) < 0.0) v = -v;
    out.vectors.col(j) = v;
  }
  return out;
}

namespace {

// K0 (absorbing ends held as anchored) and M of the line about its statics.
void line_matrices(const FeModel& model, const FeStatics& statics, BandedMatrix& k,
                   BandedMatrix& m) {
  const int n = model.num_dofs;
  k = fe_stiffness_with_droppers(model, statics);
  if (!model.static_held.empty()) {
    // Absorbing ends as anchored: a spring far stiffer than anything else at their w.
    double stiffest = 0.0;
    for (int i = 0; i < n; ++i) stiffest = std::max(stiffest, k.diagonal(i));
    for (int dof : model.static_held) {
      if (dof >= 0) k.add(dof, dof, 1e8 * stiffest);
    }
  }
  m = fe_mass_with_droppers(model, statics);
  BandedLdlt definite;
  if (!definite.factor(k)) {
    throw InputError(
        "catenary", "",
        "the FE stiffness matrix is not positive definite; check that every wire is held");
  }
}

FeModes to_modes(BandedEigenpairs&& pairs) {
  FeModes out;
  out.omega = pairs.values.cwiseMax(0.0).cwiseSqrt();
  out.shapes = std::move(pairs.vectors);
  out.iterations = pairs.iterations;
  return out;
}

}  // namespace

FeModes compute_fe_modes(const FeModel& model, const FeStatics& statics, int num_modes,
                         double tolerance) {
  const int n = model.num_dofs;
  if (num_modes < 1 || num_modes > n) {
    throw InputError("num_modes", std::to_string(num_modes), "must be in 1..number of DOFs");
  }
  BandedMatrix k;
  BandedMatrix m;
  line_matrices(model, statics, k, m);
  FeModes out = to_modes(
      lowest_eigenpairs(k, m, num_modes, std::numeric_limits<double>::infinity(), tolerance));
  out.modes_below = out.num_modes();  // max_hz stays infinite
  return out;
}

FeModes compute_fe_modes_below(const FeModel& model, const FeStatics& statics, double max_hz,
                               int max_modes) {
  if (max_modes < 1) throw InputError("max_modes", std::to_string(max_modes), "at least 1");
  BandedMatrix k;
  BandedMatrix m;
  line_matrices(model, statics, k, m);
  const double omega = 2.0 * std::numbers::pi * max_hz;
  // Just above max_hz, so that a mode at max_hz itself is kept.
  const double below = omega * omega * (1.0 + 1e-12);
  BandedEigenpairs pairs = lowest_eigenpairs(k, m, max_modes, below);
  const int counted = pairs.counted;
  FeModes out = to_modes(std::move(pairs));
  out.max_hz = max_hz;
  out.modes_below = counted;
  return out;
}

}  // namespace pantosim
