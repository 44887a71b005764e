// Regression of the standards cases (cases/standards/): every run listed in
// cases/standards/reference.toml is run from its case file as `pantosim assess` runs it (the
// case's evaluation window, the default 20 Hz filter), and its key statistics are compared
// with the recorded values within the tolerance written in that file (1e-6 relative, with
// floors). The recorded values are pantosim's own (see the file's header), not published ones.

#include <gtest/gtest.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "pantosim/analysis/standard_statistics.hpp"
#include "pantosim/io/case.hpp"
#include "pantosim/study/run_case.hpp"

namespace pantosim {
namespace {

const std::string kDir = PANTOSIM_SOURCE_DIR "/cases/standards/";

struct Recorded {
  std::string case_file;
  int pantograph = 0;
  std::map<std::string, double> values;
};

const toml::table& reference_file() {
  static const toml::table t = toml::parse_file(kDir + "reference.toml");
  return t;
}

std::vector<Recorded> recorded_runs() {
  std::vector<Recorded> runs;
  const toml::array* list = reference_file()["run"].as_array();
  if (list == nullptr) return runs;
  for (const toml::node& n : *list) {
    const toml::table& t = *n.as_table();
    Recorded r;
    r.case_file = t["case"].value_or(std::string());
    r.pantograph = t["pantograph"].value_or(0);
    for (const auto& [key, value] : t) {
      if (const auto v = value.value<double>(); v && key.str() != "pantograph") r.values[std::string(key.str())] = *v;
    }
    runs.push_back(r);
  }
  return runs;
}

double computed(const StandardStatistics& s, const std::string& key) {
  if (key == "mean_n") return s.mean;
  if (key == "std_n") return s.std;
  if (key == "statistical_max_n") return s.statistical_max;
  if (key == "statistical_min_n") return s.statistical_min;
  if (key == "max_filtered_n") return s.max_filtered.value;
  if (key == "min_filtered_n") return s.min_filtered.value;
  if (key == "max_support_uplift_m") return s.max_support_uplift;
  if (key == "loss_of_contact_percent") return s.loss_of_contact_percent;
  ADD_FAILURE() << "unknown key " << key << " in reference.toml";
  return 0.0;
}

double floor_of(const std::string& key) {
  if (key == "max_support_uplift_m") return 1e-3;
  return 1.0;  // N, or %
}

TEST(StandardsRegression, KeyStatisticsAsRecorded) {
  const std::vector<Recorded> runs = recorded_runs();
  ASSERT_EQ(runs.size(), 6u) << "reference.toml lists every standards case (two pantographs in one)";
  const double relative = reference_file()["relative_tolerance"].value_or(0.0);
  ASSERT_GT(relative, 0.0);
  std::map<std::string, std::vector<StandardStatistics>> by_case;
  for (const Recorded& r : runs) {
    if (by_case.count(r.case_file) == 0) {
      const Case c = read_case(kDir + r.case_file);
      ASSERT_FALSE(std::isnan(c.run.window.x_min) && std::isnan(c.run.window.t_min))
          << r.case_file << " fixes its evaluation window";
      StandardOptions options;
      options.window = c.run.window;
      const CaseResult result = run_case(c);
      for (const PantographHistory& h : result.simulation.pantographs) {
        by_case[r.case_file].push_back(standard_statistics(h, result.simulation, options));
      }
    }
    const std::vector<StandardStatistics>& stats = by_case[r.case_file];
    ASSERT_LT(static_cast<size_t>(r.pantograph), stats.size()) << r.case_file;
    ASSERT_EQ(r.values.size(), 8u) << r.case_file;
    for (const auto& [key, value] : r.values) {
      const double got = computed(stats[static_cast<size_t>(r.pantograph)], key);
      EXPECT_NEAR(got, value, relative * std::max(std::abs(value), floor_of(key)))
          << r.case_file << " pantograph " << r.pantograph << " " << key;
    }
  }
}

}  // namespace
}  // namespace pantosim
