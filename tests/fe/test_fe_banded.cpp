// Band solvers of the FE catenary: the two-sided factorisation agrees with the one-sided one
// and with the matrix (residuals), for every small bandwidth and sizes around the switch to
// two-sided solving.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "pantosim/catenary/fe_banded.hpp"

namespace pantosim {
namespace {

// Random symmetric, strictly diagonally dominant (so positive definite) band matrix.
BandedMatrix random_band(int n, int b, std::mt19937& generator) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  BandedMatrix a(n, b);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - b); j < i; ++j) a.add(i, j, uniform(generator));
  }
  for (int i = 0; i < n; ++i) {
    double off = 0.0;
    for (int j = std::max(0, i - b); j <= std::min(n - 1, i + b); ++j) {
      if (j != i) off += std::abs(a(i, j));
    }
    a.add(i, i, off + 0.1 + std::abs(uniform(generator)));
  }
  return a;
}

TEST(FeBanded, TwoSidedSolveMatchesTheMatrix) {
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int b = 1; b <= 13; ++b) {
    for (int n : {3, 8 * b + 7, 8 * b + 8, 8 * b + 9, 301, 302}) {
      const BandedMatrix a = random_band(n, b, generator);
      BandedLdlt one;
      BandedTwoSidedLdlt two;
      ASSERT_TRUE(one.factor(a));
      ASSERT_TRUE(two.factor(a));
      std::vector<double> r(static_cast<size_t>(n));
      for (double& v : r) v = uniform(generator);
      std::vector<double> x1 = r;
      std::vector<double> x2 = r;
      one.solve(x1.data());
      two.solve(x2.data());
      std::vector<double> ax(static_cast<size_t>(n));
      a.multiply(x2.data(), ax.data());
      for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(ax[static_cast<size_t>(i)], r[static_cast<size_t>(i)], 1e-12) << "b " << b << " n " << n << " row " << i;
        EXPECT_NEAR(x2[static_cast<size_t>(i)], x1[static_cast<size_t>(i)], 1e-12) << "b " << b << " n " << n << " row " << i;
      }
    }
  }
}

TEST(FeBanded, TwoSidedRejectsAnIndefiniteMatrix) {
  BandedMatrix a(100, 2);
  for (int i = 0; i < 100; ++i) a.add(i, i, i == 50 ? -1.0 : 4.0);
  BandedTwoSidedLdlt two;
  EXPECT_FALSE(two.factor(a));
}

}  // namespace
}  // namespace pantosim
