// The warnings of a case (case_diagnostics(), check_case(), run_case()): values far outside the
// usual ranges, the modal discretisation's convergence, the speed and the step; each with its
// exact message, located in the case file; `strict` makes the first an error.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "pantosim/case/case.hpp"
#include "pantosim/catenary/fe_model.hpp"
#include "pantosim/catenary/modes.hpp"
#include "pantosim/error.hpp"
#include "pantosim/simulation/modal_dynamics.hpp"
#include "pantosim/simulation/plausibility.hpp"
#include "pantosim/simulation/simulation.hpp"
#include "pantosim/study/run_case.hpp"
#include "support/source_tree.hpp"
#include "support/thesis_specs.hpp"

namespace pantosim {
namespace {

using test::kCases;

/// The thesis Prototype #1 case, with overrides.
Case thesis_case(const std::vector<Override>& overrides = {}) {
  return read_case(kCases + "thesis/proto1-200.toml", overrides);
}

const Diagnostic* find(const Diagnostics& all, const std::string& key) {
  for (const Diagnostic& d : all) {
    if (d.key == key) return &d;
  }
  return nullptr;
}

TEST(Diagnostics, TheThesisCasesGiveNone) {
  for (const char* file :
       {"proto1-200.toml", "proto1-225.toml", "proto2-200.toml", "aluminium-proto2-200.toml"}) {
    const Diagnostics d = check_case(read_case(kCases + "thesis/" + file));
    EXPECT_TRUE(d.empty()) << file << ": " << d.front().text();
  }
}

TEST(Diagnostics, ATensionInNewtonsWhereKilonewtonsWereMeantWarnsAtCheckTime) {
  // "28" for 28 kN: check_case warns naming the key, the value and the usual range, at the line.
  const Case c = thesis_case({{"catenary.wires[1].tension_n", "28000"}});
  EXPECT_TRUE(check_case(c).empty());
  const Case slip = parse_case("include = [\"" + kCases +
                                   "thesis/proto1-200.toml\"]\n"
                                   "[catenary]\n"
                                   "[[catenary.wires]]\n"
                                   "name = \"messenger\"\n"
                                   "tension_n = 24000.0\n"
                                   "linear_density_kg_m = 1.786\n"
                                   "bending_stiffness_n_m2 = 861.2\n"
                                   "[[catenary.wires]]\n"
                                   "name = \"contact\"\n"
                                   "tension_n = 15.0\n"
                                   "linear_density_kg_m = 2.378\n"
                                   "bending_stiffness_n_m2 = 2584.0\n",
                               "slip.toml", ".");
  const Diagnostics d = case_diagnostics(slip, build_case_line(slip));
  const Diagnostic* tension = find(d, "catenary.wires[1].tension_n");
  ASSERT_NE(tension, nullptr);
  EXPECT_EQ(tension->text(),
            "slip.toml:10: catenary.wires[1].tension_n = 15: far outside the usual wire tension "
            "(usually 5000 to 40000 N; warned outside 1000 to 100000 N); is the unit right? "
            "(docs/case-files.md, \"Warnings\")");
}

TEST(Diagnostics, EveryRangeWarnsBelowAndAboveItsBounds) {
  // Each range is exercised through the spec it belongs to.
  for (const PlausibleRange& r : plausible_ranges()) {
    for (const double value : {r.warn_low > 0.0 ? 0.5 * r.warn_low : -1.0, 2.0 * r.warn_high}) {
      if (value < 0.0) continue;  // no lower bound
      CatenarySpec cat = test::thesis_baseline();
      std::vector<PantographSpec> pantos = {test::one_mass(10.0, 1000.0, 50.0, 5e4, 90.0)};
      const std::string key = r.key;
      if (key == "catenary.wires[].tension_n") cat.wires[0].tension = value;
      if (key == "catenary.wires[].linear_density_kg_m") cat.wires[0].linear_density = value;
      if (key == "catenary.wires[].bending_stiffness_n_m2") cat.wires[0].bending_stiffness = value;
      if (key == "catenary.supports[].stiffness_n_m") cat.supports[0].stiffness = value;
      if (key == "catenary.droppers[].stiffness_n_m") cat.droppers[0].stiffness = value;
      if (key == "catenary.droppers[].axial_stiffness_n") cat.droppers[0].axial_stiffness = value;
      if (key == "catenary.droppers[].linear_density_kg_m") cat.droppers[0].linear_density = value;
      if (key == "catenary.point_masses[].mass_kg") {
        PointMassSpec m;
        m.wire = "contact";
        m.mass = value;
        m.placement.per_span = 1;
        cat.point_masses = {m};
      }
      if (key == "pantographs[].static_uplift_n") pantos[0].static_uplift = value;
      if (key == "pantographs[].contact_stiffness_n_m") pantos[0].contact_stiffness = value;
      if (key == "pantographs[].stages[].mass_kg") pantos[0].stages[0].mass = value;
      if (key == "pantographs[].stages[].stiffness_n_m") pantos[0].stages[0].stiffness = value;
      if (key == "pantographs[].stages[].damping_n_s_m") pantos[0].stages[0].damping = value;
      Diagnostics d = catenary_diagnostics(cat);
      const Diagnostics p = pantograph_diagnostics(pantos);
      d.insert(d.end(), p.begin(), p.end());
      std::string indexed = key;
      for (std::size_t at; (at = indexed.find("[]")) != std::string::npos;) {
        indexed.replace(at, 2, "[0]");
      }
      ASSERT_EQ(d.size(), 1u) << key << " = " << value;
      EXPECT_EQ(d[0].key, indexed);
      EXPECT_EQ(d[0].value, format_value(value));
      // The whole message, from the range's own table row (docs/case-files.md, "Warnings").
      const std::string bounds =
          r.warn_low > 0.0 ? fmt::format("warned outside {} to {} {}", format_value(r.warn_low),
                                         format_value(r.warn_high), r.unit)
                           : fmt::format("warned above {} {}", format_value(r.warn_high), r.unit);
      EXPECT_EQ(d[0].message,
                fmt::format("far outside the usual {} (usually {} to {} {}; {}); is the unit "
                            "right? (docs/case-files.md, \"Warnings\")",
                            r.quantity, format_value(r.usual_low), format_value(r.usual_high),
                            r.unit, bounds));
    }
  }
}

TEST(Diagnostics, TheUsualValuesOfTheStandardCasesGiveNoRangeWarning) {
  for (const char* file :
       {"standards/benchmark-2015-320.toml", "standards/en50318-2002-250.toml",
        "examples/compound.toml", "examples/trolley-wire.toml", "examples/two-strips.toml"}) {
    const Case c = read_case(kCases + file);
    EXPECT_TRUE(catenary_diagnostics(c.catenary).empty()) << file;
    EXPECT_TRUE(pantograph_diagnostics(c.pantographs).empty()) << file;
  }
}

TEST(Diagnostics, AnFeStepOf20MsWarnsWithTheStepThatWould) {
  const Case c = read_case(kCases + "standards/benchmark-2015-320.toml",
                           {{"run.time_step_s", "0.02"}, {"run.output_interval_s", "0.02"}});
  const Diagnostics d = check_case(c);
  const Diagnostic* step = find(d, "run.time_step_s");
  ASSERT_NE(step, nullptr);
  EXPECT_EQ(step->message,
            "under-resolves 20 Hz (20 Hz or the contact frequency of a pantograph's contact "
            "stiffness on its head mass, whichever is higher): 20 steps per period need a step "
            "of at most 0.0025 s; use for example time_step_s = 0.002");
  EXPECT_EQ(step->file, "<command line>");  // the step was given as an override
  EXPECT_EQ(step->line, 0);
}

TEST(Diagnostics, AStiffContactOnALightHeadSetsTheStepGuidance) {
  // 2e5 N/m on 5 kg: f = sqrt(4e4)/(2 pi) = 31.83 Hz; 20 steps per period: 1.571 ms.
  std::vector<PantographSpec> p = {test::one_mass(5.0, 0.0, 10.0, 2.0e5, 90.0)};
  double f = 0.0;
  const double dt = resolving_time_step(p, f);
  EXPECT_NEAR(f, std::sqrt(2.0e5 / 5.0) / (2.0 * std::acos(-1.0)), 1e-12);
  EXPECT_NEAR(dt, 1.0 / (20.0 * f), 1e-15);
  std::vector<PantographSpec> soft = {test::one_mass(13.1, 0.0, 10.0, 8.23e4, 90.0)};
  EXPECT_NEAR(resolving_time_step(soft, f), 1.0 / 400.0, 1e-15);  // 12.6 Hz < 20 Hz
  EXPECT_EQ(f, 20.0);
}

TEST(Diagnostics, AnFeStepThatUnderResolvesTheContactFrequencyWarnsWithTheStepThatWould) {
  // 200 kN/m on the benchmark's 7.5 kg head: sqrt(2e5 / 7.5) / (2 pi) = 25.99 Hz, above 20 Hz;
  // 20 steps per period need 1 / (20 x 25.99 Hz) = 1.924 ms; 2 ms does not.
  const Case c = read_case(kCases + "standards/benchmark-2015-320.toml",
                           {{"pantographs[0].contact_stiffness_n_m", "200000"},
                            {"run.time_step_s", "0.002"},
                            {"run.output_interval_s", "0.002"}});
  const Diagnostics d = check_case(c);
  const Diagnostic* step = find(d, "run.time_step_s");
  ASSERT_NE(step, nullptr);
  EXPECT_EQ(step->text(),
            "<command line>: run.time_step_s = 0.002: under-resolves 26 Hz (20 Hz or the contact "
            "frequency of a pantograph's contact stiffness on its head mass, whichever is "
            "higher): 20 steps per period need a step of at most 0.00192 s; use for example "
            "time_step_s = 0.001");
  const Case fine = read_case(kCases + "standards/benchmark-2015-320.toml",
                              {{"pantographs[0].contact_stiffness_n_m", "200000"},
                               {"run.time_step_s", "0.001"},
                               {"run.output_interval_s", "0.001"}});
  EXPECT_EQ(find(check_case(fine), "run.time_step_s"), nullptr);
}

TEST(Diagnostics, AModalStepNearTheRk4LimitWarns) {
  // On the thesis case 20 ms is below RK4's stability limit but gets fewer than 2 pi steps per
  // period of the fastest rate of the coupled system.
  const Case c = thesis_case({{"run.time_step_s", "0.02"}});
  const Diagnostics d = check_case(c);
  const CatenaryLine line = build_line(c.catenary);
  const StepCheck limit =
      check_step(line.modal()->modes, make_pantographs(c.pantographs, c.run.speed));
  ASSERT_GT(limit.max_stable_step, 0.02);  // 20 ms is stable
  // but inaccurate; the step suggested is the 1, 2, 5 x 10^k just below 1 / max_rate.
  ASSERT_GE(1.0 / limit.max_rate, 0.01);
  ASSERT_LT(1.0 / limit.max_rate, 0.02);
  int near_limit = 0;
  for (const Diagnostic& x : d) {
    if (x.key == "run.time_step_s" && x.message.find("near RK4's stability limit") == 0) {
      ++near_limit;
      EXPECT_EQ(x.message,
                fmt::format("near RK4's stability limit ({:.4g} s): the fastest rate of the "
                            "coupled system, {:.4g} 1/s, gets fewer than 2 pi steps per period; "
                            "steps <= {:.4g} s keep RK4 accurate, for example time_step_s = "
                            "0.01",
                            limit.max_stable_step, limit.max_rate, 1.0 / limit.max_rate));
    }
  }
  EXPECT_EQ(near_limit, 1);
}

TEST(Diagnostics, SpeedsNearAndAboveTheWaveSpeedWarn) {
  // Baseline contact wire: c = sqrt(28000 / 2.378) = 108.5 m/s = 390.6 km/h.
  const Diagnostics near = check_case(thesis_case({{"run.speed_kmh", "300"}}));
  const Diagnostic* d = find(near, "run.speed_kmh");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->message,
            "above 70 % of the wave speed of the contact wire (273.4 km/h of 390.6 km/h), the "
            "usual design limit; contact quality falls quickly towards the wave speed");
  const Diagnostics above = check_case(thesis_case({{"run.speed_kmh", "400"}}));
  d = find(above, "run.speed_kmh");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->message,
            "at or above the wave speed of the contact wire, 390.6 km/h (108.5 m/s): no line is "
            "run there");
  EXPECT_EQ(find(check_case(thesis_case()), "run.speed_kmh"), nullptr);
}

