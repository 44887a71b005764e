// The coupled simulation: invariants, analytic limits, input checks and the plug-in interface.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pantosim/analysis/contact_statistics.hpp"
#include "pantosim/error.hpp"
#include "pantosim/simulation/simulation.hpp"
#include "support/thesis_specs.hpp"

#include <utility>

namespace pantosim {
namespace {

/// A modal line and its modes.
struct Line {
  explicit Line(CatenaryLine built) : line(std::move(built)), modes(line.modal()->modes) {}
  Line(const Line&) = delete;
  CatenaryLine line;
  const ModalBasis& modes;
};

Line baseline(double damping_ratio = 0.02) {
  CatenarySpec spec = test::thesis_baseline();
  spec.modal.damping_ratio = damping_ratio;
  return Line(build_line(spec));
}

RunConfig thesis_run(double kmh) {
  RunConfig run;
  run.speed = kmh / 3.6;
  return run;
}

std::string run_error_key(const Line& s, const RunConfig& run) {
  try {
    simulate(s.line, make_pantographs({thesis_prototype_1()}), run);
  } catch (const InputError& e) {
    return e.key();
  }
  return "";
}

// Total energy of a one-mass pantograph (head spring k to the base) pressing on the wire at x,
// with undamped modes: modal energy + head energy + strip spring - work potential of F0 on
// the wire (the head is driven by -K_s (y_h - y_w), the wire by K_s (y_h - y_w) + F0).
double coupled_energy(const RunData& d, const ModalBasis& modes, double x, double m, double k,
                      double ks, double f0) {
  const int N = modes.num_modes();
  double e = 0.0, yw = 0.0;
  for (int i = 0; i < N; ++i) {
    const double z = d.state(i), zd = d.state(N + i);
    e += 0.5 * modes.modal_mass(i) * (zd * zd + modes.omega(i) * modes.omega(i) * z * z);
    yw += z * modes.shape(i, modes.contact_wire, x);
  }
  const double yh = d.state(2 * N), vh = d.state(2 * N + 1);
  return e + 0.5 * m * vh * vh + 0.5 * k * yh * yh + 0.5 * ks * (yh - yw) * (yh - yw) - f0 * yw;
}

double energy_drift(double dt) {
  const Line s = baseline(0.0);
  const double m = 10.0, k = 3000.0, ks = 50000.0, f0 = 200.0, x = 100.0;
  RunConfig run;
  run.speed = 1e-9;  // effectively standing still: the load does no work by moving
  run.start_position = x;
  run.end_position = x + 1e-9;
  run.time_step = dt;
  const RunModel model = prepare_run(s.line, {test::one_mass(m, k, 0.0, ks, f0)}, run);
  RunData d = make_run_data(model);
  const double e0 = coupled_energy(d, s.modes, x, m, k, ks, f0);
  while (!run_done(model, d)) {
    step(model, d);
    EXPECT_GT(d.contact_force(0), 0.0) << "the test assumes permanent contact";
  }
  const double e1 = coupled_energy(d, s.modes, x, m, k, ks, f0);
  // Relative to the static strip-spring energy, the scale of the energy exchanged.
  return std::abs(e1 - e0) / (0.5 * f0 * f0 / ks);
}

TEST(Simulate, EnergyIsConservedWithoutDampingAndItsDriftFallsWithTheStepAsRk4) {
  const double coarse = energy_drift(2e-3);
  const double fine = energy_drift(1e-3);
  EXPECT_LT(coarse, 1e-2);
  // RK4's energy error on an oscillator falls like dt^4 or faster (ratio 16 per halving).
  EXPECT_GT(coarse / fine, 12.0) << "coarse " << coarse << " fine " << fine;
}

TEST(Simulate, SlowConstantLoadGivesTheStaticDeflection) {
  // A pantograph that is nothing but a constant force F, moving slowly: the wire under it sits
  // at the static deflection F sum_i phi_i(x)^2 / (M_i omega_i^2) of the kept modes.
  class ConstantForce final : public Pantograph {
   public:
    int num_states() const override { return 0; }
    int num_bodies() const override { return 0; }
    const std::string& body_name(int) const override { return name_; }
    double static_uplift() const override { return 100.0; }
    void initial_state(std::span<double>) const override {}
    double contact_force(std::span<const double>, int, double, double) const override {
      return 100.0;
    }
    void derivative(std::span<const double>, std::span<const double>, const PantographInput&,
                    std::span<double>) const override {}
    double body_displacement(std::span<const double>, int) const override { return 0.0; }
    double max_rate() const override { return 0.0; }
    double contact_stiffness() const override { return 0.0; }
    double head_mass() const override { return 1.0; }

   private:
    std::string name_ = "force";
  };
  const Line s = baseline(0.7);  // heavy modal damping: no free vibration left
  std::vector<MovingPantograph> pantographs;
  pantographs.push_back({std::make_unique<ConstantForce>(), "constant force", 0.0});
  RunConfig run;
  run.speed = 2.0;
  run.start_position = 20.0;
  run.end_position = 60.0;
  run.time_step = 2e-3;
  const SimulationResult r = simulate(s.line, std::move(pantographs), run);
  const PantographHistory& h = r.pantographs[0];
  for (int k = h.num_samples() / 2; k < h.num_samples(); k += 1000) {
    const double x = h.position[static_cast<size_t>(k)];
    double expected = 0.0;
    for (int i = 0; i < s.modes.num_modes(); ++i) {
      const double phi = s.modes.shape(i, s.modes.contact_wire, x);
      expected += 100.0 * phi * phi / (s.modes.modal_mass(i) * s.modes.omega(i) * s.modes.omega(i));
    }
    EXPECT_NEAR(h.wire_height[static_cast<size_t>(k)], expected, 0.02 * expected) << "x = " << x;
  }
}

TEST(Simulate, TwoIdenticalPantographsAtOnePointActAsOneOfDoubleSize) {
  // Eq. B.6 superposes the pantographs' forcing: two equal pantographs at the same place are
  // one pantograph with every mass, stiffness, damping and the uplift doubled.
  const Line s = baseline();
  const PantographSpec one = thesis_prototype_2();
  PantographSpec doubled = one;
  doubled.static_uplift *= 2;
  doubled.contact_stiffness *= 2;
  for (auto& stage : doubled.stages) {
    stage.mass *= 2;
    stage.stiffness *= 2;
    stage.damping *= 2;
  }
  const RunConfig run = thesis_run(200);
  const SimulationResult pair = simulate(s.line, make_pantographs({one, one}), run);
  const SimulationResult single = simulate(s.line, make_pantographs({doubled}), run);
  const auto& a = pair.pantographs[0];
  const auto& b = pair.pantographs[1];
  const auto& c = single.pantographs[0];
  ASSERT_EQ(a.num_samples(), c.num_samples());
  for (int k = 0; k < c.num_samples(); k += 97) {
    const size_t i = static_cast<size_t>(k);
    EXPECT_EQ(a.contact_force[i], b.contact_force[i]);
    EXPECT_NEAR(a.contact_force[i] + b.contact_force[i], c.contact_force[i], 1e-6);
    EXPECT_NEAR(a.wire_height[i], c.wire_height[i], 1e-9);
  }
}

TEST(Simulate, TrailingPantographOffTheLinePressesOnAFixedWire) {
  const Line s = baseline();
  PantographSpec trailing = thesis_prototype_1();
  trailing.offset = 30.0;
  const SimulationResult r =
      simulate(s.line, make_pantographs({thesis_prototype_1(), trailing}), thesis_run(200));
  const auto& h = r.pantographs[1];
  for (int k = 0; k < h.num_samples() && h.position[static_cast<size_t>(k)] < 0.0; ++k) {
    EXPECT_EQ(h.wire_height[static_cast<size_t>(k)], 0.0);
    EXPECT_EQ(h.contact_force[static_cast<size_t>(k)], 90.0);
  }
  EXPECT_DOUBLE_EQ(h.position.front(), -30.0);
  EXPECT_NE(h.wire_height.back(), 0.0);  // on the line by the end
}

TEST(Simulate, HistorySamplingDoesNotChangeTheRun) {
  const Line s = baseline();
  RunConfig every = thesis_run(200);
  RunConfig sparse = every;
  sparse.output_interval = 5e-3;
  const auto a = simulate(s.line, make_pantographs({thesis_prototype_1()}), every).pantographs[0];
  const auto b = simulate(s.line, make_pantographs({thesis_prototype_1()}), sparse).pantographs[0];
  ASSERT_EQ(b.num_samples(), (a.num_samples() - 1) / 5 + 1);
  for (int k = 0; k < b.num_samples(); ++k) {
    EXPECT_EQ(b.contact_force[static_cast<size_t>(k)], a.contact_force[static_cast<size_t>(5 * k)]);
    EXPECT_EQ(b.time[static_cast<size_t>(k)], a.time[static_cast<size_t>(5 * k)]);
  }
}

TEST(Simulate, SnapshotsAgreeWithTheHistoryAtTheContactPoint) {
  const Line s = baseline();
  RunConfig run = thesis_run(200);
  run.snapshot_times = {0.0, 0.9};
  run.snapshot_points = 2287;  // 0.1 m apart: at 0.9 s the pantograph is at 50.0 m, point 500
  const SimulationResult r = simulate(s.line, make_pantographs({thesis_prototype_1()}), run);
  ASSERT_EQ(r.snapshots.size(), 2u);
  for (double y : r.snapshots[0].wire_displacement[1]) EXPECT_EQ(y, 0.0);  // at rest at t = 0
  const WireSnapshot& snap = r.snapshots[1];
  EXPECT_NEAR(snap.pantograph_positions[0], 50.0, 1e-9);
  EXPECT_NEAR(r.snapshot_positions[500], 50.0, 1e-9);
  EXPECT_NEAR(snap.wire_displacement[1][500], r.pantographs[0].wire_height[900], 1e-12);
  EXPECT_GT(snap.wire_displacement[1][500], 0.01);  // lifted by about 4 cm in Fig 4.11
  // The uplift recorded at the towers is the contact wire's displacement there.
  ASSERT_EQ(r.support_positions.size(), 2u);
  EXPECT_NEAR(r.snapshot_positions[762], r.support_positions[0], 1e-9);
  EXPECT_NEAR(r.support_uplift[0][900], snap.wire_displacement[1][762], 1e-12);
  EXPECT_LT(std::abs(r.support_uplift[0][900]),
            0.2 * snap.wire_displacement[1][500]);  // towers are stiff
}

TEST(Simulate, ContactForceConvergesWithTheStep) {
  const Line s = baseline();
  auto force = [&](double dt) {
    RunConfig run = thesis_run(150);
    run.time_step = dt;
    run.output_interval = 4e-3;
    return simulate(s.line, make_pantographs({thesis_prototype_2()}), run)
        .pantographs[0]
        .contact_force;
  };
  const auto f4 = force(4e-3), f2 = force(2e-3), f1 = force(1e-3);
  double d42 = 0.0, d21 = 0.0;
  for (size_t k = 0; k < f1.size(); ++k) {
    d42 = std::max(d42, std::abs(f4[k] - f2[k]));
    d21 = std::max(d21, std::abs(f2[k] - f1[k]));
  }
  EXPECT_LT(d21, 0.1);        // N: 2 ms is already converged to a tenth of a newton
  EXPECT_GT(d42 / d21, 8.0);  // and the error falls at high order
}

// The step check's coupled rate is sqrt(rigid^2 + k_c F_max), F_max = max_x sum_i phi_i(x)^2 / M_i
// over x_k = k L / (16 M): formed here from the mode shapes point by point, against
// check_step's cosine-polynomial form of the same sum (round-off apart, the same number).
TEST(Simulate, StepCheckUsesTheWiresLargestPointFlexibility) {
  for (int terms : {20, 64}) {
    CatenarySpec spec = test::thesis_baseline();
    spec.modal.sine_terms = terms;
    spec.modal.num_modes = 0;  // every physical mode below the cut-off
    const Line s(build_line(spec));
    const std::vector<MovingPantograph> pantographs = make_pantographs({thesis_prototype_1()});
    const int M = s.modes.sine_terms;
    double flexibility = 0.0;
    for (int k = 1; k < 16 * M; ++k) {
      const double x = s.modes.length * k / (16.0 * M);
      double f = 0.0;
      for (int i = 0; i < s.modes.num_modes(); ++i) {
        f += std::pow(s.modes.shape(i, s.modes.contact_wire, x), 2) / s.modes.modal_mass(i);
      }
      flexibility = std::max(flexibility, f);
    }
    const Pantograph& p = *pantographs.front().dynamics;
    const double coupled =
        std::sqrt(p.max_rate() * p.max_rate() + p.contact_stiffness() * flexibility);
    const double expected = std::max(s.modes.omega.maxCoeff(), coupled);
    ASSERT_GT(coupled, s.modes.omega.maxCoeff()) << "the wire's share must decide the rate";
    EXPECT_NEAR(check_step(s.modes, pantographs).max_rate, expected, 1e-12 * expected) << M;
  }
}

TEST(Simulate, UnstableStepIsRefusedWithAWorkingSuggestion) {
  const Line s = baseline();
  const StepCheck check = check_step(s.modes, make_pantographs({thesis_prototype_1()}));
  EXPECT_GT(check.max_rate, std::sqrt((82.3e3 + 9.58e3) / 13.1));
  RunConfig run = thesis_run(200);
  run.time_step = 0.05;
  try {
    simulate(s.line, {thesis_prototype_1()}, run);
    FAIL() << "an unstable step was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "run.time_step_s");
    const std::string what = e.what();
    const auto at = what.find("time_step_s = ", what.find("use for example"));
    ASSERT_NE(at, std::string::npos) << what;
    run.time_step = std::stod(what.substr(at + 14));
    EXPECT_LE(run.time_step, check.max_stable_step);
    EXPECT_NO_THROW(simulate(s.line, {thesis_prototype_1()}, run));
  }
}

TEST(Simulate, RunInputsAreChecked) {
  const Line s = baseline();
  RunConfig run = thesis_run(0.0);
  EXPECT_EQ(run_error_key(s, run), "run.speed_kmh");
  run = thesis_run(200);
  run.start_position = -1.0;
  EXPECT_EQ(run_error_key(s, run), "run.start_m");
  run = thesis_run(200);
  run.end_position = 300.0;
  EXPECT_EQ(run_error_key(s, run), "run.end_m");
  run = thesis_run(200);
  run.window.x_min = 250.0;
  EXPECT_EQ(run_error_key(s, run), "run.window.x_min_m");
  run = thesis_run(200);
  run.window.x_max = 10.0;
  run.window.t_max = 1.0;
  EXPECT_EQ(run_error_key(s, run), "run.window");
  run = thesis_run(200);
  run.window.t_max = 10.0;
  EXPECT_EQ(run_error_key(s, run), "run.window.t_max_s");
  run = thesis_run(200);
  run.output_interval = 1.5e-3;
  EXPECT_EQ(run_error_key(s, run), "run.output_interval_s");
  run = thesis_run(200);
  run.snapshot_times = {5.0};
  EXPECT_EQ(run_error_key(s, run), "run.snapshot_times_s[0]");
  run = thesis_run(200);
  run.time_step = -1e-3;
  EXPECT_EQ(run_error_key(s, run), "run.time_step_s");
  EXPECT_EQ(run_error_key(s, thesis_run(200)), "");
}

TEST(Simulate, NonFiniteStateStopsWithAClearError) {
  // A pantograph that breaks after 0.5 s: the run must stop, not write NaN.
  class Broken final : public Pantograph {
   public:
    int num_states() const override { return 1; }
    int num_bodies() const override { return 1; }
    const std::string& body_name(int) const override { return name_; }
    double static_uplift() const override { return 90.0; }
    void initial_state(std::span<double> y) const override { y[0] = 0.0; }
    double contact_force(std::span<const double> y, int, double, double) const override {
      return y[0] > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 90.0;
    }
    void derivative(std::span<const double>, std::span<const double>, const PantographInput&,
                    std::span<double> dy) const override {
      dy[0] = 1.0;
    }
    double body_displacement(std::span<const double> y, int) const override { return y[0]; }
    double max_rate() const override { return 0.0; }
    double contact_stiffness() const override { return 0.0; }
    double head_mass() const override { return 1.0; }

   private:
    std::string name_ = "clock";
  };
  const Line s = baseline();
  std::vector<MovingPantograph> pantographs;
  pantographs.push_back({std::make_unique<Broken>(), "broken", 0.0});
  try {
    simulate(s.line, std::move(pantographs), thesis_run(200));
    FAIL() << "no error";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite at t = 0.5 s"), std::string::npos) << e.what();
  }
}

TEST(Simulate, SameInputsGiveBitIdenticalHistories) {
  const Line s = baseline();
  const auto a = simulate(s.line, make_pantographs({thesis_prototype_1()}), thesis_run(225));
  const auto b = simulate(s.line, make_pantographs({thesis_prototype_1()}), thesis_run(225));
  EXPECT_EQ(a.pantographs[0].contact_force, b.pantographs[0].contact_force);
  EXPECT_EQ(a.pantographs[0].body_displacement, b.pantographs[0].body_displacement);
}

}  // namespace
}  // namespace pantosim
