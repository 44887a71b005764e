// Lines as they are built (docs/fe-model.md): absorbing ends, stitch wires, overlaps,
// registrations (steady arms), conductor rails, worn wire, irregular wire and stagger. Each
// against an analytic solution or an invariant.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "pantosim/analysis/lateral.hpp"
#include "pantosim/case/case.hpp"
#include "pantosim/catenary/fe_modes.hpp"
#include "pantosim/catenary/layout.hpp"
#include "pantosim/error.hpp"
#include "pantosim/simulation/simulation.hpp"
#include "pantosim/study/run_case.hpp"
#include "pantosim/study/statics.hpp"
#include "support/fe_runs.hpp"
#include "support/source_tree.hpp"
#include "support/thesis_specs.hpp"

namespace pantosim {
namespace {

using test::fe_of;
using test::free_run;
using test::set_pulse;
using test::wire_energy;

using test::kCases;
constexpr double kG = 9.81;

CatenarySpec string_line(double length, double tension, double density) {
  return test::fe_wire(length, tension, density, 0.0, 0.25);
}

// ---- absorbing ends ----------------------------------------------------------------------------

// A pulse on a taut string reaches both ends: absorbing ends (a dashpot sqrt(T rho)) take
// nearly all of its energy; anchored ends reflect all of it (undamped Newmark keeps it).
TEST(FeLineEnds, PulseOnATautStringIsAbsorbed) {
  const double T = 10000.0, rho = 1.0;  // c = 100 m/s
  for (const char* ends : {"absorbing", "anchored"}) {
    CatenarySpec c = string_line(200.0, T, rho);
    c.fe.line_ends = ends;
    const CatenaryLine line = build_line(c);
    ASSERT_EQ(line.fe()->model.dampers.size(), std::string(ends) == "absorbing" ? 2u : 0u);
    const RunModel run = free_run(line, 2.5e-4, 199.0);
    RunData d = make_run_data(run);
    set_pulse(run, d, 100.0, 3.0, 0.01);
    const double e0 = wire_energy(run, d);
    // Each half reaches its end after 1 s and is past it (12 widths) by 1.4 s.
    for (long k = 0; k < 5600; ++k) step(run, d);
    const double left = wire_energy(run, d) / e0;
    if (std::string(ends) == "absorbing") {
      EXPECT_LT(left, 0.01) << "reflected energy fraction";
    } else {
      EXPECT_NEAR(left, 1.0, 1e-9);
    }
  }
}

TEST(LineEnds, AbsorbingEndsAreHeldInTheStatics) {
  CatenarySpec c = test::slack_dropper_span();
  c.fe.line_ends = "absorbing";
  const CatenaryLine line = build_line(c);
  const FeModel& m = line.fe()->model;
  ASSERT_EQ(m.dampers.size(), 4u);  // two wires, two ends each
  for (const FeDamper& d : m.dampers) {
    const WireSpec& w = m.catenary.wires[static_cast<size_t>(d.wire)];
    EXPECT_DOUBLE_EQ(d.coefficient, std::sqrt(w.tension * w.linear_density));
    ASSERT_GE(d.dof, 0);
    EXPECT_EQ(line.fe()->statics.displacement(d.dof), 0.0);  // held at the design line
  }
}

// ---- stitch wires ------------------------------------------------------------------------------

// Two 18 m spans; an 18 m stitch wire around the middle support, its ends on the messenger where
// very stiff supports hold it; the contact wire (no bending stiffness) hangs from droppers at 6
// and 30 m (messenger) and 13 and 23 m (stitch). By hand: the contact wire held level at the
// droppers passes each half the weight of its neighbouring segments, P_i = rho_c g (x_{i+1} -
// x_{i-1}) / 2; the stitch wire is a string of tension T_s between its ends loaded by its weight
// and those two forces.
TEST(LineStitch, StaticsMatchTheHandSolution) {
  const double Tm = 16000, rm = 1.08, Tc = 20000, rc = 1.35, Ts = 3500, rs = 0.3;
  CatenarySpec c;
  c.method = "fe";
  c.contact_wire = "contact";
  c.spans.lengths = {18.0, 18.0};
  WireSpec messenger{"messenger", Tm, rm, 0.0};
  messenger.height = 1.2;
  c.wires = {messenger, {"contact", Tc, rc, 0.0}};
  SupportSpec s;
  s.wire = "messenger";
  s.stiffness = 1e13;
  s.placement = Placement{};
  s.placement.positions = {9.0, 18.0, 27.0};
  c.supports = {s};
  DropperSpec d;
  d.upper_wire = "messenger";
  d.lower_wire = "contact";
  d.stiffness = 1e5;
  d.placement.positions = {6.0, 13.0, 23.0, 30.0};
  c.droppers = {d};
  StitchSpec st;
  st.wire = "messenger";
  st.length = 18.0;
  st.tension = Ts;
  st.linear_density = rs;
  c.stitch_wires = {st};
  c.fe.element_length = 0.25;

  const CatenarySpec expanded = expand_layout(c);
  ASSERT_EQ(expanded.wires.size(), 3u);
  EXPECT_EQ(expanded.wires[2].name, "messenger stitch 1");
  EXPECT_DOUBLE_EQ(expanded.wires[2].start, 9.0);
  EXPECT_DOUBLE_EQ(expanded.wires[2].end, 27.0);

  // The hand solution has kinks at the droppers (strings, EI = 0), which C1 beam elements can
  // only round off over one element: the FE statics converge to it at first order in the element
  // length h. So every quantity is computed at h and h/2; the extrapolation 2 q(h/2) - q(h)
  // must remove at least 98 % of the error at h, and at h = 0.25 m the error is already small.
  const double x[] = {0.0, 6.0, 13.0, 23.0, 30.0, 36.0};
  const double a = 9.0, l = 18.0;
  const double P13 = rc * kG * (23.0 - 6.0) / 2.0, P23 = rc * kG * (30.0 - 13.0) / 2.0;
  // The stitch wire as a string on [9, 27] (length l): w = -(q s (l - s) / (2 T) + sum P G).
  const auto green = [&](double s, double at) {
    return s <= at ? s * (l - at) / (Ts * l) : at * (l - s) / (Ts * l);
  };
  const auto stitch = [&](double xx) {
    const double s = xx - a;
    return 1.2 - (rs * kG * s * (l - s) / (2.0 * Ts) + P13 * green(s, 13.0 - a) +
                  P23 * green(s, 23.0 - a));
  };
  // The messenger support at 9 m carries half the messenger's 18 m around it, 6/9 of the
  // dropper at 6 m and the stitch wire's left end reaction.
  const double stitch_left = rs * kG * l / 2.0 + P13 * (l - 4.0) / l + P23 * (l - 14.0) / l;
  const double P6 = rc * kG * 13.0 / 2.0;
  struct Quantity {
    std::string name;
    double exact;
    double at_h = 0.0, at_half = 0.0;
    double bound;  // |error| at h = 0.25 m: 1 % of a force, 1 mm of a height
  };
  std::vector<Quantity> q;
  for (int i = 0; i < 4; ++i) {
    const double exact = rc * kG * (x[i + 2] - x[i]) / 2.0;
    q.push_back({fmt::format("dropper {} force", i), exact, 0, 0, 0.01 * exact});
  }
  for (double xx : {11.0, 13.0, 18.0, 23.0, 25.0}) {
    q.push_back({fmt::format("stitch height at {}", xx), stitch(xx), 0, 0, 1e-3});
  }
  q.push_back({"dropper 1 length", stitch(13.0), 0, 0, 1e-3});
  q.push_back({"dropper 2 length", stitch(23.0), 0, 0, 1e-3});
  const double support = rm * kG * 9.0 + P6 * 6.0 / 9.0 + stitch_left;
  q.push_back({"support at 9 m", support, 0, 0, 0.01 * support});
  for (const double h : {0.25, 0.125}) {
    c.fe.element_length = h;
    const CatenaryLine line = build_line(c);
    const LineStatics statics = line_statics(line);
    ASSERT_EQ(statics.droppers.size(), 4u);
    const FeModel& model = line.fe()->model;
    std::vector<double> v;
    for (int i = 0; i < 4; ++i) {
      const StaticsDropper& dr = statics.droppers[static_cast<size_t>(i)];
      EXPECT_EQ(dr.upper_wire, i == 1 || i == 2 ? "messenger stitch 1" : "messenger");
      v.push_back(dr.force);
    }
    for (double xx : {11.0, 13.0, 18.0, 23.0, 25.0}) {
      v.push_back(line.fe()->statics.height(model, 2, xx));
    }
    // The droppers from the stitch wire are as long as it hangs above the level contact wire.
    v.push_back(statics.droppers[1].length);
    v.push_back(statics.droppers[2].length);
    double at9 = 0.0;
    for (const StaticsSupport& sp : statics.supports) {
      if (std::abs(sp.position - 9.0) < 1e-9) at9 = sp.reaction;
    }
    v.push_back(at9);
    for (size_t k = 0; k < q.size(); ++k) (h == 0.25 ? q[k].at_h : q[k].at_half) = v[k];
  }
  for (const Quantity& e : q) {
    SCOPED_TRACE(e.name);
    EXPECT_LT(std::abs(e.at_h - e.exact), e.bound);
    EXPECT_NEAR(2.0 * e.at_half - e.at_h, e.exact,
                0.02 * std::abs(e.at_h - e.exact) + 1e-9 * (1.0 + std::abs(e.exact)));
  }
}

// ---- registrations (steady arms) ----------------------------------------------------------------

CatenarySpec benchmark_spans(int spans) {
  const Case base = read_case(kCases + "standards/benchmark-2015-320.toml");
  CatenarySpec c = base.catenary;
  c.spans.count = spans;
  return c;
}

/// Total vertical load the contact wire's droppers and arms must carry: its weight and clamps.
double contact_weight(const FeModel& m) {
  const int w = m.catenary.contact_wire;
  const FeWireMesh& mesh = m.wires[static_cast<size_t>(w)];
  double load =
      m.catenary.wires[static_cast<size_t>(w)].linear_density * kG * (mesh.end - mesh.start);
  for (const FePointMass& p : m.point_masses) {
    if (p.wire == w) load += p.mass * kG;
  }
  return load;
}

TEST(LineRegistration, HeldArmsMeetTheDesignHeightAndCarryTheirShare) {
  for (const char* registration : {"held", "free"}) {
    SCOPED_TRACE(registration);
    CatenarySpec c = benchmark_spans(4);
    StaggerSpec stagger;
    stagger.offsets = {0.2, -0.2};
    c.stagger = {stagger};
    SteadyArmSpec arm;
    arm.length = 1.1;
    arm.mass = 1.0;
    arm.registration = registration;
    c.steady_arms = {arm};
    const CatenaryLine line = build_line(c);
    const FeModel& m = line.fe()->model;
    const FeStatics& st = line.fe()->statics;
    ASSERT_EQ(m.registrations.size(), 3u);
    // Vertical equilibrium of the contact wire (ends anchored at the line ends take the rest).
    double carried = 0.0;
    for (size_t i = 0; i < m.droppers.size(); ++i) {
      if (m.droppers[i].lower_wire == m.catenary.contact_wire) carried += st.droppers[i].force;
    }
    for (const FeRegistrationStatics& r : st.registrations) carried += r.reaction;
    EXPECT_LT(carried, contact_weight(m));
    EXPECT_GT(carried, 0.9 * contact_weight(m));
    for (size_t i = 0; i < m.registrations.size(); ++i) {
      const FeRegistration& r = m.registrations[i];
      const FeRegistrationStatics& s = st.registrations[i];
      // The pull-off force from the zig-zag: 4 T s / L.
      EXPECT_NEAR(r.pull_off, 4.0 * 22000.0 * 0.2 / 55.0, 1e-9);
      // Arm geometry by finite differences of the exact tip height z(V) = -l sin a(V), tan a =
      // (V + m g / 2) / H, and of the tip speed dz/da = -l cos a.
      const auto angle = [&](double v) { return std::atan2(v + 0.5 * r.mass * kG, r.pull_off); };
      const auto tip = [&](double v) { return -r.length * std::sin(angle(v)); };
      const double dv = 1e-4;
      // k = -dV/dz: more load turns the arm down.
      const double k_fd = 2.0 * dv / (tip(s.reaction - dv) - tip(s.reaction + dv));
      EXPECT_NEAR(s.stiffness / k_fd, 1.0, 1e-6);
      const double inertia = r.mass * r.length * r.length / 3.0;
      EXPECT_NEAR(s.mass, inertia / std::pow(r.length * std::cos(angle(s.reaction)), 2), 1e-12);
      if (std::string(registration) == "held") {
        EXPECT_NEAR(s.height, 0.0, 1e-9) << "held at the design height";
      } else {
        // Free: lower than the design height by what the load turns the arm.
        EXPECT_NEAR(s.height, tip(s.reaction) - tip(0.0), 1e-9);
      }
    }
    EXPECT_LT(st.profile_error, 1e-7);
  }
}

// ---- overlaps ----------------------------------------------------------------------------------

TEST(LineOverlap, SectionsRiseToTheirAnchorsAndThePantographTouchesBoth) {
  Case c = parse_case(fmt::format(R"(include = ['{0}/standards/benchmark-2015-catenary.toml']
[[catenary.overlaps]]
first_span = 4
spans = 3
[[pantographs]]
file = '{0}/pantographs/benchmark-2015.toml'
[run]
speed_kmh = 250.0
start_m = 100.0
end_m = 450.0
time_step_s = 5.0e-4
)",
                                  kCases),
                      "<test>", ".");
  const CatenarySpec expanded = expand_layout(c.catenary);
  ASSERT_EQ(expanded.wires.size(), 4u);
  EXPECT_EQ(expanded.wires[3].name, "contact #2");
  EXPECT_TRUE(expanded.wires[3].contact);
  // Overlap over spans 4-6 (165..330 m), transfer zone span 5 (220..275 m), anchors one span
  // beyond: 110 m and 385 m.
  EXPECT_DOUBLE_EQ(expanded.wires[1].end, 385.0);
  EXPECT_DOUBLE_EQ(expanded.wires[3].start, 110.0);
  const CatenaryLine line = build_line(c.catenary);
  const FeModel& m = line.fe()->model;
  const FeStatics& st = line.fe()->statics;
  EXPECT_LT(st.profile_error, 1e-6);
  const int first = m.catenary.wire_index("contact");
  const int second = m.catenary.wire_index("contact #2");
  EXPECT_NEAR(fe_design_height(m, second, 110.0), 0.5, 1e-12);  // its anchor
  EXPECT_NEAR(fe_design_height(m, second, 165.0), 0.2, 1e-12);  // the overlap's start
  EXPECT_NEAR(fe_design_height(m, second, 220.0), 0.0, 1e-12);  // the transfer zone
  EXPECT_NEAR(fe_design_height(m, first, 275.0), 0.0, 1e-12);
  EXPECT_NEAR(fe_design_height(m, first, 330.0), 0.2, 1e-12);
  EXPECT_NEAR(fe_design_height(m, first, 385.0), 0.5, 1e-12);
  ASSERT_EQ(m.contact_wires.size(), 2u);