TEST(Diagnostics, StrictMakesTheFirstWarningAnErrorBeforeAnythingRuns) {
  const Case c = thesis_case({{"run.speed_kmh", "300"}});
  try {
    run_case(c, {}, {}, true);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "run.speed_kmh");
    EXPECT_NE(std::string(e.what()).find("(a warning, an error under --strict)"), std::string::npos)
        << e.what();
    EXPECT_EQ(e.line(), 0);  // written on the command line
    EXPECT_EQ(e.file(), "<command line>");
  }
  EXPECT_THROW(check_case(c, true), InputError);
  EXPECT_NO_THROW(check_case(thesis_case(), true));
}

TEST(Diagnostics, RunCaseReturnsTheWarningsWithItsResult) {
  const CaseResult r = run_case(thesis_case({{"run.speed_kmh", "300"}, {"run.end_m", "60"}}));
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].key, "run.speed_kmh");
  EXPECT_FALSE(r.statistics.empty());
}

// ---- the modal discretisation ----------------------------------------------------------------

TEST(ModalConvergence, AGivenUnconvergedMWarnsWithItsEstimatedError) {
  CatenarySpec spec = test::thesis_baseline();  // M = 20, 20 modes
  const CatenaryModel model = build_catenary(spec);
  const ModalBasis modes = compute_modes(model);
  EXPECT_FALSE(modes.sine_terms_chosen);
  EXPECT_EQ(modes.reference_sine_terms, 10);
  ASSERT_FALSE(std::isnan(modes.estimated_error));
  EXPECT_GT(modes.estimated_error, spec.modal.tolerance);
  const Diagnostics d = modal_convergence_diagnostics(modes, spec.modal);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].key, "catenary.modal.sine_terms");
  EXPECT_EQ(d[0].value, "20");
  EXPECT_EQ(d[0].message.rfind("the kept frequencies are not converged to 0.5 %: ", 0), 0u)
      << d[0].message;
  EXPECT_NE(d[0].message.find("; leave sine_terms out to choose it from the line, or set "
                              "unconverged_on_purpose = true if this M is meant"),
            std::string::npos)
      << d[0].message;
  spec.modal.unconverged_on_purpose = true;
  EXPECT_TRUE(modal_convergence_diagnostics(modes, spec.modal).empty());
}

