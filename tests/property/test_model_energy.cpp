/// \file
/// Energy balance of the end-to-end fuzzer's models (tests/support/random_case.hpp) with every
/// damping off: a random modal line (1-3 wires, supports, droppers, clamps) read from its case
/// text, one random pantograph of 1-3 stages standing on it at the coupled static equilibrium,
/// its head given a kick small enough to keep contact (the contact spring's energy cannot pass
/// the kick's, so the strip force stays within 10 % of the uplift). The total energy (modal energy of the line, kinetic and spring energy of the
/// stages, contact spring, work potential of the uplift) then changes only by RK4's error: it
/// stays small and falls at least 8-fold when the step is halved (RK4: 16-fold), unless it is
/// already at round-off. Every case comes from std::mt19937 seeded with kEnergySeed + trial.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <Eigen/Dense>

#include "pantosim/case/case.hpp"
#include "pantosim/simulation/simulation.hpp"
#include "support/random_case.hpp"

namespace pantosim {
namespace {

constexpr unsigned kEnergySeed = 20261217;

#if defined(__SANITIZE_ADDRESS__)
constexpr int kEnergyTrials = 4;  // the sanitizers run ~10x slower
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr int kEnergyTrials = 4;
#else
constexpr int kEnergyTrials = 16;
#endif
#else
constexpr int kEnergyTrials = 16;
#endif

/// Total energy of the standing run (modal state first, then the pantograph's [y, v]; the
/// pantograph's states are displacements from its static position, the strip force is
/// ks (y_head - y_wire) + F_s, clamped at 0, and the uplift F0 = F_s drives the head).
double total_energy(const RunData& d, const ModalBasis& modes, const PantographSpec& p, double x) {
  const int N = modes.num_modes();
  double e = 0.0, y_wire = 0.0;
  for (int i = 0; i < N; ++i) {
    const double z = d.state(i), zd = d.state(N + i);
    e += 0.5 * modes.modal_mass(i) * (zd * zd + modes.omega(i) * modes.omega(i) * z * z);
    y_wire += z * modes.shape(i, modes.contact_wire, x);
  }
  const int n = static_cast<int>(p.stages.size());
  for (int s = 0; s < n; ++s) {
    const double y = d.state(2 * N + s), v = d.state(2 * N + n + s);
    const double travel = y - (s > 0 ? d.state(2 * N + s - 1) : 0.0);
    const auto& stage = p.stages[static_cast<std::size_t>(s)];
    e += 0.5 * stage.mass * v * v + 0.5 * stage.stiffness * travel * travel;
  }
  const double y_head = d.state(2 * N + n - 1);
  const double ks = p.contact_stiffness, fs = p.static_uplift;
  const double gap = y_head - y_wire;
  // Potential of the one-sided strip spring, continuous where the force reaches 0.
  const double strip = ks * gap + fs > 0.0 ? 0.5 * ks * gap * gap + fs * gap : -fs * fs / (2 * ks);
  return e + strip - fs * y_head;
}

/// The coupled static equilibrium with the strip in contact (the run itself starts with the wire
/// undeflected): the modes under the strip force F, M_i w_i^2 z_i = F phi_i(x), and the stages
/// under the head's share F0 - F, F = ks (y_head - y_wire) + F_s. A stage left floating (no
/// spring to anything) takes the least-squares position; it stays at rest.
void set_static_equilibrium(RunData& d, const ModalBasis& modes, const PantographSpec& p,
                            double x) {
  const int N = modes.num_modes(), n = static_cast<int>(p.stages.size());
  const double ks = p.contact_stiffness, fs = p.static_uplift;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(N + n, N + n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(N + n);
  Eigen::VectorXd phi(N);
  for (int i = 0; i < N; ++i) phi(i) = modes.shape(i, modes.contact_wire, x);
  const int head = N + n - 1;
  for (int i = 0; i < N; ++i) {  // M w^2 z_i - phi_i (ks (y_head - phi.z) + F_s) = 0
    a(i, i) = modes.modal_mass(i) * modes.omega(i) * modes.omega(i);
    a.row(i).head(N) += ks * phi(i) * phi.transpose();
    a(i, head) -= ks * phi(i);
    b(i) = fs * phi(i);
  }
  for (int s = 0; s < n; ++s) {  // links: k_s (y_s - y_{s-1}) on stage s, the opposite below
    const double k = p.stages[static_cast<std::size_t>(s)].stiffness;
    a(N + s, N + s) += k;
    if (s > 0) {
      a(N + s, N + s - 1) -= k;
      a(N + s - 1, N + s) -= k;
      a(N + s - 1, N + s - 1) += k;
    }
  }
  a(head, head) += ks;  // the head: F - F0 = ks (y_head - phi.z), F0 = F_s
  a.row(head).head(N) -= ks * phi.transpose();
  const Eigen::VectorXd u = a.completeOrthogonalDecomposition().solve(b);
  d.state.setZero();
  d.state.head(N) = u.head(N);
  d.state.segment(2 * N, n) = u.tail(n);
}

struct Drift {
  double relative = 0.0;  ///< max |E(t) - E(0)| over the kick's energy
  bool kept_contact = true;
};

Drift energy_drift(const Case& c, const CatenaryLine& line, double dt, double kick) {
  RunConfig run = c.run;
  run.speed = 1e-9;                                // standing: the load does no work by moving
  run.end_position = run.start_position + 0.5e-9;  // 0.5 s
  run.time_step = dt;
  run.output_interval = 0.0;
  const ModalBasis& modes = line.modal()->modes;
  const PantographSpec& p = c.pantographs.front();
  const RunModel model = prepare_run(line, c.pantographs, run);
  RunData d = make_run_data(model);
  const int n = static_cast<int>(p.stages.size());
  set_static_equilibrium(d, modes, p, run.start_position);
  d.state(2 * modes.num_modes() + 2 * n - 1) = kick;  // the head's velocity
  const double scale = 0.5 * p.stages.back().mass * kick * kick;
  const double x = run.start_position;
  // The first step still uses the rate make_run_data() evaluated at the state it made (RK4's
  // k1 is carried from step to step): the balance starts after it.
  step(model, d);
  const double e0 = total_energy(d, modes, p, x);
  Drift out;
  while (!run_done(model, d)) {
    step(model, d);
    out.kept_contact = out.kept_contact && d.contact_force(0) > 0.0;
    out.relative = std::max(out.relative, std::abs(total_energy(d, modes, p, x) - e0) / scale);
  }
  return out;
}

TEST(ModelEnergy, UndampedRandomModelsKeepTheirEnergyWithinTheIntegratorsError) {
  test::RandomCaseOptions options;
  options.damping = false;
  options.stops = false;
  options.max_pantographs = 1;
  options.method = "modal";
  int checked = 0;
  for (int trial = 0; trial < kEnergyTrials; ++trial) {
    const unsigned seed = kEnergySeed + static_cast<unsigned>(trial);
    std::mt19937 rng(seed);
    const test::RandomCase rc = test::random_case(rng, options);
    const std::string note = "seed " + std::to_string(seed) + " (tests/support/random_case.hpp)";
    Case c;
    try {
      c = parse_case(rc.text, "random.toml", ".");
    } catch (const std::exception& e) {
      ADD_FAILURE() << note << ": the generated case was refused: " << e.what() << "\n" << rc.text;
      continue;
    }
    const CatenaryLine line = build_line(c.catenary);
    const PantographSpec& p = c.pantographs.front();
    // A tenth of the head speed at which the strip would leave the wire when stiff on it.
    const double kick =
        0.1 * p.static_uplift / std::sqrt(p.contact_stiffness * p.stages.back().mass);
    const double dt = c.run.time_step;
    const Drift coarse = energy_drift(c, line, dt, kick);
    const Drift fine = energy_drift(c, line, 0.5 * dt, kick);
    ASSERT_TRUE(coarse.kept_contact && fine.kept_contact) << note << ": the test assumes contact";
    EXPECT_LT(coarse.relative, 1e-2) << note;
    if (coarse.relative > 1e-9) {
      EXPECT_GT(coarse.relative / fine.relative, 8.0)
          << note << ": dt " << dt << " drift " << coarse.relative << ", dt/2 " << fine.relative;
    }
    ++checked;
  }
  EXPECT_EQ(checked, kEnergyTrials);
}

}  // namespace
}  // namespace pantosim