  // Continuous through the transfer: the pantograph meets the second wire through its penalty
  // contact, so the force changes by at most k_c |relative velocity| dt between steps; halving
  // the step must (about) halve the largest step-to-step change there.
  double jump_at[2] = {0.0, 0.0};
  CaseResult r;
  for (int level = 1; level >= 0; --level) {
    const double dt = level == 1 ? 5.0e-4 : 2.5e-4;
    c.run.time_step = dt;
    c.run.output_interval = dt;
    r = run_case(c);
    const PantographHistory& h = r.simulation.pantographs.front();
    for (int k = 1; k < h.num_samples(); ++k) {
      const size_t i = static_cast<size_t>(k);
      const double x = h.position[i];
      if (x > 210.0 && x < 285.0) {
        jump_at[level] =
            std::max(jump_at[level], std::abs(h.contact_force[i] - h.contact_force[i - 1]));
      }
    }
  }
  EXPECT_LT(jump_at[0], 0.6 * jump_at[1]) << "dt 5e-4 s: " << jump_at[1] << " N";
  const PantographHistory& h = r.simulation.pantographs.front();  // dt = 2.5e-4 s
  ASSERT_EQ(h.wire_force.size(), 2u);
  double shared = 0.0;
  double worst_sum = 0.0;
  for (int k = 0; k < h.num_samples(); ++k) {
    const size_t i = static_cast<size_t>(k);
    const double sum = h.wire_force[0][i] + h.wire_force[1][i];
    worst_sum = std::max(worst_sum, std::abs(sum - h.contact_force[i]));
    shared = std::max(shared, std::min(h.wire_force[0][i], h.wire_force[1][i]));
  }
  EXPECT_LE(worst_sum, 1e-9 * h.static_uplift) << "the total is the sum over the wires";
  EXPECT_GT(shared, 0.2 * h.static_uplift) << "both wires carry force in the transfer zone";
  // Before the overlap only the first section's wire is touched, after it only the second's.
  for (int k = 0; k < h.num_samples(); ++k) {
    const size_t i = static_cast<size_t>(k);
    if (h.position[i] < 160.0) {
      EXPECT_EQ(h.wire_force[1][i], 0.0);
    }
    if (h.position[i] > 340.0) {
      EXPECT_EQ(h.wire_force[0][i], 0.0);
    }
  }
}

// ---- conductor rail ----------------------------------------------------------------------------

// A rigid conductor rail (no tension, bending stiffness only) over two 10 m spans on three
// stiff supports, free ends: the two-span continuous beam under its weight q, reactions 3 q L/8
// at the ends and 5 q L/4 in the middle, mid-span deflection q L^4 / (192 EI) (each span a
// propped cantilever).
TEST(LineConductorRail, TwoSpanBeamOnSupports) {
  const double L = 10.0, rho = 5.0, EI = 2.0e5, q = rho * kG;
  CatenarySpec c;
  c.method = "fe";
  c.spans.lengths = {L, L};
  WireSpec rail{"rail", 0.0, rho, EI};
  rail.start_condition = "free";
  rail.end_condition = "free";
  c.wires = {rail};
  SupportSpec s;
  s.wire = "rail";
  s.stiffness = 1e11;
  s.placement = Placement{};
  s.placement.positions = {0.0, L, 2 * L};
  c.supports = {s};
  c.fe.element_length = 0.25;
  const CatenaryLine line = build_line(c);
  const LineStatics st = line_statics(line);
  ASSERT_EQ(st.supports.size(), 3u);
  EXPECT_NEAR(st.supports[0].reaction / (3.0 * q * L / 8.0), 1.0, 1e-6);
  EXPECT_NEAR(st.supports[1].reaction / (5.0 * q * L / 4.0), 1.0, 1e-6);
  EXPECT_NEAR(st.supports[2].reaction / (3.0 * q * L / 8.0), 1.0, 1e-6);
  const double w_mid = line.fe()->statics.height(line.fe()->model, 0, L / 2.0);
  EXPECT_NEAR(w_mid / (-q * L * L * L * L / (192.0 * EI)), 1.0, 1e-5);
}

TEST(LineConductorRail, TensionZeroNeedsBendingStiffnessAndTheFeMethod) {
  CatenarySpec c;
  c.method = "fe";
  c.spans.lengths = {10.0};
  c.wires = {{"rail", 0.0, 5.0, 0.0}};
  try {
    build_line(c);
    FAIL() << "a wire with neither tension nor bending stiffness";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "catenary.wires[0].tension_n");
  }
}