TEST(ModalConvergence, TheWarningOfAGivenMQuotesItsEstimateExactly) {
  // The thesis baseline at M = 40 (every mode has a physical counterpart at 20 terms: a finite
  // estimate) and at M = 20 (its mode 9 has none at 10 terms: not bounded). The numbers are
  // the basis's own; the test pins the wording around them.
  CatenarySpec spec = test::thesis_baseline();
  const CatenaryModel model = build_catenary(spec);
  ModalSpec given = spec.modal;
  given.sine_terms = 40;
  const ModalBasis finite = compute_modes(model, given);
  ASSERT_TRUE(std::isfinite(finite.estimated_error));
  ASSERT_GT(finite.estimated_error, given.tolerance);
  const Diagnostics d = modal_convergence_diagnostics(finite, given);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].text(),
            fmt::format("catenary.modal.sine_terms = 40: the kept frequencies are not converged "
                        "to 0.5 %: estimated error {:.2g} % (mode {}, {:.4g} Hz, against 20 "
                        "terms); leave sine_terms out to choose it from the line, or set "
                        "unconverged_on_purpose = true if this M is meant",
                        100.0 * finite.estimated_error, finite.error_mode + 1,
                        finite.frequency_hz(finite.error_mode)));
  const ModalBasis unbounded = compute_modes(model, spec.modal);  // M = 20
  ASSERT_TRUE(std::isinf(unbounded.estimated_error));
  const Diagnostics u = modal_convergence_diagnostics(unbounded, spec.modal);
  ASSERT_EQ(u.size(), 1u);
  EXPECT_EQ(u[0].message,
            fmt::format("the kept frequencies are not converged to 0.5 %: mode {} ({:.4g} Hz) "
                        "has no physical counterpart at 10 terms; leave sine_terms out to choose "
                        "it from the line, or set unconverged_on_purpose = true if this M is meant",
                        unbounded.error_mode + 1, unbounded.frequency_hz(unbounded.error_mode)));
}

