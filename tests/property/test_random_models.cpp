/// \file
/// Property tests: randomly generated valid catenaries (1-3 wires, supports, droppers, point
/// masses) and pantographs (1-3 stages) in physical ranges never give non-finite results and
/// always satisfy the invariants of the modal model and of the statistics. Every case comes
/// from a std::mt19937 seeded from kRandomModelSeed + trial; failures print the seed, so a failing case is
/// reproduced by rerunning with that seed (docs/robustness.md).

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "pantosim/analysis/contact_statistics.hpp"
#include "pantosim/catenary/catenary_model.hpp"
#include "pantosim/catenary/modes.hpp"
#include "pantosim/error.hpp"
#include "pantosim/simulation/simulation.hpp"

namespace {

using namespace pantosim;

constexpr unsigned kRandomModelSeed = 20240611;

#if defined(__SANITIZE_ADDRESS__)
constexpr int kRandomModelTrials =
    6;  // the sanitizers run ~10x slower: fewer cases, the same properties
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr int kRandomModelTrials = 6;
#else
constexpr int kRandomModelTrials = 40;
#endif
#else
constexpr int kRandomModelTrials = 40;
#endif

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
int integer(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}
/// Log-uniform in [lo, hi]: stiffnesses span decades.
double log_uniform(std::mt19937& rng, double lo, double hi) {
  return std::exp(uniform(rng, std::log(lo), std::log(hi)));
}

/// A random valid catenary: wires from the top down, the last one the contact wire.
CatenarySpec random_catenary(std::mt19937& rng) {
  CatenarySpec c;
  c.name = "random";
  c.spans.count = integer(rng, 1, 4);
  c.spans.length = uniform(rng, 30.0, 80.0);
  const int num_wires = integer(rng, 1, 3);
  for (int w = 0; w < num_wires; ++w) {
    WireSpec wire;
    wire.name = fmt::format("wire{}", w);
    wire.tension = uniform(rng, 8.0e3, 3.0e4);
    wire.linear_density = uniform(rng, 0.5, 2.5);
    wire.bending_stiffness = integer(rng, 0, 3) == 0 ? 0.0 : uniform(rng, 10.0, 3000.0);
    c.wires.push_back(wire);
  }
  if (c.spans.count > 1) {  // towers at the interior span boundaries, on the top wire
    SupportSpec s;
    s.wire = c.wires.front().name;
    s.stiffness = log_uniform(rng, 1.0e5, 2.0e7);
    c.supports.push_back(s);
  }
  for (int w = 0; w + 1 < num_wires; ++w) {  // droppers between neighbouring wires
    DropperSpec d;
    d.upper_wire = c.wires[static_cast<std::size_t>(w)].name;
    d.lower_wire = c.wires[static_cast<std::size_t>(w + 1)].name;
    d.stiffness = log_uniform(rng, 1.0e4, 5.0e7);
    d.placement.per_span = integer(rng, 2, 8);
    c.droppers.push_back(d);
  }
  if (integer(rng, 0, 1) == 1) {  // clamps on the contact wire
    PointMassSpec m;
    m.wire = c.wires.back().name;
    m.mass = uniform(rng, 0.2, 3.0);
    m.placement.per_span = integer(rng, 1, 4);
    c.point_masses.push_back(m);
  }
  c.modal.sine_terms = integer(rng, 6, 20);
  c.modal.num_modes = 0;  // every physical mode
  c.modal.damping_ratio = uniform(rng, 0.0, 0.05);
  return c;
}

/// A random valid pantograph of 1-3 stages, base to head.
PantographSpec random_pantograph(std::mt19937& rng) {
  PantographSpec p;
  p.name = "random";
  p.static_uplift = uniform(rng, 40.0, 150.0);
  p.contact_stiffness = log_uniform(rng, 5.0e3, 1.0e5);
  const int num_stages = integer(rng, 1, 3);
  for (int s = 0; s < num_stages; ++s) {
    PantographStageSpec stage;
    stage.name = fmt::format("stage{}", s);
    stage.mass = uniform(rng, 3.0, 25.0);
    stage.stiffness = integer(rng, 0, 2) == 0 ? 0.0 : log_uniform(rng, 50.0, 2.0e4);
    stage.damping = uniform(rng, 0.0, 100.0);
    stage.one_way_damping = integer(rng, 0, 1) == 0 ? 0.0 : uniform(rng, 0.0, 100.0);
    if (integer(rng, 0, 2) == 0) {
      stage.stop_min = -uniform(rng, 0.02, 0.3);
      stage.stop_max = uniform(rng, 0.02, 0.3);
    }
    p.stages.push_back(stage);
  }
  return p;
}

std::string seed_note(unsigned seed) {
  return fmt::format("seed {} (std::mt19937; rerun the trial with this seed)", seed);
}

TEST(PropertyModes, RandomCatenariesGiveOrthogonalAscendingFiniteModes) {
  for (int trial = 0; trial < kRandomModelTrials; ++trial) {
    const unsigned seed = kRandomModelSeed + static_cast<unsigned>(trial);
    std::mt19937 rng(seed);
    const CatenarySpec spec = random_catenary(rng);
    CatenaryModel model;
    ModalBasis modes;
    try {
      model = build_catenary(spec);
      modes = compute_modes(model);
    } catch (const std::exception& e) {
      ADD_FAILURE() << seed_note(seed) << ": a valid catenary was refused: " << e.what();
      continue;
    }
    ASSERT_GT(modes.num_modes(), 0) << seed_note(seed);
    const FourierLagrangeMatrices fl = assemble_fourier_lagrange(model, modes.sine_terms);
    const Eigen::MatrixXd& phi = modes.coefficients;
    ASSERT_TRUE(phi.allFinite()) << seed_note(seed);
    ASSERT_TRUE(modes.omega.allFinite()) << seed_note(seed);
    const Eigen::MatrixXd modal_mass = phi.transpose() * fl.mass * phi;
    for (int i = 0; i < modes.num_modes(); ++i) {
      EXPECT_GT(modes.omega(i), 0.0) << seed_note(seed) << " mode " << i + 1;
      if (i > 0) {
        EXPECT_GE(modes.omega(i), modes.omega(i - 1)) << seed_note(seed);
      }
      EXPECT_GT(modes.modal_mass(i), 0.0) << seed_note(seed);
      EXPECT_NEAR(modal_mass(i, i), modes.modal_mass(i), 1e-9 * modes.modal_mass(i))
          << seed_note(seed) << " mode " << i + 1;
      for (int j = 0; j < i; ++j) {
        EXPECT_LT(std::abs(modal_mass(i, j)), 1e-8 * std::sqrt(modal_mass(i, i) * modal_mass(j, j)))
            << seed_note(seed) << " modes " << j + 1 << ", " << i + 1;
      }
      const Eigen::VectorXd k_phi = fl.stiffness * phi.col(i);
      const Eigen::VectorXd residual =
          k_phi - modes.omega(i) * modes.omega(i) * (fl.mass * phi.col(i));
      EXPECT_LT(residual.norm(), 1e-7 * k_phi.norm()) << seed_note(seed) << " mode " << i + 1;
    }
  }
}

TEST(PropertySimulation, RandomModelsGiveFiniteRunsAndBoundedStatistics) {
  for (int trial = 0; trial < kRandomModelTrials; ++trial) {
    const unsigned seed = kRandomModelSeed + 1000u + static_cast<unsigned>(trial);
    std::mt19937 rng(seed);
    const CatenarySpec spec = random_catenary(rng);
    std::vector<PantographSpec> pantographs = {random_pantograph(rng)};
    if (integer(rng, 0, 3) == 0) {  // sometimes a second pantograph behind the first
      pantographs.push_back(random_pantograph(rng));
      pantographs.back().offset = uniform(rng, 5.0, 20.0);
    }
    try {
      const CatenaryLine line = build_line(spec);
      RunConfig run;
      // Below the contact wire's wave speed, and a step the stability check accepts.
      run.speed = uniform(rng, 0.3, 0.8) * line.catenary().contact_wave_speed();
      run.time_step = std::min(
          1.0e-3,
          0.5 * check_step(line.modal()->modes, make_pantographs(pantographs)).max_stable_step);
      run.output_interval = 0.0;
      const SimulationResult result = simulate(line, pantographs, run);
      ASSERT_EQ(result.pantographs.size(), pantographs.size()) << seed_note(seed);
      for (const PantographHistory& h : result.pantographs) {
        ASSERT_GT(h.num_samples(), 1) << seed_note(seed);
        for (int k = 0; k < h.num_samples(); ++k) {
          const auto i = static_cast<std::size_t>(k);
          ASSERT_TRUE(std::isfinite(h.contact_force[i]) && std::isfinite(h.wire_height[i]) &&
                      std::isfinite(h.position[i]))
              << seed_note(seed) << " sample " << k;
          ASSERT_GE(h.contact_force[i], 0.0) << seed_note(seed) << " sample " << k;
        }
        const ContactStatistics s = contact_statistics(h, run.window);
        for (double v : {s.max, s.min, s.mean, s.std, s.percent_variation, s.loss_fraction}) {
          ASSERT_TRUE(std::isfinite(v)) << seed_note(seed);
        }
        EXPECT_GE(s.min, 0.0) << seed_note(seed);
        EXPECT_LE(s.min, s.mean) << seed_note(seed);
        EXPECT_LE(s.mean, s.max) << seed_note(seed);
        EXPECT_GE(s.std, 0.0) << seed_note(seed);
        EXPECT_LE(s.std, s.max - s.min + 1e-9 * s.max) << seed_note(seed);
        EXPECT_GE(s.loss_fraction, 0.0) << seed_note(seed);
        EXPECT_LE(s.loss_fraction, 1.0) << seed_note(seed);
        EXPECT_EQ(s.loss_of_contact, s.loss_fraction > 0.0) << seed_note(seed);
        EXPECT_GE(s.percent_variation, 0.0) << seed_note(seed);
        EXPECT_GT(s.num_samples, 0) << seed_note(seed);
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << seed_note(seed) << ": " << e.what();
    }
  }
}

}  // namespace