// ---- worn wire ---------------------------------------------------------------------------------

// A uniformly worn beam under tension: rho' = r rho, EI' = r^2 EI, so omega'^2 = (r^2 EI k^4 +
// T k^2) / (r rho).
TEST(LineWear, UniformWearScalesTheFrequenciesAsTheSection) {
  const double L = 20.0, T = 2000.0, rho = 1.3, EI = 150.0, r = 0.64;
  CatenarySpec c;
  c.method = "fe";
  c.spans.lengths = {L};
  c.wires = {{"wire", T, rho, EI}};
  c.fe.element_length = 0.2;
  c.fe.gravity = 0.0;
  c.fe.mass_matrix = "consistent";
  WearSpec wear;
  wear.positions = {0.0};
  wear.remaining = {r};
  c.wear = {wear};
  c.contact_wire = "wire";
  const FeModel model = build_fe_model(c);
  const FeModes modes = compute_fe_modes(model, solve_fe_statics(model), 8);
  for (int n = 1; n <= 8; ++n) {
    const double k = n * std::numbers::pi / L;
    const double exact = std::sqrt((r * r * EI * k * k * k * k + T * k * k) / (r * rho));
    EXPECT_NEAR(modes.omega(n - 1) / exact, 1.0, 1e-5) << "mode " << n;
  }
}

