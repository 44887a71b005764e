#pragma once
/// \file
/// Band matrices for the solver tests, shared by several test files (one definition each: the
/// test target is a unity build).

#include <algorithm>
#include <cmath>
#include <random>

#include "pantosim/catenary/fe_banded.hpp"

namespace pantosim::test {

/// A band matrix like the FE step's iteration matrix: mass-dominated (diagonal in [1, 1.5],
/// off-diagonal entries below 0.01), so its inverse decays fast and the partitioned solver's
/// spikes are short.
inline BandedMatrix mass_dominated_band(int n, int b, std::mt19937& generator) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  BandedMatrix a(n, b);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - b); j < i; ++j) a.add(i, j, 0.01 * uniform(generator));
    a.add(i, i, 1.0 + 0.5 * std::abs(uniform(generator)));
  }
  return a;
}

}  // namespace pantosim::test
