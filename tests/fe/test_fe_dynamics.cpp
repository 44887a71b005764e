// FE catenary dynamics: a tensioned beam's frequencies, the wave speed of a travelling pulse,
// energy conservation of undamped average acceleration, slack droppers carrying no
// compression, separations carrying no force, the HHT equation at every step, and convergence in
// element size and time step.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "pantosim/catenary/fe_modes.hpp"
#include "pantosim/simulation/simulation.hpp"
#include "support/fe_runs.hpp"
#include "support/thesis_specs.hpp"

namespace pantosim {
namespace {

using test::fe_of;
using test::fe_wire;
using test::free_run;
using test::set_pulse;
using test::wire_energy;

// Pinned-pinned beam under tension: omega_m^2 = (EI k^4 + T k^2) / rho, k = m pi / L.
TEST(FeDynamics, TensionedBeamFrequencies) {
  const double L = 20.0, T = 2000.0, rho = 1.3, EI = 150.0;
  for (const char* mass : {"lumped", "consistent"}) {
    CatenarySpec c = fe_wire(L, T, rho, EI, 0.2);
    c.fe.mass_matrix = mass;
    const FeModel model = build_fe_model(c);
    const FeModes modes = compute_fe_modes(model, solve_fe_statics(model), 10);
    for (int m = 1; m <= 10; ++m) {
      const double k = m * std::numbers::pi / L;
      const double exact = std::sqrt((EI * k * k * k * k + T * k * k) / rho);
      // Consistent mass: error O((kh)^4); HRZ lumped mass: O((kh)^2), 0.13 % at 10 elements
      // per half-wave.
      const double tolerance = std::string(mass) == "lumped" ? 2e-3 : 1e-5;
      EXPECT_NEAR(modes.omega(m - 1) / exact, 1.0, tolerance) << mass << " mode " << m;
    }
  }
}

TEST(FeDynamics, PulseTravelsAtTheWaveSpeed) {
  const double T = 10000.0, rho = 1.0;  // c = 100 m/s
  const CatenaryLine line = build_line(fe_wire(300.0, T, rho, 0.0, 0.25));
  const FeModel& model = line.fe()->model;
  const RunModel run = free_run(line, 2.5e-4, 299.0);
  RunData d = make_run_data(run);
  set_pulse(run, d, 100.0, 3.0, 0.01);
  const long steps = 4000;  // 1.0 s
  for (long k = 0; k < steps; ++k) step(run, d);
  // The right-going half of the pulse: its peak.
  double best = 0.0, where = 0.0;
  fe_of(run).sync_state(fe_of(d));
  const Eigen::VectorXd u = fe_of(run).natural(fe_of(d).u);
  for (int i = 0; i < model.num_dofs; ++i) {
    const double x = model.dof_position[static_cast<size_t>(i)];
    if (model.dof_is_rotation[static_cast<size_t>(i)] || x < 150.0) continue;
    if (u(i) > best) {
      best = u(i);
      where = x;
    }
  }
  const double speed = (where - 100.0) / (steps * 2.5e-4);
  EXPECT_NEAR(speed / std::sqrt(T / rho), 1.0, 3e-3) << "peak at " << where << " m";
  EXPECT_NEAR(best, 0.005, 2e-4);  // half the amplitude goes each way
}

TEST(FeDynamics, UndampedAverageAccelerationConservesEnergy) {
  // Two wires with linear droppers and supports (the thesis baseline, shortened), no damping.
  CatenarySpec c = test::thesis_baseline();
  c.method = "fe";
  c.spans.count = 2;
  c.fe.gravity = 0.0;
  c.fe.element_length = 0.5;
  const CatenaryLine line = build_line(c);
  const RunModel run = free_run(line, 1e-3, 150.0);
  RunData d = make_run_data(run);
  set_pulse(run, d, 50.0, 2.0, 0.02);
  const double e0 = wire_energy(run, d);
  ASSERT_GT(e0, 0.0);
  double worst = 0.0;
  for (int k = 0; k < 1500; ++k) {
    step(run, d);
    worst = std::max(worst, std::abs(wire_energy(run, d) / e0 - 1.0));
  }
  EXPECT_LT(worst, 1e-9);
  // HHT with alpha < 0 dissipates.
  const RunModel hht = free_run(line, 1e-3, 150.0, "hht", -0.1);
  RunData h = make_run_data(hht);
  set_pulse(hht, h, 50.0, 2.0, 0.02);
  for (int k = 0; k < 1500; ++k) step(hht, h);
  EXPECT_LT(wire_energy(hht, h), 0.999 * e0);
}

// One 55 m span with slack droppers and a pantograph pushing hard: droppers near it go slack,
// and a slack dropper carries no force (compression stiffness 0), at every step.
TEST(FeDynamics, SlackDropperCarriesNoCompression) {
  const CatenaryLine line = build_line(test::slack_dropper_span());
  ASSERT_EQ(line.fe()->statics.num_slack, 0);
  RunConfig config;
  config.speed = 100 / 3.6;
  config.time_step = 5e-4;
  const RunModel run = prepare_run(line, {test::one_mass(8.0, 2000.0, 100.0, 5e4, 250.0)}, config);
  const FeDynamics& m = fe_of(run);
  RunData data = make_run_data(run);
  const FeData& d = fe_of(data);
  long slack_steps = 0;
  while (!run_done(run, data)) {
    step(run, data);
    for (size_t k = 0; k < d.slack.size(); ++k) {
      const double e =
          m.dropper_e0[k] +
          (m.dropper_upper[k] >= 0 ? m.displacement(d, m.stored(m.dropper_upper[k])) : 0.0) -
          (m.dropper_lower[k] >= 0 ? m.displacement(d, m.stored(m.dropper_lower[k])) : 0.0);
      const double force = (d.slack[k] ? m.dropper_kc[k] : m.dropper_k[k]) * e;
      EXPECT_GE(force, -1e-6) << "dropper " << k << " at step " << data.step_index;
      if (d.slack[k]) {
        ++slack_steps;
        EXPECT_LE(e, 1e-12);
      }
    }
  }
  EXPECT_GT(slack_steps, 100);
  EXPECT_GT(data.statistics.max_slack, 0);
  EXPECT_EQ(data.statistics.unconverged_steps, 0);
}

// A light pantograph fast over a span leaves the wire: every sample of a separation carries
// exactly zero force (the contact law's zero, not the round-off of the last Newton step, which
// would count as contact or not by its sign), and the contact Newton keeps its Jacobian over
// most steps (a new one where contact is lost or regained), converging at every step.
TEST(FeDynamics, SeparatedStripsCarryExactlyZeroForce) {
  const CatenaryLine line = build_line(test::slack_dropper_span());
  RunConfig config;
  config.speed = 250 / 3.6;
  config.time_step = 5e-4;
  config.output_interval = 5e-4;
  const RunModel run = prepare_run(line, {test::one_mass(8.0, 2000.0, 100.0, 5e4, 40.0)}, config);
  RunData data = make_run_data(run);
  while (!run_done(run, data)) step(run, data);
  int lost = 0;
  int dust = 0;
  for (double f : data.result.pantographs[0].contact_force) {
    if (f <= 0.0) ++lost;
    if (f > 0.0 && f < 1e-6) ++dust;
    EXPECT_GE(f, 0.0);
  }
  EXPECT_GT(lost, 10);
  EXPECT_EQ(dust, 0);
  const RunStatistics& st = data.statistics;
  EXPECT_EQ(st.unconverged_steps, 0);
  EXPECT_GE(st.contact_jacobians, 2);  // the first, and at least one after a separation
  EXPECT_LT(10 * st.contact_jacobians, st.newton_iterations);
  std::printf("%d of %zu samples separated; %ld contact Jacobians for %ld iterations\n", lost,
              data.result.pantographs[0].contact_force.size(), st.contact_jacobians,
              st.newton_iterations);
}

/// Viscous dampers to ground (FeModel::dampers): force -c v at their DOFs, in the iteration
/// matrix and in the vector passes' recursions. With Newmark average acceleration and no other
/// damping, the discrete energy 1/2 u^T K0 u + 1/2 v^T M v of a linear line changes over a step
/// by exactly -dt sum_k c_k v_mid,k^2 (v_mid = (v0 + v1)/2): M a + C v + K u = 0 at both ends of
/// the step and u1 - u0 = dt v_mid, v1 - v0 = dt (a0 + a1)/2.
CatenaryLine with_dampers(const CatenarySpec& spec, const std::vector<double>& positions,
                          double coefficient) {
  CatenaryLine line = build_line(spec);
  FeModel& model = std::get<FeLine>(line.method).model;
  // On every wire, at the free node nearest each position.
  for (double x : positions) {
    for (int w = 0; w < model.catenary.num_wires(); ++w) {
      const FeWireMesh& mesh = model.wires[static_cast<size_t>(w)];
      size_t best = 1;  // the first node is pinned
      for (size_t i = 1; i < mesh.x.size(); ++i) {
        if (mesh.w_dof[i] >= 0 && std::abs(mesh.x[i] - x) < std::abs(mesh.x[best] - x)) best = i;
      }
      model.dampers.push_back({w, mesh.x[best], mesh.w_dof[best], coefficient});
    }
  }
  return line;
}

// A pulse at rest at x = 50 m with its acceleration a = -M^{-1} K0 u for either mass matrix.
void set_pulse_at_rest(const RunModel& run, RunData& data) {
  const FeDynamics& fe = fe_of(run);
  set_pulse(run, data, 50.0, 2.0, 0.02);
  FeData& d = fe_of(data);
  const Eigen::VectorXd u = fe.natural(d.u);
  Eigen::VectorXd a(u.size());
  fe.stiffness.multiply(u.data(), a.data());
  BandedLdlt mass_factor;
  ASSERT_TRUE(mass_factor.factor(fe.mass));
  mass_factor.solve(a.data());
  fe.set_natural(d.a, -a);
}

// The two-span thesis line in FE, 0.5 m elements, no gravity, with the given mass matrix.
CatenarySpec pulse_line_spec(const char* mass) {
  CatenarySpec c = test::thesis_baseline();
  c.method = "fe";
  c.spans.count = 2;
  c.fe.gravity = 0.0;
  c.fe.element_length = 0.5;
  c.fe.mass_matrix = mass;
  return c;
}

struct EnergyBalance {
  double start = 0.0;       ///< the wire energy of the pulse at rest
  double worst = 0.0;       ///< max over the steps of |change of energy + dt power|
  double imbalance = 0.0;   ///< its sum, signed
  double dissipated = 0.0;  ///< sum of dt power
};

// `steps` steps of a free run (free_run: Newmark average acceleration) from the pulse at rest,
// with each step's energy change set against dt power(v0, v1), v0 and v1 the step's end
// velocities in model order.
template <class Power>
EnergyBalance energy_balance(const RunModel& run, int steps, Power power) {
  const FeDynamics& fe = fe_of(run);
  const double dt = fe.time_step;
  RunData data = make_run_data(run);
  set_pulse_at_rest(run, data);
  EnergyBalance b;
  b.start = wire_energy(run, data);
  for (int k = 0; k < steps; ++k) {
    fe.sync_state(fe_of(data));
    const Eigen::VectorXd v0 = fe.natural(fe_of(data).v);
    const double e0 = wire_energy(run, data);
    step(run, data);
    fe.sync_state(fe_of(data));
    const double p = power(v0, fe.natural(fe_of(data).v));
    const double change = wire_energy(run, data) - e0;
    b.worst = std::max(b.worst, std::abs(change + dt * p));
    b.imbalance += change + dt * p;
    b.dissipated += dt * p;
  }
  return b;
}

// Round-off of the energies themselves is about 1e-16 of the energy per step.
void expect_balanced(const EnergyBalance& b, const char* mass, const char* what) {
  ASSERT_GT(b.start, 0.0) << mass;
  EXPECT_LT(b.worst, 1e-11 * b.start) << mass;
  EXPECT_LT(std::abs(b.imbalance), 1e-10 * b.start) << mass;
  EXPECT_GT(b.dissipated, 0.3 * b.start) << mass << ": the " << what << " hardly act";
  std::printf("%s, %s: dissipated %.4f of the energy; worst step imbalance %.2e, sum %.2e\n", mass,
              what, b.dissipated / b.start, b.worst / b.start, b.imbalance / b.start);
}

// Rayleigh damping C = aR M + bR K0 under average acceleration: each step's change of energy is
// exactly -dt v_mid^T C v_mid (v_mid the mean of the step's end velocities; see with_dampers),
// for both mass matrices; with a consistent mass this checks the recursion that carries M vp
// between the exact products (5 of them in the 1500 steps).
TEST(FeDynamics, RayleighDampingDissipatesExactlyItsPowerUnderAverageAcceleration) {
  for (const char* mass : {"lumped", "consistent"}) {
    CatenarySpec c = pulse_line_spec(mass);
    const double a_r = 0.5;   // 1/s
    const double b_r = 2e-4;  // s
    c.fe.rayleigh_mass = a_r;
    c.fe.rayleigh_stiffness = b_r;
    const CatenaryLine line = build_line(c);
    const FeModel& model = line.fe()->model;
    const RunModel run = free_run(line, 1e-3, 150.0);
    const FeDynamics& fe = fe_of(run);
    ASSERT_EQ(fe.rayleigh_mass, a_r);
    ASSERT_EQ(fe.rayleigh_stiffness, b_r);
    Eigen::VectorXd mv(model.num_dofs), kv(model.num_dofs);
    const auto power = [&](const Eigen::VectorXd& v0, const Eigen::VectorXd& v1) {
      const Eigen::VectorXd v_mid = 0.5 * (v0 + v1);
      fe.mass.multiply(v_mid.data(), mv.data());
      fe.stiffness.multiply(v_mid.data(), kv.data());
      return a_r * v_mid.dot(mv) + b_r * v_mid.dot(kv);
    };
    expect_balanced(energy_balance(run, 1500, power), mass, "Rayleigh terms");
  }
}

TEST(FeDynamics, DampersDissipateExactlyTheirPowerUnderAverageAcceleration) {
  for (const char* mass : {"lumped", "consistent"}) {
    // Dampers on both wires near each end and at mid-line, of the contact wire's impedance
    // sqrt(T rho).
    const double impedance = std::sqrt(28000.0 * 2.378);
    const CatenaryLine line = with_dampers(pulse_line_spec(mass), {1.0, 76.2, 150.0}, impedance);
    const FeModel& model = line.fe()->model;
    ASSERT_EQ(model.dampers.size(), 6u);
    const auto power = [&](const Eigen::VectorXd& v0, const Eigen::VectorXd& v1) {
      double p = 0.0;
      for (const FeDamper& damper : model.dampers) {
        const double v_mid = 0.5 * (v0(damper.dof) + v1(damper.dof));
        p += damper.coefficient * v_mid * v_mid;
      }
      return p;
    };
    // 1.5 s: several passages of the pulse, 5 K0 resyncs.
    expect_balanced(energy_balance(free_run(line, 1e-3, 150.0), 1500, power), mass, "dampers");
  }
}

// HHT-alpha with Rayleigh damping and dampers, for both mass matrices: every step of a free line
// satisfies its equation M a1 + (1+alpha) r(u1, v1) - alpha r(u0, v0) = 0, with
// r(u, v) = K0 u + (aR M + bR K0) v + sum_k c_k v_k formed here from the model's matrices,
// independently of the step's recursions (the carried linear force at the predictors, the
// internal force formed in the pass, the exact products every 256 steps). Tolerance 1e-10 of
// the largest internal force, set before the first run: measured 2e-11 for both masses (the
// recursions' round-off between their exact products); leaving the dampers out of the
// internal force formed after the pass gives 5e-2.
TEST(FeDynamics, HhtStepsSatisfyTheirEquationWithDampersAndRayleighDamping) {
  for (const char* mass : {"lumped", "consistent"}) {
    CatenarySpec spec = pulse_line_spec(mass);
    spec.fe.rayleigh_mass = 0.5;        // 1/s
    spec.fe.rayleigh_stiffness = 2e-4;  // s
    const double impedance = std::sqrt(28000.0 * 2.378);
    const CatenaryLine line = with_dampers(spec, {1.0, 76.2, 150.0}, impedance);
    const FeModel& model = line.fe()->model;
    const double alpha = -0.1;
    const RunModel run = free_run(line, 1e-3, 150.0, "hht", alpha);
    const FeDynamics& fe = fe_of(run);
    RunData data = make_run_data(run);
    set_pulse_at_rest(run, data);
    const Eigen::Index n = model.num_dofs;
    Eigen::VectorXd t(n);
    const auto internal = [&](const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
      Eigen::VectorXd r(n);
      fe.stiffness.multiply(u.data(), r.data());
      fe.stiffness.multiply(v.data(), t.data());
      r += spec.fe.rayleigh_stiffness * t;
      fe.mass.multiply(v.data(), t.data());
      r += spec.fe.rayleigh_mass * t;
      for (const FeDamper& damper : model.dampers)
        r(damper.dof) += damper.coefficient * v(damper.dof);
      return r;
    };
    double worst = 0.0;
    double largest = 0.0;
    for (int k = 0; k < 600; ++k) {
      fe.sync_state(fe_of(data));
      const Eigen::VectorXd r0 = internal(fe.natural(fe_of(data).u), fe.natural(fe_of(data).v));
      step(run, data);
      fe.sync_state(fe_of(data));
      const Eigen::VectorXd r1 = internal(fe.natural(fe_of(data).u), fe.natural(fe_of(data).v));
      const Eigen::VectorXd a1 = fe.natural(fe_of(data).a);
      fe.mass.multiply(a1.data(), t.data());
      const Eigen::VectorXd residual = t + (1.0 + alpha) * r1 - alpha * r0;
      worst = std::max(worst, residual.cwiseAbs().maxCoeff());
      largest = std::max(largest, r1.cwiseAbs().maxCoeff());
    }
    ASSERT_GT(largest, 0.0) << mass;
    EXPECT_LT(worst, 1e-10 * largest) << mass;
    std::printf("%s: worst HHT residual %.2e of the largest internal force\n", mass,
                worst / largest);
  }
}

// A damper of coefficient 0 changes nothing, bit for bit, in a run with contact, slack
// droppers, HHT and the K0 resyncs (lumped and consistent mass).
TEST(FeDynamics, ZeroDamperChangesNothing) {
  for (const char* mass : {"lumped", "consistent"}) {
    const CatenarySpec spec = test::slack_dropper_span(mass);
    const CatenaryLine plain = build_line(spec);
    const CatenaryLine damped = with_dampers(spec, {0.5, 27.5, 54.5}, 0.0);
    ASSERT_EQ(damped.fe()->model.dampers.size(), 6u);
    RunConfig config;
    config.speed = 100 / 3.6;
    config.time_step = 5e-4;
    const PantographSpec panto = test::one_mass(8.0, 2000.0, 100.0, 5e4, 250.0);
    const RunModel run_plain = prepare_run(plain, {panto}, config);
    const RunModel run_damped = prepare_run(damped, {panto}, config);
    RunData a = make_run_data(run_plain);
    RunData b = make_run_data(run_damped);
    while (!run_done(run_plain, a)) {
      step(run_plain, a);
      step(run_damped, b);
    }
    EXPECT_GT(a.statistics.solver_updates, 2) << mass;
    EXPECT_EQ(a.result.pantographs[0].contact_force, b.result.pantographs[0].contact_force) << mass;
    FeData& da = fe_of(a);
    FeData& db = fe_of(b);
    fe_of(run_plain).sync_state(da);
    fe_of(run_damped).sync_state(db);
    for (Eigen::Index i = 0; i < da.u.size(); ++i) {
      ASSERT_EQ(da.u(i), db.u(i)) << mass << " " << i;
      ASSERT_EQ(da.v(i), db.v(i)) << mass << " " << i;
      ASSERT_EQ(da.a(i), db.a(i)) << mass << " " << i;
    }
  }
}

/// Contact force of a one-mass pantograph on a trolley wire over two spans.
std::vector<double> trolley_force(double h, double dt) {
  CatenarySpec c = fe_wire(80.0, 15000.0, 1.2, 100.0, h);
  c.spans.lengths = {40.0, 40.0};
  SupportSpec s;
  s.wire = "wire";
  s.stiffness = 2e5;
  c.supports = {s};
  c.fe.rayleigh_mass = 0.05;
  RunConfig run;
  run.speed = 120 / 3.6;
  run.time_step = dt;
  run.output_interval = 4e-3;
  run.end_position = 76.0;
  run.integrator.scheme = "newmark";
  return simulate(build_line(c), {test::one_mass(10.0, 500.0, 40.0, 2e4, 120.0)}, run)
      .pantographs[0]
      .contact_force;
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  const size_t n = std::min(a.size(), b.size());
  for (size_t k = 0; k < n; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s / static_cast<double>(n));
}

TEST(FeDynamics, ConvergesInElementSizeAndStep) {
  // Element size at a fine step.
  const auto ref_h = trolley_force(0.125, 2.5e-4);
  const double e1 = rms_difference(trolley_force(1.0, 2.5e-4), ref_h);
  const double e2 = rms_difference(trolley_force(0.5, 2.5e-4), ref_h);
  const double e3 = rms_difference(trolley_force(0.25, 2.5e-4), ref_h);
  EXPECT_GT(e1, 1.5 * e2);
  EXPECT_GT(e2, 1.5 * e3);
  // Step at 0.25 m elements. Average acceleration is second order for smooth problems; the
  // moving contact load crosses element joints and the support (kinks in the load path), which
  // leaves an observed ratio of about 2 - 2.5 per halving against the finest step (measured
  // 4.0, 2.0, 0.78 N; docs/fe-model.md).
  const auto ref_t = trolley_force(0.25, 2.5e-4);
  const double s1 = rms_difference(trolley_force(0.25, 2e-3), ref_t);
  const double s2 = rms_difference(trolley_force(0.25, 1e-3), ref_t);
  const double s3 = rms_difference(trolley_force(0.25, 5e-4), ref_t);
  EXPECT_GT(s1, 1.7 * s2);
  EXPECT_GT(s2, 1.7 * s3);
  RecordProperty("element_errors_N", fmt::format("{:.3g} {:.3g} {:.3g}", e1, e2, e3));
  RecordProperty("step_errors_N", fmt::format("{:.3g} {:.3g} {:.3g}", s1, s2, s3));
  std::printf("element-size errors %.3g %.3g %.3g N; step errors %.3g %.3g %.3g N\n", e1, e2, e3,
              s1, s2, s3);
}

}  // namespace
}  // namespace pantosim