// ---- irregularity ------------------------------------------------------------------------------

TEST(LineIrregularity, RandomProfileHasItsRmsBandAndSeed) {
  IrregularitySpec spec;
  spec.rms = 0.004;
  spec.min_wavelength = 3.0;
  spec.max_wavelength = 30.0;
  spec.seed = 7;
  const double L = 300.0;
  const RandomProfile p = random_profile(spec, L, "irr");
  // Harmonics j with L / j in [3, 30]: j = 10 .. 100.
  ASSERT_EQ(p.harmonics.front(), 10);
  ASSERT_EQ(p.harmonics.back(), 100);
  // RMS over [0, L] by the trapezoidal rule on a fine grid (exact for these periodic sums).
  const int n = 60000;
  double sum = 0.0;
  std::vector<double> samples(n);
  for (int k = 0; k < n; ++k) {
    samples[static_cast<size_t>(k)] = p(L * k / n);
    sum += samples[static_cast<size_t>(k)] * samples[static_cast<size_t>(k)];
  }
  EXPECT_NEAR(std::sqrt(sum / n) / spec.rms, 1.0, 1e-9);
  // Band: the Fourier coefficients outside j = 10..100 vanish; inside, all have amplitude a.
  for (int j : {5, 9, 10, 55, 100, 101, 150}) {
    double re = 0.0, im = 0.0;
    for (int k = 0; k < n; ++k) {
      const double phase = 2.0 * std::numbers::pi * j * k / n;
      re += samples[static_cast<size_t>(k)] * std::cos(phase);
      im += samples[static_cast<size_t>(k)] * std::sin(phase);
    }
    const double amplitude = 2.0 * std::hypot(re, im) / n;
    if (j >= 10 && j <= 100) {
      EXPECT_NEAR(amplitude / p.amplitude, 1.0, 1e-9) << "j = " << j;
    } else {
      EXPECT_LT(amplitude, 1e-12) << "j = " << j;
    }
  }
  // The same seed gives the same profile; another seed another.
  const RandomProfile again = random_profile(spec, L, "irr");
  EXPECT_EQ(again.phases, p.phases);
  spec.seed = 8;
  EXPECT_NE(random_profile(spec, L, "irr").phases, p.phases);
}

