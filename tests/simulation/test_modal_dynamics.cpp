// The modal method's contact-point query (ModalDynamics::locate): the mode shapes there, made by
// the SIMD kernel of this machine (ctest runs this file again with each narrower variant).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "pantosim/simulation/modal_dynamics.hpp"
#include "support/thesis_specs.hpp"

namespace pantosim {
namespace {

// phi_i(x) summed directly, sin(m pi x / L) by the library's sin for every term.
double direct_shape(const ModalDynamics& d, int mode, double x, double& bound) {
  double sum = 0.0;
  bound = 0.0;
  for (int m = 0; m < d.sine_terms; ++m) {
    const double term =
        d.contact_coefficients(mode, m) * std::sin((m + 1) * std::numbers::pi * x / d.length);
    sum += term;
    bound += std::abs(d.contact_coefficients(mode, m));
  }
  return sum;
}

void expect_shapes_match(int sine_terms) {
  CatenarySpec spec = test::thesis_baseline();
  spec.modal.sine_terms = sine_terms;
  spec.modal.num_modes = 0;
  spec.modal.unconverged_on_purpose = true;
  const CatenaryLine line = build_line(spec);
  const ModalDynamics d = make_modal_dynamics(*line.modal(), {}, {});
  ModalScratch s = d.make_scratch(1);
  const double L = d.length;
  // Both ends (where sin(theta) is smallest and a recurrence loses most), interior points, and
  // off the line (zero there).
  for (const double x : {0.0, 1e-6 * L, 1e-3 * L, 0.137 * L, 0.5 * L, 0.77 * L, L - 1e-4, L}) {
    d.locate(x, 0, s);
    for (int i = 0; i < d.num_modes; ++i) {
      double bound = 0.0;
      const double expected = direct_shape(d, i, x, bound);
      // Each of the M sines off by at most about M units of rounding (the error of a
      // three-term recurrence grows linearly in the steps), summed with |B_im|.
      const double tolerance = 4.0 * d.sine_terms * std::numeric_limits<double>::epsilon() * bound;
      EXPECT_NEAR(s.load(i, 0), expected, tolerance)
          << "M = " << d.sine_terms << ", mode " << i << ", x = " << x;
    }
  }
  for (const double x : {-1.0, L + 1.0}) {
    d.locate(x, 0, s);
    EXPECT_EQ(s.load.col(0).cwiseAbs().maxCoeff(), 0.0) << "x = " << x;
  }
}

TEST(ModalDynamics, ModeShapesAtAPointMatchTheDirectSineSum) {
  expect_shapes_match(20);   // the thesis discretisation: 20 modes, rows in whole vectors
  expect_shapes_match(37);   // an odd number of terms (and of modes kept, mostly)
  expect_shapes_match(400);  // long recurrences
}

TEST(ModalDynamics, LocatingTheSamePointTwiceGivesTheSameShapes) {
  const CatenaryLine line = build_line(test::thesis_baseline());
  const ModalDynamics d = make_modal_dynamics(*line.modal(), {}, {});
  ModalScratch s = d.make_scratch(2);
  d.locate(31.0, 0, s);
  d.locate(57.5, 1, s);
  const Eigen::MatrixXd first = s.load;
  d.locate(31.0, 0, s);  // cached
  d.locate(57.5, 1, s);
  EXPECT_EQ(s.load, first);
  d.locate(57.5, 0, s);  // a point moved to where another is: the same column
  EXPECT_EQ(s.load.col(0), first.col(1));
}

}  // namespace
}  // namespace pantosim
