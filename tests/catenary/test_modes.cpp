// Catenary modes against analytic solutions and invariants of the eigenproblem.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "pantosim/catenary/modes.hpp"
#include "pantosim/error.hpp"
#include "support/source_tree.hpp"
#include "support/thesis_specs.hpp"

namespace pantosim {
namespace {

using test::kPi;

TEST(Modes, TautStringFrequenciesAreHarmonicsOfTheWaveSpeed) {
  // A string pinned at both ends: f_n = n c / 2L with c = sqrt(T / rho); the sine series is exact.
  const double T = 20000.0, rho = 1.35, L = 100.0;
  const CatenaryModel model = build_catenary(test::single_wire(T, rho, 0.0, L, 30));
  const ModalBasis modes = compute_modes(model);
  ASSERT_EQ(modes.num_modes(), 30);
  const double c = std::sqrt(T / rho);
  for (int n = 1; n <= 30; ++n) {
    EXPECT_NEAR(modes.frequency_hz(n - 1), n * c / (2.0 * L), 1e-10 * n * c / L) << "mode " << n;
  }
}

TEST(Modes, PinnedBeamUnderTensionFollowsTheDispersionRelation) {
  // omega_n = k_n sqrt(T/rho + EI k_n^2 / rho), k_n = n pi / L (pinned-pinned tensioned beam).
  const double T = 1000.0, rho = 2.0, EI = 5000.0, L = 10.0;
  const CatenaryModel model = build_catenary(test::single_wire(T, rho, EI, L, 12));
  const ModalBasis modes = compute_modes(model);
  for (int n = 1; n <= 12; ++n) {
    const double k = n * kPi / L;
    const double omega = k * std::sqrt(T / rho + EI * k * k / rho);
    EXPECT_NEAR(modes.omega(n - 1), omega, 1e-9 * omega) << "mode " << n;
  }
}

// Static deflection under the point load P at x = a from K q = P s(a), on the string itself.
double point_load_deflection(int sine_terms, double P, double a, double T, double L) {
  const CatenaryModel model = build_catenary(test::single_wire(T, 1.0, 0.0, L, sine_terms));
  const FourierLagrangeMatrices fl = assemble_fourier_lagrange(model, sine_terms);
  Eigen::VectorXd s(sine_terms);
  sine_terms_at(a, L, sine_terms, s.data());
  const Eigen::VectorXd q = fl.stiffness.ldlt().solve(P * s);
  return q.dot(s);
}

TEST(Modes, PointLoadOnAStringConvergesToPabOverTL) {
  // Static deflection under a point load P at a on a string: P a b / (T L), b = L - a.
  const double P = 100.0, T = 10000.0, L = 50.0, a = 17.0;
  const double exact = P * a * (L - a) / (T * L);
  const double coarse = point_load_deflection(50, P, a, T, L);
  const double fine = point_load_deflection(400, P, a, T, L);
  EXPECT_NEAR(fine, exact, 2e-3 * exact);
  // The truncated series approaches the answer from below, the error falling like 1/M.
  EXPECT_LT(coarse, fine);
  EXPECT_LT(std::abs(fine - exact), 0.2 * std::abs(coarse - exact));
}

TEST(Modes, PointMassOnAStringMatchesTheTranscendentalEquation) {
  // String with a mass m at mid-length; symmetric modes satisfy tan(kL/2) = 2 rho / (m k).
  const double T = 10000.0, rho = 1.0, L = 40.0, m = 20.0;
  CatenarySpec spec = test::single_wire(T, rho, 0.0, L, 201);
  PointMassSpec mass;
  mass.wire = "wire";
  mass.mass = m;
  mass.placement.positions = {L / 2};
  spec.point_masses = {mass};
  const ModalBasis modes = compute_modes(build_catenary(spec));
  // Bisection for the first root in (0, pi/L).
  double lo = 1e-9, hi = kPi / L - 1e-12;
  for (int i = 0; i < 200; ++i) {
    const double k = 0.5 * (lo + hi);
    (std::tan(k * L / 2) - 2 * rho / (m * k) < 0 ? lo : hi) = k;
  }
  const double omega = lo * std::sqrt(T / rho);
  EXPECT_NEAR(modes.omega(0), omega, 1e-3 * omega);
  // The mass lowers the fundamental below the bare string's.
  EXPECT_LT(modes.omega(0), kPi / L * std::sqrt(T / rho));
}

TEST(Modes, ModesAreMassOrthogonalAndSolveTheEigenproblem) {
  CatenarySpec spec = test::thesis_baseline();
  PointMassSpec clamps;  // makes M non-diagonal
  clamps.wire = "contact";
  clamps.mass = 0.5;
  clamps.placement.per_span = 6;
  spec.point_masses = {clamps};
  const CatenaryModel model = build_catenary(spec);
  const ModalBasis modes = compute_modes(model);
  const FourierLagrangeMatrices fl = assemble_fourier_lagrange(model, modes.sine_terms);
  const Eigen::MatrixXd& phi = modes.coefficients;
  const Eigen::MatrixXd modal_mass = phi.transpose() * fl.mass * phi;
  for (int i = 0; i < modes.num_modes(); ++i) {
    EXPECT_NEAR(modal_mass(i, i), modes.modal_mass(i), 1e-9 * modes.modal_mass(i));
    for (int j = 0; j < i; ++j) {
      EXPECT_LT(std::abs(modal_mass(i, j)), 1e-9 * std::sqrt(modal_mass(i, i) * modal_mass(j, j)));
    }
    const Eigen::VectorXd k_phi = fl.stiffness * phi.col(i);
    const Eigen::VectorXd residual =
        k_phi - modes.omega(i) * modes.omega(i) * (fl.mass * phi.col(i));
    EXPECT_LT(residual.norm(), 1e-8 * k_phi.norm()) << "mode " << i + 1;
  }
}

TEST(Modes, ShapesAreScaledToUnitPeakAndAscending) {
  const ModalBasis modes = compute_modes(build_catenary(test::thesis_baseline()));
  for (int i = 0; i < modes.num_modes(); ++i) {
    double peak = 0.0;
    for (int w = 0; w < modes.num_wires; ++w) {
      for (int k = 0; k <= 2000; ++k)
        peak = std::max(peak, std::abs(modes.shape(i, w, modes.length * k / 2000)));
    }
    EXPECT_NEAR(peak, 1.0, 2e-3) << "mode " << i + 1;
    if (i > 0) {
      EXPECT_GE(modes.omega(i), modes.omega(i - 1));
    }
  }
  EXPECT_EQ(modes.shape(0, 1, -1.0), 0.0);
  EXPECT_EQ(modes.shape(0, 1, modes.length + 1.0), 0.0);
}

TEST(Modes, ThesisBaselineSplitsIntoPhysicalAndSpuriousFamilies) {
  // Table 4.1 footnote: of the 2M = 40 candidates about half lie below 5 Hz and half at
  // 100-500 Hz. The towers and droppers are stiff: each stiff spring makes one spurious mode.
  const CatenaryModel model = build_catenary(test::thesis_baseline());
  const ModalBasis modes = compute_modes(model);
  EXPECT_EQ(modes.num_candidates, 40);
  EXPECT_EQ(modes.num_physical, 20);
  EXPECT_LT(modes.frequency_hz(19), 5.0);
  const FourierLagrangeMatrices fl = assemble_fourier_lagrange(model, 20);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> all(fl.stiffness, fl.mass,
                                                                      Eigen::EigenvaluesOnly);
  EXPECT_GT(std::sqrt(all.eigenvalues()(20)) / (2 * kPi), 50.0);
  EXPECT_GT(std::sqrt(all.eigenvalues()(20)) / (2 * kPi), modes.spurious_threshold);
}

TEST(Modes, CutoffAndCountSelectTheLowestPhysicalModes) {
  CatenarySpec spec = test::thesis_baseline();
  spec.modal.num_modes = 0;
  spec.modal.cutoff_frequency = 2.0;
  const ModalBasis below_2hz = compute_modes(build_catenary(spec));
  EXPECT_EQ(below_2hz.num_modes(), 6);  // three per harmonic family up to 1.50 Hz
  EXPECT_LT(below_2hz.frequency_hz(5), 2.0);
  spec.modal.num_modes = 10;
  EXPECT_THROW(compute_modes(build_catenary(spec)), InputError);
}

TEST(Modes, MoreSineTermsLowerTheFrequencies) {
  // Rayleigh-Ritz: a richer basis can only lower each eigenvalue (docs/sources.md#thesis-inconsistencies: not converged).
  CatenarySpec spec = test::thesis_baseline();
  const ModalBasis m20 = compute_modes(build_catenary(spec));
  spec.modal.sine_terms = 80;
  const ModalBasis m80 = compute_modes(build_catenary(spec));
  for (int i = 0; i < 20; ++i)
    EXPECT_LE(m80.omega(i), m20.omega(i) * (1 + 1e-12)) << "mode " << i + 1;
  EXPECT_LT(m80.omega(0), 0.99 * m20.omega(0));
}

TEST(Modes, ChebyshevSinesMatchTheLibraryFunction) {
  double s[400];
  sine_terms_at(37.3, 228.6, 400, s);
  for (int m = 1; m <= 400; ++m) EXPECT_NEAR(s[m - 1], std::sin(m * kPi * 37.3 / 228.6), 1e-11);
}

}  // namespace
}  // namespace pantosim