// A constant surface offset moves the reference with it: the run is unchanged bit for bit. A
// bump changes nothing before the pantograph reaches it.
TEST(LineIrregularity, TheSurfaceOffsetEntersTheContactOnly) {
  for (const char* file : {"thesis/proto1-200.toml", "standards/benchmark-2015-275.toml"}) {
    SCOPED_TRACE(file);
    Case c = read_case(kCases + file, {{"run.end_m", "120"}});
    c.run.window = StatisticsWindow{};  // the case's window lies beyond 120 m
    const CaseResult plain = run_case(c);
    IrregularitySpec constant;
    constant.positions = {0.0};
    constant.offsets = {0.003};
    c.catenary.irregularities = {constant};
    const CaseResult shifted = run_case(c);
    EXPECT_EQ(shifted.simulation.pantographs[0].contact_force,
              plain.simulation.pantographs[0].contact_force);
    IrregularitySpec bump;
    bump.positions = {80.0, 80.5, 81.0};
    bump.offsets = {0.0, 0.005, 0.0};
    c.catenary.irregularities = {bump};
    const CaseResult bumped = run_case(c);
    const PantographHistory& a = plain.simulation.pantographs[0];
    const PantographHistory& b = bumped.simulation.pantographs[0];
    bool differs_after = false;
    for (int k = 0; k < a.num_samples(); ++k) {
      const size_t i = static_cast<size_t>(k);
      if (a.position[i] < 79.9) {
        ASSERT_EQ(a.contact_force[i], b.contact_force[i]) << "x = " << a.position[i];
      } else if (std::abs(a.contact_force[i] - b.contact_force[i]) > 1.0) {
        differs_after = true;
      }
    }
    EXPECT_TRUE(differs_after);
  }
}

