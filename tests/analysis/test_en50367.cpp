// The EN 50367-style verdict: the AC target, each criterion at and across its limit, the
// overall verdict, and the whole chain from a synthetic history.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "pantosim/analysis/en50367.hpp"
#include "pantosim/error.hpp"
#include "support/errors.hpp"

namespace pantosim {
namespace {

using test::key_of;

constexpr double k200 = 200.0 / 3.6;  // m/s

/// Statistics that pass every criterion at 200 km/h (target 108.8 N).
StandardStatistics passing() {
  StandardStatistics s;
  s.mean = 108.8;
  s.std = 20.0;
  s.statistical_max = s.mean + 3 * s.std;
  s.statistical_min = s.mean - 3 * s.std;
  s.nq_percent = 0.0;
  s.arc_threshold = 5e-3;
  return s;
}

const Criterion& criterion(const Verdict& v, const std::string& id) {
  for (const Criterion& c : v.criteria) {
    if (c.id == id) return c;
  }
  throw std::runtime_error("no criterion " + id);
}

TEST(En50367, AcTargetMeanForce) {
  // docs/sources.md#en-50367: 108.8 N at 200 km/h, 169.3 N at 320 km/h.
  EXPECT_NEAR(en50367_ac_target_mean_force(k200), 108.8, 1e-9);
  EXPECT_NEAR(en50367_ac_target_mean_force(320.0 / 3.6), 169.328, 1e-9);
  EXPECT_NEAR(en50367_ac_target_mean_force(0.0), 70.0, 1e-12);
}

TEST(En50367, EveryCriterionPassesWithinItsLimits) {
  const Verdict v = assess_en50367(passing(), k200);
  EXPECT_TRUE(v.pass);
  ASSERT_EQ(v.criteria.size(), 4u);
  EXPECT_EQ(v.criteria[0].id, "mean_force");
  EXPECT_EQ(v.criteria[1].id, "std");
  EXPECT_EQ(v.criteria[2].id, "statistical_min");
  EXPECT_EQ(v.criteria[3].id, "nq");
  for (const Criterion& c : v.criteria) {
    EXPECT_TRUE(c.pass) << c.id;
    EXPECT_FALSE(c.rule.empty());
    EXPECT_FALSE(c.grade.empty());
    // None of the limits has two independent public sources: all are reconstructions.
    EXPECT_TRUE(c.reconstruction()) << c.id;
  }
  EXPECT_NEAR(v.target_mean_force, 108.8, 1e-9);
  EXPECT_NEAR(v.mean_force_deviation, 0.0, 1e-12);
  const Criterion& m = criterion(v, "mean_force");
  EXPECT_NEAR(m.lower, 0.9 * 108.8, 1e-9);
  EXPECT_NEAR(m.upper, 1.1 * 108.8, 1e-9);
  EXPECT_EQ(m.grade, "?");
  EXPECT_EQ(criterion(v, "std").grade, "L");
  EXPECT_EQ(criterion(v, "statistical_min").grade, "?");
  EXPECT_EQ(criterion(v, "nq").grade, "L");
}

TEST(En50367, MeanForceBand) {
  StandardStatistics s = passing();
  s.mean = 125.0;  // +14.9 %
  s.std = 20.0;
  s.statistical_min = s.mean - 60.0;
  Verdict v = assess_en50367(s, k200);
  EXPECT_FALSE(criterion(v, "mean_force").pass);
  EXPECT_TRUE(criterion(v, "std").pass);
  EXPECT_FALSE(v.pass);
  EXPECT_NEAR(v.mean_force_deviation, 125.0 / 108.8 - 1.0, 1e-12);
  AssessOptions wide;
  wide.mean_force_tolerance = 0.2;
  EXPECT_TRUE(assess_en50367(s, k200, wide).pass);
  s.mean = 0.89 * 108.8;  // too low
  s.statistical_min = s.mean - 60.0;
  EXPECT_FALSE(criterion(assess_en50367(s, k200), "mean_force").pass);
}

TEST(En50367, StandardDeviationAtAndAbove03Fm) {
  StandardStatistics s = passing();
  s.std = 0.3 * s.mean;  // at the limit: passes (<=)
  s.statistical_min = s.mean - 3 * s.std;
  EXPECT_TRUE(criterion(assess_en50367(s, k200), "std").pass);
  s.std = 0.31 * s.mean;
  s.statistical_min = s.mean - 3 * s.std;
  const Verdict v = assess_en50367(s, k200);
  EXPECT_FALSE(criterion(v, "std").pass);
  EXPECT_NEAR(criterion(v, "std").upper, 0.3 * s.mean, 1e-12);
  EXPECT_FALSE(v.pass);
}

TEST(En50367, StatisticalMinimumMustBePositive) {
  StandardStatistics s = passing();
  s.statistical_min = 0.0;  // not > 0
  EXPECT_FALSE(criterion(assess_en50367(s, k200), "statistical_min").pass);
  s.statistical_min = 1e-6;
  EXPECT_TRUE(criterion(assess_en50367(s, k200), "statistical_min").pass);
  s.statistical_min = -5.0;
  EXPECT_FALSE(assess_en50367(s, k200).pass);
}

TEST(En50367, PercentageOfArcing) {
  StandardStatistics s = passing();
  s.nq_percent = 0.2;
  EXPECT_TRUE(criterion(assess_en50367(s, k200), "nq").pass);
  s.nq_percent = 0.21;
  const Verdict v = assess_en50367(s, k200);
  EXPECT_FALSE(criterion(v, "nq").pass);
  EXPECT_EQ(criterion(v, "nq").unit, "%");
  EXPECT_FALSE(v.pass);
  AssessOptions loose;
  loose.max_nq_percent = 1.0;
  EXPECT_TRUE(assess_en50367(s, k200, loose).pass);
}

TEST(En50367, BadInputsNameTheKey) {
  const StandardStatistics s = passing();
  EXPECT_EQ(key_of([&] { assess_en50367(s, 0.0); }), "assess.speed_m_s");
  EXPECT_EQ(key_of([&] { assess_en50367(s, std::nan("")); }), "assess.speed_m_s");
  AssessOptions o;
  o.mean_force_tolerance = -0.1;
  EXPECT_EQ(key_of([&] { assess_en50367(s, k200, o); }), "assess.mean_force_tolerance");
  o = {};
  o.max_std_ratio = 0.0;
  EXPECT_EQ(key_of([&] { assess_en50367(s, k200, o); }), "assess.max_std_ratio");
  o = {};
  o.max_nq_percent = -1.0;
  EXPECT_EQ(key_of([&] { assess_en50367(s, k200, o); }), "assess.max_nq_percent");
}

TEST(En50367, FromAHistory) {
  // 1 ms samples at 200 km/h over 4 spans of 50 m; force 110 + 15 sin(2 pi 3 t) N with one
  // 8 ms separation in the central spans: sigma = 10.6 N passes, NQ = 8 ms / 1.8 s = 0.44 %
  // fails.
  const double speed = k200;
  PantographHistory h;
  const int n = static_cast<int>(std::lround(200.0 / speed / 1e-3)) + 1;
  for (int k = 0; k < n; ++k) {
    const double t = 1e-3 * k;
    const bool lost = k >= 1700 && k < 1708;
    const double f = lost ? 0.0 : 110.0 + 15.0 * std::sin(2 * std::numbers::pi * 3.0 * t);
    h.time.push_back(t);
    h.position.push_back(speed * t);
    h.contact_force.push_back(f);
    h.wire_height.push_back(0.0);
    h.in_contact.push_back(f > 0.0 ? 1 : 0);
  }
  const std::vector<double> supports = {50.0, 100.0, 150.0};
  const std::vector<std::vector<double>> uplift(3, std::vector<double>(h.time.size(), 0.0));
  const StandardStatistics s = standard_statistics(h, supports, uplift);
  ASSERT_EQ(s.num_arcs, 1);
  const Verdict v = assess_en50367(s, speed);
  EXPECT_TRUE(criterion(v, "mean_force").pass) << s.mean;
  EXPECT_TRUE(criterion(v, "std").pass) << s.std;
  EXPECT_TRUE(criterion(v, "statistical_min").pass) << s.statistical_min;
  EXPECT_FALSE(criterion(v, "nq").pass);
  EXPECT_NEAR(criterion(v, "nq").value, 100.0 * 8e-3 / s.window_duration, 1e-9);
  EXPECT_FALSE(v.pass);
}

}  // namespace
}  // namespace pantosim
