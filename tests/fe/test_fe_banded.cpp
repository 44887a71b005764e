// Band solvers of the FE catenary: the partitioned factorisation agrees with the one-sided one
// and with the matrix (residuals), for every SIMD variant this processor runs, every small
// bandwidth and sizes around the switch to partitioned solving.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "pantosim/catenary/fe_banded.hpp"
#include "support/band_matrices.hpp"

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
          const BandedMatrix a =
              kind == 0 ? random_band(n, b, generator) : test::mass_dominated_band(n, b, generator);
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
          // bands from the separator whatever the size (about 8 b rows each way here).
          if (kind == 1 && lanes.lanes() > 1) {
            EXPECT_LE(lanes.spike_rows(), 24 * b) << variant << " b " << b << " n " << n;
          }
        }
      }
    }
  }
}

// The product in the partitioned solver's storage order equals the natural-order product, for
// every SIMD variant, with the product's bandwidth below, at and above the layout's, and with
// distances from the diagonal that are empty or rare (left to the list) or dense (the lanes
// kernel): within 2 (2b + 1) eps sum_j |a_ij x_j| per row (the two sums add the same terms in
// different orders).
TEST(FeBanded, StoredProductMatchesTheNaturalProductForEveryVariant) {
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (const std::string& variant : available_simd_variants()) {
    for (int b = 1; b <= 7; ++b) {
      for (int n : {3, 40 * b + 31, 997, 2000}) {
        BandedPartitionedLdlt layout;
        ASSERT_TRUE(layout.factor(test::mass_dominated_band(n, b, generator), variant));
        for (int pb : {std::max(1, b - 1), b, b + 2}) {
          // Distance 1 rare (every 50th row), distance 2 empty, the others dense.
          BandedMatrix a(n, pb);
          for (int i = 0; i < n; ++i) {
            a.add(i, i, uniform(generator));
            for (int c = std::max(0, i - pb); c < i; ++c) {
              const int d = i - c;
              if ((d == 1 && i % 50 != 0) || (d == 2 && pb > 2)) continue;
              a.add(i, c, uniform(generator));
            }
          }
          const StoredBandedProduct product(a, layout);
          std::vector<double> x(static_cast<size_t>(n));
          for (double& v : x) v = uniform(generator);
          std::vector<double> want(static_cast<size_t>(n));
          a.multiply(x.data(), want.data());
          const size_t stored = static_cast<size_t>(layout.storage_size());
          std::vector<double> xs(stored, 0.0);
          std::vector<double> ys(stored, 1.0);  // every entry must be written
          for (int i = 0; i < n; ++i)
            xs[static_cast<size_t>(layout.storage_index(i))] = x[static_cast<size_t>(i)];
          product.multiply(xs.data(), ys.data());
          std::vector<char> is_row(stored, 0);
          for (int i = 0; i < n; ++i) {
            const size_t k = static_cast<size_t>(layout.storage_index(i));
            is_row[k] = 1;
            double scale = 0.0;
            for (int c = std::max(0, i - pb); c <= std::min(n - 1, i + pb); ++c)
              scale += std::abs(a(i, c) * x[static_cast<size_t>(c)]);
            const double tolerance = 2.0 * (2 * pb + 1) * 2.220446049250313e-16 * scale;
            ASSERT_NEAR(ys[k], want[static_cast<size_t>(i)], tolerance)
                << variant << " b " << b << " product bandwidth " << pb << " n " << n << " row "
                << i;
          }
          for (size_t k = 0; k < stored; ++k) {
            if (!is_row[k]) {
              ASSERT_EQ(ys[k], 0.0) << variant << " padding entry " << k;
            }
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

// Droppers going slack change S by c g g^T, g = e_upper - e_lower: the low-rank solver must
// give the solution of the updated matrix, for full and local right-hand sides, with terms
// whose ends are fixed (-1), zero coefficients (skipped) and terms replaced between solves.
TEST(FeBanded, UpdatedSolverMatchesTheUpdatedMatrix) {
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const int n = 3000;
  const int b = 5;
  const BandedMatrix a = test::mass_dominated_band(n, b, generator);
  BandedUpdatedSolver solver;
  ASSERT_TRUE(solver.factor(a));
  const std::vector<std::vector<int>> uppers{{100, 1500, 2995, 40}, {7, 2000}};
  const std::vector<std::vector<int>> lowers{{103, 1502, -1, 41}, {-1, 2003}};
  const std::vector<std::vector<double>> coefficients{{-0.3, -0.4, 0.3, 0.0}, {-0.2, 0.7}};
  for (size_t set = 0; set < uppers.size(); ++set) {
    ASSERT_TRUE(solver.set_updates(uppers[set], lowers[set], coefficients[set]));
    BandedMatrix updated = a;
    int terms = 0;
    for (size_t k = 0; k < uppers[set].size(); ++k) {
      const double c = coefficients[set][k];
      if (c == 0.0) continue;
      ++terms;
      const int up = uppers[set][k];
      const int lo = lowers[set][k];
      if (up >= 0) updated.add(up, up, c);
      if (lo >= 0) updated.add(lo, lo, c);
      if (up >= 0 && lo >= 0) updated.add(up, lo, -c);
    }
    EXPECT_EQ(solver.updates(), terms);
    BandedLdlt direct;
    ASSERT_TRUE(direct.factor(updated));
    std::vector<double> r(static_cast<size_t>(n));
    for (double& v : r) v = uniform(generator);
    std::vector<double> x1 = r;
    std::vector<double> x2 = r;
    direct.solve(x1.data());
    solver.solve(x2.data());
    for (int i = 0; i < n; ++i)
      ASSERT_NEAR(x2[static_cast<size_t>(i)], x1[static_cast<size_t>(i)], 1e-12)
          << set << " row " << i;
    // A local load next to an updated term.
    const int idx[2] = {uppers[set][0] + 1, uppers[set][0] + 2};
    const double val[2] = {1.0, -0.5};
    std::vector<double> out(static_cast<size_t>(n), 0.0);
    std::vector<double> work(static_cast<size_t>(n), 0.0);
    std::vector<double> full(static_cast<size_t>(n), 0.0);
    full[static_cast<size_t>(idx[0])] = val[0];
    full[static_cast<size_t>(idx[1])] = val[1];
    direct.solve(full.data());
    // A truncated response against the direct solution: zero outside [first, last], where the
    // direct one is negligible, and the scratch left zero.
    const auto expect_response = [&](const std::vector<double>& x, int first, int last,
                                     const char* what) {
      for (int i = 0; i < n; ++i) {
        const double expected = full[static_cast<size_t>(i)];
        if (i < first || i > last) {
          EXPECT_EQ(x[static_cast<size_t>(i)], 0.0) << what << ", row " << i;
          EXPECT_LE(std::abs(expected), 1e-13) << what << ", truncated row " << i;
        } else {
          ASSERT_NEAR(x[static_cast<size_t>(i)], expected, 1e-13)
              << set << " " << what << ", row " << i;
        }
        EXPECT_EQ(work[static_cast<size_t>(i)], 0.0);
      }
    };
    int first = 0;
    int last = -1;
    solver.solve_local(idx, val, 2, 1e-14, out.data(), work.data(), first, last);
    expect_response(out, first, last, "local solve");
    // The same load as a combination of the base matrix's unit responses (base_response), then
    // the updates' correction (correct_local), as the FE step builds its contact responses.
    std::vector<double> combined(static_cast<size_t>(n), 0.0);
    std::vector<double> unit(static_cast<size_t>(n), 0.0);
    int c_first = n;
    int c_last = -1;
    for (int k = 0; k < 2; ++k) {
      int f = 0;
      int l = -1;
      solver.base_response(idx[k], 1e-14, unit.data(), work.data(), f, l);
      for (int i = f; i <= l; ++i) {
        combined[static_cast<size_t>(i)] += val[k] * unit[static_cast<size_t>(i)];
        unit[static_cast<size_t>(i)] = 0.0;
      }
      c_first = std::min(c_first, f);
      c_last = std::max(c_last, l);
    }
    solver.correct_local(combined.data(), c_first, c_last);
    expect_response(combined, c_first, c_last, "combined");
  }
}

}  // namespace
}  // namespace pantosim