// ---- stagger -----------------------------------------------------------------------------------

TEST(LineStagger, LateralPathFollowsTheZigZagExactly) {
  for (const char* file : {"thesis/proto1-200.toml", "standards/benchmark-2015-275.toml"}) {
    SCOPED_TRACE(file);
    Case c = read_case(kCases + file);
    StaggerSpec stagger;
    stagger.offsets = {0.2, -0.2};
    c.catenary.stagger = {stagger};
    c.pantographs[0].head.working_width = 0.3;
    const CaseResult r = run_case(c);
    const PantographHistory& h = r.simulation.pantographs[0];
    ASSERT_EQ(h.lateral_position.size(), 1u);
    const std::vector<double>& sb = r.model().span_boundaries;
    for (int k = 0; k < h.num_samples(); ++k) {
      const size_t i = static_cast<size_t>(k);
      const double x = h.position[i];
      if (x < 0.0 || x > sb.back()) continue;
      const size_t j =
          std::min(static_cast<size_t>(std::upper_bound(sb.begin(), sb.end(), x) - sb.begin()),
                   sb.size() - 1);
      const double y0 = (j - 1) % 2 == 0 ? 0.2 : -0.2;
      const double t = (x - sb[j - 1]) / (sb[j] - sb[j - 1]);
      EXPECT_NEAR(h.lateral_position[0][i], y0 * (1.0 - 2.0 * t), 1e-12) << "x = " << x;
    }
    ASSERT_EQ(r.lateral.size(), 1u);
    const StripLateral& l = r.lateral[0][0];
    EXPECT_NEAR(l.min, -0.2, 0.02);
    EXPECT_NEAR(l.max, 0.2, 0.02);
    EXPECT_FALSE(l.within_width) << "+-0.2 m leaves a 0.3 m working width";
    EXPECT_GT(l.outside_time, 0.0);
    // The histogram's work adds up to the force times the distance slid in the window.
    double work = 0.0;
    for (double w : l.work) work += w;
    const ContactStatistics& s = r.statistics[0];
    const double dt = h.time[1] - h.time[0];
    EXPECT_NEAR(work / (s.mean * c.run.speed * dt * s.num_samples * (1.0 - s.loss_fraction)), 1.0,
                0.02);
  }
}

