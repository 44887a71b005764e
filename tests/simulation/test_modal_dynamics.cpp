// The modal method's contact-point query (ModalDynamics::locate): the mode shapes there, made by
// the SIMD kernel of this machine (ctest runs this file again with each narrower variant).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string>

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
    d.locate(x, 0, s.at_step);
    for (int i = 0; i < d.num_modes; ++i) {
      double bound = 0.0;
      const double expected = direct_shape(d, i, x, bound);
      // Each of the M sines off by at most about M units of rounding (the error of a
      // three-term recurrence grows linearly in the steps), summed with |B_im|.
      const double tolerance = 4.0 * d.sine_terms * std::numeric_limits<double>::epsilon() * bound;
      EXPECT_NEAR(s.at_step.load(i, 0), expected, tolerance)
          << "M = " << d.sine_terms << ", mode " << i << ", x = " << x;
    }
  }
  for (const double x : {-1.0, L + 1.0}) {
    d.locate(x, 0, s.at_step);
    EXPECT_EQ(s.at_step.load.col(0).cwiseAbs().maxCoeff(), 0.0) << "x = " << x;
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
  ModalPoints& at = s.at_step;
  d.locate(31.0, 0, at);
  d.locate(57.5, 1, at);
  const Eigen::MatrixXd first = at.load;
  d.locate(31.0, 0, at);  // cached
  d.locate(57.5, 1, at);
  EXPECT_EQ(at.load, first);
  d.locate(57.5, 0, at);  // a point moved to where another is: the same column
  EXPECT_EQ(at.load.col(0), first.col(1));
}

// The fused RK4 passes against the separate steps they stand for: rate(), then the stage
// y + c k (or the update y + w (k1 + 2 k2 + 2 k3 + k4)) entry by entry, then contact_motion()
// at every point. Random states and forces; 0, 1 and 3 contact points; an even (20) and an odd
// number of modes (rows in whole vectors and a remainder). Equal up to the rounding of sums
// formed in another order: 1e-13 of the largest term.
void expect_fused_passes_match(int sine_terms, int points) {
  CatenarySpec spec = test::thesis_baseline();
  spec.modal.sine_terms = sine_terms;
  spec.modal.num_modes = 0;
  spec.modal.unconverged_on_purpose = true;
  const CatenaryLine line = build_line(spec);
  const ModalDynamics d = make_modal_dynamics(*line.modal(), {}, {});
  const int N = d.num_modes;
  const int n = 2 * N + 5;  // five pantograph entries after the modal state
  ModalScratch s = d.make_scratch(points);
  for (int c = 0; c < points; ++c) {
    d.locate(0.11 * d.length + 7.0 * c, c, s.at_mid);
    d.locate(0.11 * d.length + 7.0 * c + 0.3, c, s.at_step);
  }
  std::srand(17);
  const auto random = [n](double scale) {
    return Eigen::VectorXd(scale * Eigen::VectorXd::Random(n));
  };
  const Eigen::VectorXd x = random(1e-3), y = random(1e-3), k1 = random(1e-1), k2 = random(1e-1),
                        k3 = random(1e-1);
  const Eigen::VectorXd forces = 100.0 * Eigen::VectorXd::Random(std::max(points, 1));
  const Eigen::VectorXd pantograph_rates = random(1.0);
  const double c = 2.5e-4;
  const std::string where = "M = " + std::to_string(sine_terms) + ", " + std::to_string(points) +
                            " points, N = " + std::to_string(N);

  // The reference: the rates, then the stage entry by entry, then the motion point by point.
  Eigen::VectorXd rate = pantograph_rates;
  d.rate(x, s.at_mid, forces, rate);
  const Eigen::VectorXd stage = y + c * rate;
  const auto expect_close = [&](const Eigen::VectorXd& got, const Eigen::VectorXd& want,
                                const std::string& what) {
    const double tolerance = 1e-13 * want.cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < want.size(); ++i)
      EXPECT_NEAR(got(i), want(i), tolerance) << what << " entry " << i << ", " << where;
  };
  const auto expect_motion = [&](const Eigen::VectorXd& state, const ModalPoints& at,
                                 const Eigen::VectorXd& motion) {
    for (int p = 0; p < points; ++p) {
      double height = 0.0, velocity = 0.0;
      d.contact_motion(state, p, at, height, velocity);
      EXPECT_NEAR(motion(2 * p), height, 1e-13 * state.head(N).cwiseAbs().sum())
          << "height at point " << p << ", " << where;
      EXPECT_NEAR(motion(2 * p + 1), velocity, 1e-13 * state.segment(N, N).cwiseAbs().sum())
          << "velocity at point " << p << ", " << where;
    }
  };

  Eigen::VectorXd k = pantograph_rates;
  Eigen::VectorXd next = Eigen::VectorXd::Zero(n);
  d.rate_stage(x, s.at_mid, forces, k, y, c, next, s.at_step, s.motion);
  expect_close(k, rate, "rate");
  expect_close(next, stage, "stage");
  expect_motion(next, s.at_step, s.motion);

  // The last stage and the update, with the motion at the last stage's points.
  Eigen::VectorXd rate4 = pantograph_rates;
  d.rate(x, s.at_step, forces, rate4);
  const double w = 1e-4;
  const Eigen::VectorXd updated = y + w * (k1 + 2.0 * k2 + 2.0 * k3 + rate4);
  Eigen::VectorXd k4 = pantograph_rates;
  Eigen::VectorXd state = y;
  EXPECT_TRUE(d.rate_update(x, s.at_step, forces, k1, k2, k3, k4, w, state, s.motion)) << where;
  expect_close(k4, rate4, "k4");
  expect_close(state, updated, "updated state");
  expect_motion(state, s.at_step, s.motion);

  // A non-finite entry is reported, in the modal state or the pantographs'.
  for (const Eigen::Index bad : {Eigen::Index{N - 1}, Eigen::Index{n - 1}}) {
    Eigen::VectorXd k1_bad = k1;
    k1_bad(bad) = std::numeric_limits<double>::infinity();
    state = y;
    k4 = pantograph_rates;
    EXPECT_FALSE(d.rate_update(x, s.at_step, forces, k1_bad, k2, k3, k4, w, state, s.motion))
        << "entry " << bad << ", " << where;
  }
}

TEST(ModalDynamics, FusedRk4PassesMatchTheSeparateSteps) {
  for (const int points : {0, 1, 3}) {
    expect_fused_passes_match(20, points);
    expect_fused_passes_match(37, points);
  }
}

}  // namespace
}  // namespace pantosim
