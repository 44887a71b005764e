#include "pantosim/analysis/en50367.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "pantosim/error.hpp"

namespace pantosim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void require_finite_nonnegative(const char* key, double value, bool positive) {
  if (!std::isfinite(value) || value < 0.0 || (positive && value == 0.0)) {
    throw InputError(key, format_value(value),
                     positive ? "a finite value > 0" : "a finite value >= 0");
  }
}

/// Whether `c.value` lies within its limits.
bool within(const Criterion& c) {
  if (std::isnan(c.value)) return false;
  if (!std::isnan(c.lower) && (c.strict_lower ? !(c.value > c.lower) : !(c.value >= c.lower))) {
    return false;
  }
  return std::isnan(c.upper) || c.value <= c.upper;
}

}  // namespace

double en50367_ac_target_mean_force(double speed_m_s) {
  const double v_kmh = 3.6 * speed_m_s;
  return 0.00097 * v_kmh * v_kmh + 70.0;
}

Verdict assess_en50367(const StandardStatistics& s, double speed_m_s, const AssessOptions& o) {
  require_finite_nonnegative("assess.speed_m_s", speed_m_s, true);
  require_finite_nonnegative("assess.mean_force_tolerance", o.mean_force_tolerance, false);
  require_finite_nonnegative("assess.max_std_ratio", o.max_std_ratio, true);
  require_finite_nonnegative("assess.max_nq_percent", o.max_nq_percent, false);

  Verdict v;
  v.speed = speed_m_s;
  v.target_mean_force = en50367_ac_target_mean_force(speed_m_s);
  v.mean_force_deviation = (s.mean - v.target_mean_force) / v.target_mean_force;
  const double percent_tolerance = 100.0 * o.mean_force_tolerance;

  // Designated initialisers construct the strings in place (assigning literals to default-
  // constructed strings trips a false -Wrestrict of GCC 12 at -O3).
  v.criteria.push_back(Criterion{
      .id = "mean_force",
      .name = "mean contact force Fm",
      .rule = fmt::format("within {:g} % of the AC target 0.00097 v^2 + 70 = {:.1f} N at {:.1f} "
                          "km/h (target M/H; band ?, reconstruction)",
                          percent_tolerance, v.target_mean_force, 3.6 * speed_m_s),
      .unit = "N",
      .value = s.mean,
      .lower = v.target_mean_force * (1.0 - o.mean_force_tolerance),
      .upper = v.target_mean_force * (1.0 + o.mean_force_tolerance),
      .strict_lower = false,
      .grade = "?",
      .pass = false,
  });
  v.criteria.push_back(Criterion{
      .id = "std",
      .name = "standard deviation sigma",
      .rule = fmt::format("sigma <= {:g} Fm", o.max_std_ratio),
      .unit = "N",
      .value = s.std,
      .lower = kNaN,
      .upper = o.max_std_ratio * s.mean,
      .strict_lower = false,
      .grade = "L",
      .pass = false,
  });
  v.criteria.push_back(Criterion{
      .id = "statistical_min",
      .name = "statistical minimum Fm - 3 sigma",
      .rule = "Fm - 3 sigma > 0 N",
      .unit = "N",
      .value = s.statistical_min,
      .lower = 0.0,
      .upper = kNaN,
      .strict_lower = true,
      .grade = "?",
      .pass = false,
  });
  v.criteria.push_back(Criterion{
      .id = "nq",
      .name = "percentage of arcing NQ",
      .rule = fmt::format("NQ <= {:g} % (arcs: separations of at least {:g} ms, threshold grade ?)",
                          o.max_nq_percent, 1e3 * s.arc_threshold),
      .unit = "%",
      .value = s.nq_percent,
      .lower = kNaN,
      .upper = o.max_nq_percent,
      .strict_lower = false,
      .grade = "L",
      .pass = false,
  });

  v.pass = true;
  for (Criterion& c : v.criteria) {
    c.pass = within(c);
    v.pass = v.pass && c.pass;
  }
  return v;
}

}  // namespace pantosim
