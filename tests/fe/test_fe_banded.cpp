// Band solvers of the FE catenary: the partitioned factorisation agrees with the one-sided one
// and with the matrix (residuals), for every SIMD variant this processor runs, every small
// bandwidth and sizes around the switch to partitioned solving.

#include <gtest/gtest.h>

#include <random>
#include <string>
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

// A band matrix like the FE step's iteration matrix: mass-dominated, so its inverse decays
// fast and the partitioned solver's spikes are short.
BandedMatrix mass_dominated_band(int n, int b, std::mt19937& generator) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  BandedMatrix a(n, b);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - b); j < i; ++j) a.add(i, j, 0.01 * uniform(generator));
    a.add(i, i, 1.0 + 0.5 * std::abs(uniform(generator)));
  }
  return a;
}

TEST(FeBanded, PartitionedSolveMatchesTheMatrixForEveryVariant) {
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const std::vector<std::string> variants = available_simd_variants();
  ASSERT_FALSE(variants.empty());
  EXPECT_EQ(variants.front(), "baseline");
  for (const std::string& variant : variants) {
    for (int b = 1; b <= 11; ++b) {
      for (int n : {3, 40 * b + 31, 40 * b + 80, 997, 2000}) {
        for (int kind = 0; kind < 2; ++kind) {
          const BandedMatrix a = kind == 0 ? random_band(n, b, generator) : mass_dominated_band(n, b, generator);
          BandedLdlt one;
          BandedPartitionedLdlt lanes;
          ASSERT_TRUE(one.factor(a));
          ASSERT_TRUE(lanes.factor(a, variant));
          std::vector<double> r(static_cast<size_t>(n));
          for (double& v : r) v = uniform(generator);
          std::vector<double> x1 = r;
          std::vector<double> x2 = r;
          one.solve(x1.data());
          lanes.solve(x2.data());
          std::vector<double> ax(static_cast<size_t>(n));
          a.multiply(x2.data(), ax.data());
          for (int i = 0; i < n; ++i) {
            ASSERT_NEAR(ax[static_cast<size_t>(i)], r[static_cast<size_t>(i)], 1e-12)
                << variant << " b " << b << " n " << n << " kind " << kind << " row " << i;
            ASSERT_NEAR(x2[static_cast<size_t>(i)], x1[static_cast<size_t>(i)], 1e-12)
                << variant << " b " << b << " n " << n << " kind " << kind << " row " << i;
          }
          if (n >= 997) {
            EXPECT_GT(lanes.lanes(), 1) << variant << " b " << b << " n " << n;
          }
          // Mass-dominated: the spikes are cut where they fall below 2^-60 of their peak, a few
          // bands from the separator whatever the size (about 8 b rows for this matrix).
          if (kind == 1 && lanes.lanes() > 1) {
            EXPECT_LE(lanes.spike_rows(), 12L * b * lanes.spikes()) << variant << " b " << b << " n " << n;
          }
        }
      }
    }
  }
}

TEST(FeBanded, PartitionedRejectsAnIndefiniteMatrix) {
  for (int bad : {5, 500, 1990}) {  // in the first interior, a middle one, the last one
    BandedMatrix a(2000, 2);
    for (int i = 0; i < 2000; ++i) a.add(i, i, i == bad ? -1.0 : 4.0);
    for (int i = 1; i < 2000; ++i) a.add(i, i - 1, 1.0);
    BandedPartitionedLdlt lanes;
    EXPECT_FALSE(lanes.factor(a)) << bad;
    EXPECT_FALSE(lanes.ok());
  }
}

}  // namespace
}  // namespace pantosim
