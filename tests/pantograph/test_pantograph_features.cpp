// The pantograph as it runs: uplift laws and running direction, collector strips on a level
// and a pitching head, Coulomb friction, force-travel springs, and the checks of each input.
// Through the Pantograph interface alone (no catenary): the wire is held at height 0.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "pantosim/error.hpp"
#include "pantosim/pantograph/pantograph.hpp"
#include "support/errors.hpp"
#include "support/thesis_specs.hpp"

namespace pantosim {
namespace {

/// Integrate the pantograph alone by RK4 against a wire fixed at height 0 under every strip;
/// calls `sample(state)` after each step.
template <class Sample>
void integrate(const Pantograph& p, std::vector<double> state, double dt, int steps,
               const Sample& sample) {
  const size_t n = state.size();
  std::vector<double> k1(n), k2(n), k3(n), k4(n), tmp(n),
      forces(static_cast<size_t>(p.num_strips()));
  auto f = [&](const std::vector<double>& y, std::vector<double>& dy) {
    for (int s = 0; s < p.num_strips(); ++s)
      forces[static_cast<size_t>(s)] = p.contact_force(y, s, 0.0, 0.0);
    p.derivative(y, forces, PantographInput{}, dy);
  };
  for (int i = 0; i < steps; ++i) {
    f(state, k1);
    for (size_t j = 0; j < n; ++j) tmp[j] = state[j] + 0.5 * dt * k1[j];
    f(tmp, k2);
    for (size_t j = 0; j < n; ++j) tmp[j] = state[j] + 0.5 * dt * k2[j];
    f(tmp, k3);
    for (size_t j = 0; j < n; ++j) tmp[j] = state[j] + dt * k3[j];
    f(tmp, k4);
    for (size_t j = 0; j < n; ++j) state[j] += dt / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    sample(state);
  }
}

/// rad/s, the mean angular frequency of a signal from its upward zero crossings.
double frequency(const std::vector<double>& y, double dt) {
  std::vector<double> t;
  for (size_t i = 1; i < y.size(); ++i) {
    if (y[i - 1] < 0.0 && y[i] >= 0.0)
      t.push_back(dt * (static_cast<double>(i) - 1 + y[i - 1] / (y[i - 1] - y[i])));
  }
  EXPECT_GE(t.size(), 3u);
  return 2 * std::numbers::pi * static_cast<double>(t.size() - 1) / (t.back() - t.front());
}

using test::key_of;

TEST(Uplift, QuadraticAndTableLawsAndTheRunningDirection) {
  PantographSpec p = test::one_mass(10.0, 1000.0, 10.0, 5e4, 70.0);
  p.aerodynamic.law = "quadratic";
  p.aerodynamic.c2 = 0.00097 * 3.6 * 3.6;  // EN 50367's AC target: 0.00097 v^2 (v in km/h)
  const double v = 320 / 3.6;
  AppliedUplift u = applied_uplift(p, v, "p");
  EXPECT_NEAR(u.total(), 0.00097 * 320 * 320 + 70, 1e-9);
  EXPECT_EQ(u.law, "quadratic");
  EXPECT_NEAR(make_pantograph(p, "p", v)->static_uplift(), u.total(), 1e-12);
  EXPECT_EQ(make_pantograph(p, "p", 0.0)->static_uplift(), 70.0);

  // Knuckle-trailing with its own table: linear between the points.
  p.aerodynamic_trailing.law = "table";
  p.aerodynamic_trailing.speeds = {0.0, 200 / 3.6, 300 / 3.6};
  p.aerodynamic_trailing.forces = {0.0, 20.0, 60.0};
  u = applied_uplift(p, 250 / 3.6, "p");
  EXPECT_NEAR(u.aerodynamic_force, 0.00097 * 250 * 250, 1e-9);  // still knuckle-leading
  p.direction = "knuckle-trailing";
  u = applied_uplift(p, 250 / 3.6, "p");
  EXPECT_NEAR(u.aerodynamic_force, 40.0, 1e-9);
  EXPECT_EQ(u.direction, "knuckle-trailing");
  EXPECT_EQ(key_of([&] { applied_uplift(p, 350 / 3.6, "p"); }),
            "p.aerodynamic_trailing.speeds_kmh");
  p.direction = "backwards";
  EXPECT_EQ(key_of([&] { applied_uplift(p, v, "p"); }), "p.direction");
}

TEST(Strips, TwoStripsShareTheStaticForceByTheLeverRuleOnAPitchingHead) {
  PantographSpec p = test::one_mass(8.0, 2000.0, 50.0, 5e4, 100.0);
  p.strips = {{.name = "front", .offset = 0.3}, {.name = "rear", .offset = -0.2}};
  p.head.pitch = true;
  p.head.pitch_stiffness = 100.0;
  const auto pitching = make_pantograph(p, "p");
  ASSERT_EQ(pitching->num_strips(), 2);
  // Moments about the head's centre: F_front 0.3 = F_rear 0.2, F_front + F_rear = 100 N.
  EXPECT_NEAR(pitching->static_strip_force(0), 40.0, 1e-12);
  EXPECT_NEAR(pitching->static_strip_force(1), 60.0, 1e-12);
  EXPECT_EQ(pitching->strip_name(0), "front");
  // At rest on a level wire it stays at rest, each strip pressing with its share.
  std::vector<double> state(static_cast<size_t>(pitching->num_states()), 0.0);
  integrate(*pitching, state, 1e-4, 1000, [&](const std::vector<double>& y) {
    EXPECT_NEAR(pitching->contact_force(y, 0, 0.0, 0.0), 40.0, 1e-9);
  });
  // A level head shares by the strips' stiffness (equal penetration).
  p.head.pitch = false;
  p.strips[1].contact_stiffness = 1.5e5;  // the rear strip three times as stiff
  const auto level = make_pantograph(p, "p");
  EXPECT_NEAR(level->static_strip_force(0), 25.0, 1e-12);
  EXPECT_NEAR(level->static_strip_force(1), 75.0, 1e-12);
}

TEST(Strips, APitchingHeadHasTheAnalyticNaturalFrequencies) {
  // One stage (the head on a spring k to the base), strips k_s at +-a, pitch spring k_t, pitch
  // inertia J: symmetric strips decouple heave, omega^2 = (k + 2 k_s) / m, and pitch,
  // omega^2 = (k_t + 2 k_s a^2) / J.
  const double m = 8.0, k = 2000.0, ks = 4.0e4, a = 0.25, kt = 300.0, J = 0.4;
  PantographSpec p = test::one_mass(m, k, 0.0, ks, 200.0);
  p.strips = {{.offset = a}, {.offset = -a}};
  p.head = {.pitch = true, .pitch_inertia = J, .pitch_stiffness = kt};
  const auto head = make_pantograph(p, "p");
  ASSERT_EQ(head->num_states(), 4);
  const double dt = 2e-5;
  std::vector<double> heave, pitch;
  // Small enough to stay in contact: |y| + a |theta| < F0_s / k_s = 2.5 mm.
  integrate(*head, {5e-4, 0.0, 2e-3, 0.0}, dt, 100000, [&](const std::vector<double>& y) {
    heave.push_back(y[0]);
    pitch.push_back(y[2]);
  });
  EXPECT_NEAR(frequency(heave, dt), std::sqrt((k + 2 * ks) / m),
              1e-3 * std::sqrt((k + 2 * ks) / m));
  EXPECT_NEAR(frequency(pitch, dt), std::sqrt((kt + 2 * ks * a * a) / J),
              1e-3 * std::sqrt((kt + 2 * ks * a * a) / J));
  // The inertia from the strips' mass shares when not given: J = sum m_s d_s^2.
  p.head.pitch_inertia = 0.0;
  p.strips[0].mass_share = 0.5;
  p.strips[1].mass_share = 0.5;
  const auto shared = make_pantograph(p, "p");
  std::vector<double> pitch2;
  integrate(*shared, {0.0, 0.0, 2e-3, 0.0}, dt, 50000,
            [&](const std::vector<double>& y) { pitch2.push_back(y[2]); });
  EXPECT_NEAR(frequency(pitch2, dt), std::sqrt((kt + 2 * ks * a * a) / (m * a * a)),
              1e-3 * std::sqrt((kt + 2 * ks * a * a) / (m * a * a)));
}

// A chain of springs and dampers alone takes a shorter path through the derivative (no tests
// for stops, friction or tables). A stop 1 km away, never reached, sends the same pantograph
// through the general path: the rates must be the same to the bit, in and out of contact, for
// either sign of each travel rate (the one-way dampers).
TEST(Links, TheSpringDamperChainPathGivesTheGeneralPathsRates) {
  PantographSpec chain;
  chain.name = "three stages";
  chain.static_uplift = 120.0;
  chain.contact_stiffness = 5.0e4;
  const double masses[] = {12.0, 8.0, 6.5};
  for (int i = 0; i < 3; ++i) {
    PantographStageSpec s;
    s.name = "stage " + std::to_string(i);
    s.mass = masses[i];
    s.stiffness = 100.0 + 4000.0 * i;
    s.damping = 10.0 + 40.0 * i;
    s.one_way_damping = 30.0 + 5.0 * i;
    chain.stages.push_back(s);
  }
  PantographSpec stopped = chain;
  stopped.stages[1].stop_max = 1000.0;
  const auto fast = make_pantograph(chain, "p");
  const auto general = make_pantograph(stopped, "p");
  ASSERT_NE(fast->max_rate(), general->max_rate()) << "the stop must make it another pantograph";
  const int n = fast->num_states();
  std::vector<double> state(static_cast<size_t>(n));
  std::vector<double> a(static_cast<size_t>(n)), b(static_cast<size_t>(n));
  for (int trial = 0; trial < 64; ++trial) {
    for (int k = 0; k < n; ++k)  // displacements of a centimetre, velocities of 0.1 m/s
      state[static_cast<size_t>(k)] =
          std::sin(1.7 * trial + 2.3 * k + 0.4) * (k < n / 2 ? 1e-2 : 1e-1);
    const std::vector<double> forces = {trial % 4 == 0 ? 0.0 : 120.0 + 50.0 * std::cos(trial)};
    PantographInput input;
    if (trial % 3 == 0) input.head_force = 15.0;
    fast->derivative(state, forces, input, a);
    general->derivative(state, forces, input, b);
    for (int k = 0; k < n; ++k)
      EXPECT_EQ(a[static_cast<size_t>(k)], b[static_cast<size_t>(k)])
          << "trial " << trial << ", rate " << k;
  }
}

TEST(Friction, TheHysteresisLoopUnderHarmonicTravelHasArea4FcA) {
  // One stage with friction only; the head moved harmonically, y = A sin(w t): the link's force
  // over a cycle encloses 4 F_c A (Coulomb), approached as the regularisation shrinks.
  const double m = 5.0, Fc = 12.0, A = 0.01, w = 2 * std::numbers::pi * 2.0;
  PantographSpec p = test::one_mass(m, 0.0, 0.0, 5e4, 100.0);
  p.stages[0].friction = Fc;
  p.stages[0].friction_velocity = 1e-4 * A * w;
  const auto panto = make_pantograph(p, "p");
  const int n = 200000;
  double area = 0.0;
  const std::vector<double> static_force = {
      panto->static_strip_force(0)};  // the contact term cancels
  std::vector<double> rate(2);
  double previous_y = 0.0, previous_f = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = 2 * std::numbers::pi / w * i / n;
    const std::vector<double> state = {A * std::sin(w * t), A * w * std::cos(w * t)};
    panto->derivative(state, static_force, PantographInput{}, rate);
    const double link_force = -m * rate[1];  // the force the link exerts on the head, reversed
    if (i > 0) area += 0.5 * (link_force + previous_f) * (state[0] - previous_y);
    previous_y = state[0];
    previous_f = link_force;
  }
  EXPECT_NEAR(area, 4 * Fc * A, 1e-3 * 4 * Fc * A);
  // Its regularisation enters the step check as a damper F_c / v_eps.
  EXPECT_GT(panto->max_rate(), Fc / p.stages[0].friction_velocity / m * 0.99);
}

TEST(ForceTravelSpring, ItsStiffnessIsTheSlopeAtTheStaticOperatingPoint) {
  // A frame and a head; the head link's force-travel spring has the slope 1 kN/m below 120 N
  // and 4 kN/m above. It carries the head link's static force, so for small travel it acts as a
  // spring of the slope at that operating point, which the uplift and where it acts decide.
  PantographSpec p = test::one_mass(10.0, 0.0, 0.0, 5e4, 100.0);
  p.stages.insert(p.stages.begin(), {.name = "frame", .mass = 15.0, .stiffness = 50.0});
  p.stages[1].spring_travels = {0.0, 0.12, 0.17};
  p.stages[1].spring_forces = {0.0, 120.0, 320.0};
  const auto link_force = [](const Pantograph& panto, double travel) {
    // The head 1 mm up, the frame at rest: the head's acceleration gives the link's force.
    std::vector<double> rate(4);
    const std::vector<double> strip = {panto.static_strip_force(0)};
    panto.derivative(std::vector<double>{0.0, travel, 0.0, 0.0}, strip, PantographInput{}, rate);
    return -10.0 * rate[3];
  };
  // Standstill: the link carries the static uplift, 100 N (the shallow segment).
  EXPECT_NEAR(link_force(*make_pantograph(p, "p"), 1e-3), 1.0, 1e-9);
  // 40 N of aerodynamic uplift acting on the head: it balances 40 N of the contact force there,
  // and the link still carries 100 N.
  p.aerodynamic.law = "quadratic";
  p.aerodynamic.c2 = 40.0 / ((200 / 3.6) * (200 / 3.6));
  EXPECT_NEAR(link_force(*make_pantograph(p, "p", 200 / 3.6), 1e-3), 1.0, 1e-9);
  // The same 40 N acting on the frame: the link carries the whole 140 N (the steep segment).
  p.aerodynamic_shares = {1.0, 0.0};
  EXPECT_NEAR(link_force(*make_pantograph(p, "p", 200 / 3.6), 1e-3), 4.0, 1e-9);
}

TEST(PantographInputs, EveryNewKeyIsChecked) {
  const auto key = [](PantographSpec p) {
    return key_of([&] { make_pantograph(p, "p", 300 / 3.6); });
  };
  PantographSpec p = test::one_mass(8.0, 2000.0, 50.0, 5e4, 100.0);
  PantographSpec q = p;
  q.aerodynamic.law = "cubic";
  EXPECT_EQ(key(q), "p.aerodynamic.law");
  q = p;
  q.aerodynamic.law = "table";
  q.aerodynamic.speeds = {0.0};
  q.aerodynamic.forces = {0.0};
  EXPECT_EQ(key(q), "p.aerodynamic.speeds_kmh");
  q = p;
  q.stages[0].friction = -1.0;
  EXPECT_EQ(key(q), "p.stages[0].friction_n");
  q = p;
  q.stages[0].friction_velocity = 0.0;
  EXPECT_EQ(key(q), "p.stages[0].friction_velocity_m_s");
  q = p;
  q.stages[0].spring_travels = {0.0, 0.1};
  q.stages[0].spring_forces = {50.0, 80.0};  // the static 100 N lies outside
  EXPECT_EQ(key(q), "p.stages[0].spring_forces_n");
  q = p;
  q.strips = {{.offset = 0.2}};
  q.head.pitch = true;
  EXPECT_EQ(key(q), "p.strips");  // one strip cannot hold a pitching head
  q = p;
  q.aerodynamic_shares = {0.5, 0.5};
  EXPECT_EQ(key(q), "p.aerodynamic_shares");
  q = p;
  q.strips = {{.offset = 9.0}};
  EXPECT_EQ(key(q), "p.strips[0].offset_m");
  q = p;
  q.static_uplift = 20.0;
  q.aerodynamic.law = "quadratic";
  q.aerodynamic.c2 = -0.01;  // a downforce larger than the uplift at speed
  EXPECT_EQ(key(q), "p.static_uplift_n");
}

}  // namespace
}  // namespace pantosim
