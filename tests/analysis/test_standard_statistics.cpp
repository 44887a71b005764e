// Standard (EN 50317-style) statistics on synthetic histories whose answers are known by
// construction.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "pantosim/analysis/standard_statistics.hpp"
#include "pantosim/error.hpp"
#include "support/errors.hpp"
#include "support/source_tree.hpp"

namespace pantosim {
namespace {

using test::kPi;

/// A history sampled every `dt` s at `speed` m/s from x = 0, force(t) at each sample.
PantographHistory history(const std::function<double(double)>& force, double duration,
                          double dt = 1e-3, double speed = 50.0) {
  PantographHistory h;
  h.static_uplift = 100.0;
  const int n = static_cast<int>(std::lround(duration / dt)) + 1;
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    const double f = force(t);
    h.time.push_back(t);
    h.position.push_back(speed * t);
    h.contact_force.push_back(f);
    h.wire_height.push_back(0.0);
    h.in_contact.push_back(f > 0.0 ? 1 : 0);
  }
  return h;
}

/// Supports of a line of 50 m spans, at 50, 100, ... (interior boundaries only), uplift zero.
struct Supports {
  std::vector<double> positions;
  std::vector<std::vector<double>> uplift;
};
Supports supports(int num_spans, const PantographHistory& h) {
  Supports s;
  for (int j = 1; j < num_spans; ++j) {
    s.positions.push_back(50.0 * j);
    s.uplift.emplace_back(h.time.size(), 0.0);
  }
  return s;
}

using test::key_of;

TEST(StandardStatistics, CentralSpansWindowSkipsEdgeSpans) {
  const std::vector<double> b = {0.0, 50.0, 100.0, 150.0, 200.0};
  const StatisticsWindow one = central_spans_window(b);
  EXPECT_EQ(one.x_min, 50.0);
  EXPECT_EQ(one.x_max, 150.0);
  EXPECT_TRUE(std::isnan(one.t_min) && std::isnan(one.t_max));
  const StatisticsWindow none = central_spans_window(b, 0);
  EXPECT_EQ(none.x_min, 0.0);
  EXPECT_EQ(none.x_max, 200.0);
  EXPECT_EQ(key_of([&] { central_spans_window(b, 2); }), "statistics.num_edge_spans");
  EXPECT_EQ(key_of([&] { central_spans_window(b, -1); }), "statistics.num_edge_spans");
  EXPECT_EQ(key_of([] {
              central_spans_window({0.0, 60.0, 120.0}, 1);
            }),
            "statistics.num_edge_spans");
  EXPECT_EQ(central_spans_window({0.0, 60.0, 120.0, 180.0}, 1).x_max, 120.0);
}

TEST(StandardStatistics, ConstantForce) {
  const PantographHistory h = history([](double) { return 110.0; }, 4.0);  // 0..200 m
  const Supports sup = supports(4, h);
  const StandardStatistics s = standard_statistics(h, sup.positions, sup.uplift);
  // Default window: the central spans, 50..150 m = 1..3 s.
  EXPECT_DOUBLE_EQ(s.window_start_position, 50.0);
  EXPECT_DOUBLE_EQ(s.window_end_position, 150.0);
  EXPECT_EQ(s.num_samples, 2001);
  EXPECT_NEAR(s.window_duration, 2.001, 1e-12);
  EXPECT_NEAR(s.sample_interval, 1e-3, 1e-15);
  EXPECT_NEAR(s.mean, 110.0, 1e-9);
  EXPECT_NEAR(s.std, 0.0, 1e-9);
  EXPECT_NEAR(s.statistical_max, 110.0, 1e-8);
  EXPECT_NEAR(s.statistical_min, 110.0, 1e-8);
  EXPECT_NEAR(s.max_filtered.value, 110.0, 1e-9);
  EXPECT_EQ(s.max_raw.value, 110.0);
  EXPECT_EQ(s.loss_of_contact_percent, 0.0);
  EXPECT_TRUE(s.separations.empty());
  EXPECT_EQ(s.nq_percent, 0.0);
  EXPECT_EQ(s.cutoff, 20.0);
  EXPECT_EQ(s.filter_order, 4);
  EXPECT_EQ(s.num_supports_in_window, 3);  // 50, 100, 150 m: bounds are inclusive
}

TEST(StandardStatistics, SlowOscillationPassesTheFilterFastOneDoesNot) {
  // 2 Hz, 20 N passes the 20 Hz filter; 100 Hz, 30 N does not. Window 1..3 s holds 4 whole
  // periods of 2 Hz (plus one sample).
  const auto force = [](double t) {
    return 100.0 + 20.0 * std::sin(2 * kPi * 2.0 * t) + 30.0 * std::sin(2 * kPi * 100.0 * t);
  };
  const PantographHistory h = history(force, 4.0);
  const Supports sup = supports(4, h);
  const StandardStatistics s = standard_statistics(h, sup.positions, sup.uplift);
  EXPECT_NEAR(s.mean, 100.0, 0.01);
  EXPECT_NEAR(s.std, 20.0 / std::sqrt(2.0), 0.02);
  EXPECT_NEAR(s.statistical_max, s.mean + 3 * s.std, 1e-12);
  EXPECT_NEAR(s.statistical_min, s.mean - 3 * s.std, 1e-12);
  EXPECT_NEAR(s.max_filtered.value, 120.0, 0.05);
  EXPECT_NEAR(s.min_filtered.value, 80.0, 0.05);
  // The filtered maximum is at a crest of the 2 Hz wave: t = 1.125, 1.625, ... s.
  EXPECT_NEAR(std::fmod(s.max_filtered.time - 0.125, 0.5), 0.0, 2e-3);
  EXPECT_NEAR(s.max_filtered.position, 50.0 * s.max_filtered.time, 1e-9);
  // Raw: both waves.
  EXPECT_NEAR(s.mean_raw, 100.0, 0.01);
  EXPECT_NEAR(s.std_raw, std::sqrt(20.0 * 20.0 / 2 + 30.0 * 30.0 / 2), 0.05);
  EXPECT_GT(s.max_raw.value, 145.0);
  EXPECT_LT(s.min_raw.value, 55.0);
}

TEST(StandardStatistics, WindowsByPositionAndTime) {
  const PantographHistory h = history([](double t) { return 100.0 + 10.0 * t; }, 4.0);
  const Supports sup = supports(4, h);
  StandardOptions by_x;
  by_x.window.x_min = 59.99;   // first sample 60 m, 1.2 s
  by_x.window.x_max = 110.01;  // last sample 110 m, 2.2 s
  const StandardStatistics sx = standard_statistics(h, sup.positions, sup.uplift, by_x);
  EXPECT_EQ(sx.num_samples, 1001);
  EXPECT_NEAR(sx.window_start_time, 1.2, 1e-12);
  EXPECT_NEAR(sx.window_end_time, 2.2, 1e-12);
  EXPECT_NEAR(sx.mean, 117.0, 1e-6);  // a ramp passes the zero-phase filter unchanged
  EXPECT_NEAR(sx.min_raw.value, 112.0, 1e-9);
  EXPECT_EQ(sx.num_supports_in_window, 1);  // 100 m
  StandardOptions by_t;
  by_t.window.t_min = 3.0;
  const StandardStatistics st = standard_statistics(h, sup.positions, sup.uplift, by_t);
  EXPECT_EQ(st.num_samples, 1001);
  EXPECT_NEAR(st.window_start_position, 150.0, 1e-9);
  EXPECT_EQ(st.num_supports_in_window, 1);  // 150 m, the pantograph's position at t = 3 s
  StandardOptions whole;
  whole.num_edge_spans = 0;
  EXPECT_EQ(standard_statistics(h, sup.positions, sup.uplift, whole).num_samples, 4001);
  StandardOptions too_many;
  too_many.num_edge_spans = 2;
  EXPECT_EQ(key_of([&] { standard_statistics(h, sup.positions, sup.uplift, too_many); }),
            "statistics.num_edge_spans");
  StandardOptions empty;
  empty.window.x_min = 500.0;
  EXPECT_EQ(key_of([&] { standard_statistics(h, sup.positions, sup.uplift, empty); }),
            "run.window");
}

TEST(StandardStatistics, UpliftAtSupportsInsideTheWindowOnly) {
  const PantographHistory h = history([](double) { return 100.0; }, 4.0);
  Supports sup = supports(4, h);  // 50, 100, 150 m
  sup.uplift[0][500] = 0.200;     // outside the window below: ignored
  sup.uplift[1][2000] = 0.050;    // 100 m, at t = 2 s
  sup.uplift[2][2900] = 0.070;    // 150 m, at t = 2.9 s
  sup.uplift[2][3500] = 0.065;
  StandardOptions o;
  o.window.x_min = 60.0;
  o.window.x_max = 160.0;
  const StandardStatistics s = standard_statistics(h, sup.positions, sup.uplift, o);
  EXPECT_EQ(s.num_supports_in_window, 2);
  EXPECT_DOUBLE_EQ(s.max_support_uplift, 0.070);
  EXPECT_DOUBLE_EQ(s.max_support_uplift_position, 150.0);
  EXPECT_NEAR(s.max_support_uplift_time, 2.9, 1e-12);
  // Through the SimulationResult overload: the same.
  SimulationResult r;
  r.support_positions = sup.positions;
  r.support_uplift = sup.uplift;
  EXPECT_DOUBLE_EQ(standard_statistics(h, r, o).max_support_uplift, 0.070);
  // No support in the window: NaN.
  o.window.x_min = 110.0;
  o.window.x_max = 140.0;
  const StandardStatistics none = standard_statistics(h, sup.positions, sup.uplift, o);
  EXPECT_EQ(none.num_supports_in_window, 0);
  EXPECT_TRUE(std::isnan(none.max_support_uplift));
}

TEST(StandardStatistics, SeparationsArcsAndNq) {
  // Samples at 1 ms; contact lost over [1.500, 1.503) 3 ms, [2.000, 2.006) 6 ms and
  // [2.500, 2.505) 5 ms (exactly the arc threshold).
  const auto lost = [](double t) {
    const auto in = [t](double a, double b) { return t >= a - 1e-9 && t < b - 1e-9; };
    return in(1.500, 1.503) || in(2.000, 2.006) || in(2.500, 2.505);
  };
  const PantographHistory h = history([&](double t) { return lost(t) ? 0.0 : 100.0; }, 4.0);
  const Supports sup = supports(4, h);
  const StandardStatistics s = standard_statistics(h, sup.positions, sup.uplift);
  ASSERT_EQ(s.separations.size(), 3u);
  EXPECT_NEAR(s.separations[0].start_time, 1.5, 1e-12);
  EXPECT_NEAR(s.separations[0].start_position, 75.0, 1e-9);
  EXPECT_NEAR(s.separations[0].duration, 3e-3, 1e-12);
  EXPECT_FALSE(s.separations[0].arcing);
  EXPECT_NEAR(s.separations[1].duration, 6e-3, 1e-12);
  EXPECT_TRUE(s.separations[1].arcing);
  EXPECT_NEAR(s.separations[2].duration, 5e-3, 1e-12);
  EXPECT_TRUE(s.separations[2].arcing);
  EXPECT_EQ(s.num_arcs, 2);
  EXPECT_NEAR(s.arcing_time, 11e-3, 1e-12);
  // 14 of the window's 2001 samples without contact; NQ counts the arcs' 11 ms of 2.001 s.
  EXPECT_NEAR(s.loss_of_contact_percent, 100.0 * 14 / 2001, 1e-9);
  EXPECT_NEAR(s.nq_percent, 100.0 * 11e-3 / 2.001, 1e-9);
  EXPECT_EQ(s.min_raw.value, 0.0);
  // The filtered force dips at the separations but they are short: Fm stays near 100 N less
  // the lost impulse.
  EXPECT_NEAR(s.mean, 100.0 * (1.0 - 14.0 / 2001), 0.05);
  // A longer threshold leaves one arc.
  StandardOptions o;
  o.arc_threshold = 6e-3;
  const StandardStatistics six = standard_statistics(h, sup.positions, sup.uplift, o);
  EXPECT_EQ(six.num_arcs, 1);
  EXPECT_NEAR(six.nq_percent, 100.0 * 6e-3 / 2.001, 1e-9);
}

TEST(StandardStatistics, SeparationAcrossTheWindowEdge) {
  // Contact lost from 0.995 s to 1.004 s (9 samples); the window starts at t = 1 s.
  const PantographHistory h =
      history([](double t) { return t > 0.9945 && t < 1.0035 ? 0.0 : 100.0; }, 2.0);
  const Supports sup = supports(4, h);
  StandardOptions o;
  o.window.t_min = 1.0;
  const StandardStatistics s = standard_statistics(h, sup.positions, sup.uplift, o);
  ASSERT_EQ(s.separations.size(), 1u);
  EXPECT_NEAR(s.separations[0].start_time, 0.995, 1e-12);  // its true start
  EXPECT_NEAR(s.separations[0].duration, 9e-3, 1e-12);     // judged whole: an arc
  EXPECT_NEAR(s.separations[0].duration_in_window, 4e-3, 1e-12);
  EXPECT_TRUE(s.separations[0].arcing);
  EXPECT_NEAR(s.nq_percent, 100.0 * 4e-3 / s.window_duration, 1e-9);
  EXPECT_NEAR(s.loss_of_contact_percent, s.nq_percent, 1e-9);
}

TEST(StandardStatistics, SamplingRequirementNamesTheOutputInterval) {
  const auto run = [](double dt) {
    const PantographHistory h = history([](double) { return 100.0; }, 10.0, dt);
    const Supports sup = supports(4, h);
    standard_statistics(h, sup.positions, sup.uplift);
  };
  EXPECT_EQ(key_of([&] { run(0.02); }), "no error");  // 50 Hz = 2.5 x 20 Hz exactly
  EXPECT_EQ(key_of([&] { run(0.021); }), "run.output_interval_s");
  EXPECT_EQ(key_of([&] { run(0.025); }), "run.output_interval_s");  // at Nyquist: still this key
  StandardOptions o;
  o.filter.cutoff_hz = 0.0;
  EXPECT_EQ(key_of([&] { check_standard_options(1e-3, o); }), "filter.cutoff_hz");
  o.filter.cutoff_hz = 20.0;
  o.filter.order = 0;
  EXPECT_EQ(key_of([&] { check_standard_options(1e-3, o); }), "filter.order");
  o.filter.order = 4;
  o.arc_threshold = -1.0;
  EXPECT_EQ(key_of([&] { check_standard_options(1e-3, o); }), "statistics.arc_threshold_s");
  o.arc_threshold = 5e-3;
  EXPECT_EQ(key_of([&] { check_standard_options(1e-3, o); }), "no error");
  o.filter.cutoff_hz = 10.0;  // 10 Hz needs a sample every 40 ms
  EXPECT_EQ(key_of([&] { check_standard_options(0.04, o); }), "no error");
}

TEST(StandardStatistics, BadHistories) {
  PantographHistory h = history([](double) { return 100.0; }, 1.0);
  const Supports sup = supports(4, h);
  h.time[300] += 2e-4;  // not uniform
  EXPECT_EQ(key_of([&] { standard_statistics(h, sup.positions, sup.uplift); }), "history.time");
  PantographHistory one = history([](double) { return 100.0; }, 0.0);
  EXPECT_EQ(key_of([&] { standard_statistics(one, std::vector<double>{}, {}); }), "history.time");
  const PantographHistory ok = history([](double) { return 100.0; }, 1.0);
  EXPECT_EQ(key_of([&] { standard_statistics(ok, sup.positions, {}); }), "history.support_uplift");
}

}  // namespace
}  // namespace pantosim