TEST(ModalConvergence, AChosenMThatReachesTheBudgetWarnsExactly) {
  // The basis the automatic choice returns when the budget ends the doubling unconverged (made
  // by hand: reaching 2048 unknowns costs seconds, bench_modal_convergence.cpp).
  ModalBasis modes;
  modes.sine_terms = 1024;
  modes.sine_terms_chosen = true;
  modes.reference_sine_terms = 512;
  modes.estimated_error = 0.0123;
  modes.error_mode = 6;
  modes.tolerance = 0.005;
  modes.omega = Eigen::VectorXd::LinSpaced(10, 1.0, 10.0) * (2.0 * std::numbers::pi);
  ModalSpec modal;
  ASSERT_FALSE(modes.converged());
  const Diagnostics d = modal_convergence_diagnostics(modes, modal);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].text(),
            "catenary.modal.sine_terms = 1024 (chosen): the kept frequencies are not converged to "
            "0.5 %: estimated error 1.2 % (mode 7, 7 Hz, against 512 terms); the automatic choice "
            "stops at 2048 sine-term unknowns; give sine_terms (up to 4096 unknowns), fewer modes "
            "(cutoff_hz, num_modes), or use catenary.method = \"fe\"");
  modal.unconverged_on_purpose = true;  // says nothing about a chosen M
  EXPECT_EQ(modal_convergence_diagnostics(modes, modal).size(), 1u);
}

