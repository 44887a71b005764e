// The FE natural modes' eigensolver (catenary/fe_modes.hpp): shift-and-invert Lanczos on
// counted slices of the spectrum, against analytic spectra and a dense solve.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "pantosim/case/case.hpp"
#include "pantosim/catenary/fe_modes.hpp"
#include "pantosim/catenary/line.hpp"
#include "support/fe_runs.hpp"
#include "support/source_tree.hpp"

namespace pantosim {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// K = tridiag(-1, 2, -1) of size n (a string of n inner nodes), M = I:
// lambda_j = 4 sin^2(j pi / (2 (n + 1))), phi_j(i) = sin(i j pi / (n + 1)).
BandedMatrix string_stiffness(int n) {
  BandedMatrix k(n, 1);
  for (int i = 0; i < n; ++i) {
    k.add(i, i, 2.0);
    if (i > 0) k.add(i, i - 1, -1.0);
  }
  return k;
}

BandedMatrix identity(int n, int b) {
  BandedMatrix m(n, b);
  for (int i = 0; i < n; ++i) m.add(i, i, 1.0);
  return m;
}

double string_eigenvalue(int j, int n) {
  const double s = std::sin(j * std::numbers::pi / (2.0 * (n + 1)));
  return 4.0 * s * s;
}

Eigen::MatrixXd dense_of(const BandedMatrix& a) {
  Eigen::MatrixXd d(a.size(), a.size());
  for (int i = 0; i < a.size(); ++i) {
    for (int j = 0; j < a.size(); ++j) d(i, j) = a(i, j);
  }
  return d;
}

// max_j |K phi_j - lambda_j M phi_j| / |K phi_j| and max |Phi^T M Phi - I|.
void expect_eigenpairs(const BandedMatrix& k, const BandedMatrix& m, const BandedEigenpairs& e,
                       double residual, double orthonormal) {
  const int n = k.size();
  Eigen::VectorXd kx(n), mx(n);
  double worst = 0.0;
  for (Eigen::Index j = 0; j < e.values.size(); ++j) {
    k.multiply(e.vectors.col(j).data(), kx.data());
    m.multiply(e.vectors.col(j).data(), mx.data());
    worst = std::max(worst, (kx - e.values(j) * mx).norm() / kx.norm());
  }
  EXPECT_LT(worst, residual);
  const Eigen::MatrixXd gram = e.vectors.transpose() * dense_of(m) * e.vectors;
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(gram.rows(), gram.cols());
  EXPECT_LT((gram - eye).cwiseAbs().maxCoeff(), orthonormal);
}

TEST(FeModes, InertiaCountsTheEigenvaluesBelowTheShift) {
  // K - sigma I for the string: negative pivots = eigenvalues below sigma.
  const int n = 300;
  const BandedMatrix k = string_stiffness(n);
  const BandedMatrix m = identity(n, 1);
  BandedLdlt f;
  // (Not 150: halfway between modes 150 and 151 is sigma = 2 exactly, where the first pivot,
  // 2 - sigma, is zero although the matrix is regular; a factorisation without pivoting then
  // fails, and count_below() moves sigma.)
  for (int j : {1, 17, 149, 299}) {
    // Halfway between eigenvalues j and j + 1: exactly j below.
    const double sigma = 0.5 * (string_eigenvalue(j, n) + string_eigenvalue(j + 1, n));
    BandedMatrix shifted = k;
    shifted.add_scaled(m, -sigma);
    EXPECT_FALSE(f.factor(shifted)) << "the definite factorisation refuses it";
    ASSERT_TRUE(f.factor(shifted, false)) << j;
    EXPECT_EQ(f.negative_pivots(), j);
  }
  // A pivot exactly zero is refused: at sigma = 2 the first pivot is 2 - sigma = 0.
  BandedMatrix zero_pivot = k;
  zero_pivot.add_scaled(m, -2.0);
  EXPECT_FALSE(f.factor(zero_pivot, false));
  // At an eigenvalue (to round-off) the matrix is singular: a pivot is (nearly) zero.
  BandedMatrix singular = k;
  singular.add_scaled(m, -string_eigenvalue(150, n));
  if (f.factor(singular, false)) {
    // Round-off may leave it just regular: then the count is 149 or 150.
    EXPECT_GE(f.negative_pivots(), 149);
    EXPECT_LE(f.negative_pivots(), 150);
  }
}

TEST(FeModes, LanczosSlicesGiveTheStringSpectrum) {
  const int n = 2000;
  const BandedMatrix k = string_stiffness(n);
  const BandedMatrix m = identity(n, 1);
  // The lowest 150 (four slices or more of at most 40).
  const BandedEigenpairs lowest = lowest_eigenpairs(k, m, 150, kInfinity);
  ASSERT_EQ(lowest.values.size(), 150);
  EXPECT_GE(lowest.slices, 4);
  for (int j = 1; j <= 150; ++j) {
    EXPECT_NEAR(lowest.values(j - 1) / string_eigenvalue(j, n), 1.0, 1e-9) << "mode " << j;
  }
  expect_eigenpairs(k, m, lowest, 1e-8, 1e-8);
  // Every one below a bound between modes 97 and 98.
  const double bound = 0.5 * (string_eigenvalue(97, n) + string_eigenvalue(98, n));
  const BandedEigenpairs below = lowest_eigenpairs(k, m, 1000, bound);
  ASSERT_EQ(below.values.size(), 97);
  EXPECT_NEAR(below.values(96) / string_eigenvalue(97, n), 1.0, 1e-9);
  // The shape of mode 5 (up to sign, unit norm since M = I).
  Eigen::VectorXd exact(n);
  for (int i = 0; i < n; ++i) exact(i) = std::sin((i + 1) * 5 * std::numbers::pi / (n + 1));
  exact.normalize();
  EXPECT_NEAR(std::abs(exact.dot(lowest.vectors.col(4))), 1.0, 1e-9);
}

TEST(FeModes, RepeatedEigenvaluesAreFoundAsOftenAsTheyOccur) {
  // Identical strings, uncoupled, interleaved (row c + copies i of string c): every eigenvalue
  // `copies` times. In exact arithmetic a Lanczos iteration would find each once; the counts
  // ask for all of them, and round-off and the restarts bring out the other copies.
  for (int copies : {2, 4}) {
    const int half = 600;
    const int n = copies * half;
    BandedMatrix k(n, copies);
    for (int i = 0; i < half; ++i) {
      for (int c = 0; c < copies; ++c) {
        k.add(copies * i + c, copies * i + c, 2.0);
        if (i > 0) k.add(copies * i + c, copies * (i - 1) + c, -1.0);
      }
    }
    const BandedMatrix m = identity(n, copies);
    const int wanted = 30 * copies;
    const BandedEigenpairs e = lowest_eigenpairs(k, m, wanted, kInfinity);
    ASSERT_EQ(e.values.size(), wanted);
    for (int j = 1; j <= 30; ++j) {
      const double exact = string_eigenvalue(j, half);
      for (int c = 0; c < copies; ++c) {
        EXPECT_NEAR(e.values(copies * (j - 1) + c) / exact, 1.0, 1e-9)
            << copies << " copies, mode " << j << ", copy " << c;
      }
    }
    expect_eigenpairs(k, m, e, 1e-8, 1e-8);
  }
}

TEST(FeModes, LanczosMatchesADenseSolveOnARandomPencil) {
  // A random banded pencil (K positive definite, M mass-like), n = 400, lowest 90.
  const int n = 400;
  const int b = 3;
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  BandedMatrix k(n, b);
  BandedMatrix m(n, b);
  for (int i = 0; i < n; ++i) {
    double row = 0.0;
    for (int j = std::max(0, i - b); j < i; ++j) {
      const double v = uniform(generator);
      k.add(i, j, v);
      m.add(i, j, 0.05 * uniform(generator));
      row += std::abs(v);
    }
    k.add(i, i, 2.0 * b + std::abs(uniform(generator)));
    m.add(i, i, 1.0 + 0.5 * std::abs(uniform(generator)));
  }
  const BandedEigenpairs e = lowest_eigenpairs(k, m, 90, kInfinity);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(dense_of(k), dense_of(m));
  ASSERT_EQ(e.values.size(), 90);
  for (int j = 0; j < 90; ++j) {
    EXPECT_NEAR(e.values(j) / dense.eigenvalues()(j), 1.0, 1e-10) << "eigenvalue " << j;
  }
  expect_eigenpairs(k, m, e, 1e-8, 1e-8);
}

TEST(FeModes, ConsistentMassBeamFrequenciesOnTheLanczosPath) {
  // A pinned beam under tension long enough (1,198 unknowns) for the Lanczos path, with the
  // consistent (banded) mass: omega_m^2 = (EI k^4 + T k^2) / rho, k = m pi / L; error O((kh)^4).
  const double L = 150.0, T = 20000.0, rho = 1.1, EI = 200.0;
  CatenarySpec c = test::fe_wire(L, T, rho, EI, 0.25);
  c.fe.mass_matrix = "consistent";
  const FeModel model = build_fe_model(c);
  ASSERT_GT(model.num_dofs, 1000);
  const FeModes modes = compute_fe_modes(model, solve_fe_statics(model), 60);
  ASSERT_EQ(modes.num_modes(), 60);
  EXPECT_EQ(modes.modes_below, 60);
  for (int j = 1; j <= 60; ++j) {
    const double k = j * std::numbers::pi / L;
    const double exact = std::sqrt((EI * k * k * k * k + T * k * k) / rho);
    EXPECT_NEAR(modes.omega(j - 1) / exact, 1.0, 1e-5) << "mode " << j;
  }
}

TEST(FeModes, EveryModeOfTheBenchmarkLineBelowTheBoundAndNoMore) {
  // The 2015 benchmark catenary (8,800 unknowns): the modes up to 5 Hz, each a solution, and
  // as many as the inertia of K - omega^2 M counts.
  const CatenaryLine line =
      build_line(read_case(test::kCases + "standards/benchmark-2015-320.toml").catenary);
  const FeModel& model = line.fe()->model;
  const FeModes modes = compute_fe_modes_below(model, line.fe()->statics, 5.0);
  ASSERT_GT(modes.num_modes(), 20);
  EXPECT_EQ(modes.modes_below, modes.num_modes());
  EXPECT_LE(modes.frequency_hz(modes.num_modes() - 1), 5.0);
  BandedMatrix k = fe_stiffness_with_droppers(model, line.fe()->statics);
  const BandedMatrix m = fe_mass_with_droppers(model, line.fe()->statics);
  ASSERT_TRUE(model.static_held.empty()) << "K0 here is the solver's only without absorbing ends";
  const double omega = 2.0 * std::numbers::pi * 5.0;
  BandedMatrix shifted = k;
  shifted.add_scaled(m, -omega * omega);
  BandedLdlt f;
  ASSERT_TRUE(f.factor(shifted, false));
  EXPECT_EQ(f.negative_pivots(), modes.num_modes());
  BandedEigenpairs pairs;
  pairs.values = modes.omega.array().square();
  pairs.vectors = modes.shapes;
  expect_eigenpairs(k, m, pairs, 1e-8, 1e-8);
}

}  // namespace
}  // namespace pantosim