// ---- the modal method refuses what it cannot represent -----------------------------------------

TEST(LineFeatures, TheModalMethodRefusesFeOnlyFeaturesNamingTheMethod) {
  CatenarySpec base = test::thesis_baseline();
  const auto refused = [&](const CatenarySpec& c, const std::string& key) {
    try {
      build_line(c);
      ADD_FAILURE() << key << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key().substr(0, key.size()), key);
      EXPECT_NE(std::string(e.what()).find("catenary.method"), std::string::npos) << e.what();
    }
  };
  CatenarySpec c = base;
  c.steady_arms = {SteadyArmSpec{}};
  refused(c, "catenary.steady_arms[0]");
  c = base;
  c.wear = {WearSpec{"", {0.0}, {0.9}}};
  refused(c, "catenary.wear[0]");
  c = base;
  c.stitch_wires = {StitchSpec{}};
  refused(c, "catenary.stitch_wires");
  c = base;
  c.overlaps = {OverlapSpec{}};
  refused(c, "catenary.overlaps");
  c = base;
  c.fe.line_ends = "absorbing";
  refused(c, "catenary.fe.line_ends");
  c = base;
  c.wires[1].profile_positions = {0.0, 100.0};
  c.wires[1].profile_heights = {0.0, 0.1};
  refused(c, "catenary.wires[1].profile_positions_m");
}

}  // namespace
}  // namespace pantosim