TEST(ModalConvergence, TheEstimateBoundsTheRemainingError) {
  // Frequencies fall monotonically with M (nested sine spaces), and the change from M/2 to M
  // is at least the distance to a series four or more times finer, for every kept mode (with
  // an order of convergence below 1 it would not be).
  CatenarySpec spec = test::thesis_baseline();
  spec.modal.num_modes = 0;
  spec.modal.cutoff_frequency = 5.0;
  const CatenaryModel model = build_catenary(spec);
  ModalSpec fine = spec.modal;
  fine.sine_terms = 320;
  const ModalBasis reference = compute_modes(model, fine);
  for (int M : {20, 40, 80}) {
    ModalSpec m = spec.modal;
    m.sine_terms = M;
    const ModalBasis b = compute_modes(model, m);
    double worst = 0.0;
    for (int i = 0; i < b.num_modes() && i < reference.num_modes(); ++i) {
      EXPECT_GE(b.frequency_hz(i), reference.frequency_hz(i) * (1.0 - 1e-12)) << M << " " << i;
      worst = std::max(worst,
                       (b.frequency_hz(i) - reference.frequency_hz(i)) / reference.frequency_hz(i));
    }
    EXPECT_GE(b.estimated_error, worst) << "M = " << M;
  }
}

TEST(ModalConvergence, TheDefaultChoosesMUntilTheKeptFrequenciesConverge) {
  // A single taut wire with two point springs: its frequencies converge fast enough for the
  // automatic choice to stop within its budget.
  CatenarySpec spec = test::single_wire(20000.0, 1.35, 195.0, 120.0, 0);
  spec.modal.cutoff_frequency = 5.0;
  SupportSpec s;
  s.wire = "wire";
  s.stiffness = 1e4;
  s.placement = Placement{};
  s.placement.positions = {40.0, 80.0};
  spec.supports = {s};
  const CatenaryModel model = build_catenary(spec);
  const ModalBasis modes = compute_modes(model);
  EXPECT_TRUE(modes.sine_terms_chosen);
  EXPECT_TRUE(modes.converged()) << modes.estimated_error;
  EXPECT_EQ(modes.reference_sine_terms * 2, modes.sine_terms);
  EXPECT_GE(modes.sine_terms, first_sine_terms(model, spec.modal));
  // One level coarser is not converged (else the choice would have stopped there), unless the
  // first guess already was.
  if (modes.sine_terms > first_sine_terms(model, spec.modal)) {
    ModalSpec coarser = spec.modal;
    coarser.sine_terms = modes.sine_terms / 2;
    EXPECT_FALSE(compute_modes(model, coarser).converged());
  }
  EXPECT_TRUE(modal_convergence_diagnostics(modes, spec.modal).empty());
}

TEST(ModalConvergence, AChosenMNeedsTheModesThatMustConverge) {
  CatenarySpec spec = test::single_wire(20000.0, 1.35, 195.0, 120.0, 0);  // no cut-off
  const CatenaryModel model = build_catenary(spec);
  try {
    compute_modes(model);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "catenary.modal.sine_terms = 0: choosing the sine terms needs the modes that must "
              "converge: give cutoff_hz > 0 or num_modes > 0, or give sine_terms");
  }
}

TEST(ModalConvergence, SineTermsOutsideTheCapAreRefused) {
  CatenarySpec spec = test::thesis_baseline();
  spec.modal.sine_terms = kMaxModalUnknowns / 2 + 1;
  try {
    build_catenary(spec);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "catenary.modal.sine_terms = 2049: must be an integer in 0..2048 (0 = chosen from "
              "the line; at most 4096 sine-term unknowns over the 2 wires)");
  }
}

// ---- FE damping from a ratio at two frequencies ------------------------------------------------

TEST(FeDamping, ARatioAtTwoFrequenciesGivesThatRatioAtBoth) {
  FeSpec fe;
  fe.damping_ratio = 0.02;
  fe.damping_frequencies = {1.0, 20.0};
  const RayleighDamping r = rayleigh_damping(fe);
  EXPECT_TRUE(r.from_ratio);
  EXPECT_NEAR(rayleigh_damping_ratio(r.alpha, r.beta, 1.0), 0.02, 1e-15);
  EXPECT_NEAR(rayleigh_damping_ratio(r.alpha, r.beta, 20.0), 0.02, 1e-15);
  // Lowest at sqrt(f1 f2), 2 zeta sqrt(w1 w2)/(w1 + w2) there; higher outside the band.
  EXPECT_NEAR(rayleigh_damping_ratio(r.alpha, r.beta, std::sqrt(20.0)),
              2.0 * 0.02 * std::sqrt(20.0) / 21.0, 1e-15);
  EXPECT_GT(rayleigh_damping_ratio(r.alpha, r.beta, 40.0), 0.02);
  EXPECT_GT(rayleigh_damping_ratio(r.alpha, r.beta, 0.5), 0.02);
  // Without a ratio the coefficients are the case's own.
  FeSpec given;
  given.rayleigh_mass = 0.0125;
  given.rayleigh_stiffness = 1e-4;
  const RayleighDamping g = rayleigh_damping(given);
  EXPECT_FALSE(g.from_ratio);
  EXPECT_EQ(g.alpha, 0.0125);
  EXPECT_EQ(g.beta, 1e-4);
}

TEST(FeDamping, TheFeModelRunsWithTheCoefficientsOfTheRatio) {
  CatenarySpec spec = test::slack_dropper_span();
  spec.fe.rayleigh_mass = 0.0;
  spec.fe.rayleigh_stiffness = 0.0;
  spec.fe.damping_ratio = 0.01;
  spec.fe.damping_frequencies = {2.0, 20.0};
  const FeModel m = build_fe_model(spec);
  const RayleighDamping r = rayleigh_damping(spec.fe);
  EXPECT_EQ(m.fe.rayleigh_mass, r.alpha);
  EXPECT_EQ(m.fe.rayleigh_stiffness, r.beta);
}

TEST(FeDamping, BothWaysAtOnceAndBadBandsAreErrors) {
  CatenarySpec spec = test::slack_dropper_span();
  spec.fe.damping_ratio = 0.02;
  spec.fe.damping_frequencies = {1.0, 20.0};
  spec.fe.rayleigh_mass = 0.1;
  const auto message = [](const CatenarySpec& s) {
    try {
      build_fe_model(s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message(spec),
            "catenary.fe.damping_ratio = 0.02: give the damping as damping_ratio with "
            "damping_frequencies_hz, or as rayleigh_alpha_1_s and rayleigh_beta_s, not both");
  spec.fe.rayleigh_mass = 0.0;
  spec.fe.rayleigh_stiffness = 0.0;
  spec.fe.damping_frequencies = {20.0, 1.0};
  EXPECT_EQ(message(spec),
            "catenary.fe.damping_frequencies_hz = [20, 1]: must be two frequencies 0 < f1 < f2 "
            "in Hz, e.g. [1.0, 20.0]");
  spec.fe.damping_ratio = std::nan("");
  EXPECT_EQ(message(spec),
            "catenary.fe.damping_frequencies_hz: needs catenary.fe.damping_ratio (the ratio at "
            "these frequencies)");
  spec.fe.damping_ratio = 1.5;
  spec.fe.damping_frequencies = {1.0, 20.0};
  EXPECT_EQ(message(spec), "catenary.fe.damping_ratio = 1.5: must be in [0, 1)");
}

}  // namespace
}  // namespace pantosim
