// compare_results(): result folders side by side, their differences, and the tolerance that
// makes the comparison a regression check. The folders are written here from known numbers, so
// every difference and every verdict below follows from the definition
// |b - a| <= max(relative x |a|, absolute).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "pantosim/error.hpp"
#include "pantosim/report/compare.hpp"
#include "pantosim/version.hpp"

namespace pantosim {
namespace {

namespace fs = std::filesystem;
using ordered_json = nlohmann::ordered_json;

class Compare : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ =
        fs::temp_directory_path() / fmt::format("pantosim-compare-{}-{}", ::getpid(), info->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  /// A run folder whose pantographs have these max_n (and fixed other statistics).
  fs::path run_folder(const std::string& name, const std::vector<double>& max_n,
                      double loss_fraction = 0.0) {
    const fs::path dir = root_ / name;
    fs::create_directories(dir);
    ordered_json pantographs = ordered_json::array();
    for (std::size_t i = 0; i < max_n.size(); ++i) {
      pantographs.push_back({{"name", fmt::format("p{}", i)},
                             {"contact",
                              {{"max_n", max_n[i]},
                               {"min_n", 20.0},
                               {"mean_n", 100.0},
                               {"std_n", 25.0},
                               {"percent_variation", 50.0},
                               {"loss_fraction", loss_fraction},
                               {"loss_events", ordered_json::array()},
                               {"static_uplift_n", 100.0}}}});
    }
    write(dir / "summary.json", ordered_json{{"case", "c.toml"},
                                             {"overrides", {"run.speed_kmh=200"}},
                                             {"pantosim_version", "9.9.9"},
                                             {"pantographs", pantographs}});
    return dir;
  }

  static void write(const fs::path& path, const ordered_json& j) {
    std::ofstream(path) << j.dump(2);
  }

  static const ComparedStatistic& statistic(const Comparison& c, std::size_t group,
                                            const std::string& name) {
    for (const ComparedStatistic& s : c.groups.at(group).statistics) {
      if (s.name == name) return s;
    }
    throw std::runtime_error("no statistic " + name);
  }

  fs::path root_;
};

TEST_F(Compare, DifferencesAreFromTheFirstFolder) {
  const Comparison c = compare_results(
      {run_folder("a", {150.0}), run_folder("b", {165.0}), run_folder("c", {120.0})});
  EXPECT_EQ(c.kind, "run");
  ASSERT_EQ(c.groups.size(), 1u);
  EXPECT_EQ(c.groups[0].name, "pantographs[0]");
  const ComparedStatistic& s = statistic(c, 0, "max_n");
  EXPECT_EQ(s.unit, "N");
  EXPECT_EQ(s.values, (std::vector<double>{150.0, 165.0, 120.0}));
  EXPECT_EQ(s.difference, (std::vector<double>{0.0, 15.0, -30.0}));
  EXPECT_DOUBLE_EQ(s.relative_difference[1], 0.1);
  EXPECT_DOUBLE_EQ(s.relative_difference[2], -0.2);
  // Equal values: no difference; both zero: relative difference 0.
  EXPECT_EQ(statistic(c, 0, "mean_n").difference[1], 0.0);
  EXPECT_EQ(statistic(c, 0, "loss_fraction").relative_difference[1], 0.0);
  EXPECT_EQ(statistic(c, 0, "num_loss_events").values[1], 0.0);
  // Without a tolerance nothing is checked and everything "passes".
  EXPECT_FALSE(c.checked);
  EXPECT_TRUE(c.passed);
  EXPECT_TRUE(std::isnan(s.allowed));
  ASSERT_EQ(c.folders.size(), 3u);
  EXPECT_EQ(c.folders[1].case_source, "c.toml");
  EXPECT_EQ(c.folders[1].overrides, (std::vector<std::string>{"run.speed_kmh=200"}));
  EXPECT_EQ(c.folders[1].pantosim_version, "9.9.9");
}

TEST_F(Compare, ToleranceIsTheLargerOfRelativeAndAbsolute) {
  const fs::path a = run_folder("a", {150.0});
  const fs::path b = run_folder("b", {165.0});  // +15 N = +10 %
  auto check = [&](const std::vector<std::string>& rel, const std::vector<std::string>& abs) {
    return compare_results({a, b}, parse_compare_tolerance(rel, abs));
  };
  // 10 % allowed on max_n: 15 <= 0.1 x 150 passes (the boundary is inside).
  EXPECT_TRUE(check({"max_n=0.1"}, {}).passed);
  // 9.9 % does not, and only max_n moved: one value outside.
  const Comparison tight = check({"max_n=0.099"}, {});
  EXPECT_FALSE(tight.passed);
  EXPECT_EQ(tight.num_exceeded, 1);
  EXPECT_FALSE(statistic(tight, 0, "max_n").within[1]);
  EXPECT_TRUE(statistic(tight, 0, "max_n").within[0]);
  EXPECT_DOUBLE_EQ(statistic(tight, 0, "max_n").allowed, 0.099 * 150.0);
  // An absolute allowance larger than the relative one wins.
  EXPECT_TRUE(check({"max_n=0.01"}, {"max_n=15"}).passed);
  EXPECT_FALSE(check({"max_n=0.01"}, {"max_n=14.9"}).passed);
  // The default relative tolerance covers every statistic without its own.
  EXPECT_TRUE(check({"0.1"}, {}).passed);
  EXPECT_FALSE(check({"0.05"}, {}).passed);
  // A statistic's own figure overrides the default, either way.
  EXPECT_FALSE(check({"0.5", "max_n=0.05"}, {}).passed);
}

TEST_F(Compare, ZeroReferenceNeedsAnAbsoluteTolerance) {
  const fs::path a = run_folder("a", {150.0}, 0.0);
  const fs::path b = run_folder("b", {150.0}, 0.002);
  EXPECT_FALSE(compare_results({a, b}, parse_compare_tolerance({"0.5"}, {})).passed);
  EXPECT_TRUE(
      compare_results({a, b}, parse_compare_tolerance({"0.5"}, {"loss_fraction=0.002"})).passed);
  EXPECT_TRUE(
      std::isnan(statistic(compare_results({a, b}), 0, "loss_fraction").relative_difference[1]));
}

TEST_F(Compare, AMissingPantographIsReportedAndFailsTheCheck) {
  const fs::path a = run_folder("a", {150.0, 140.0});
  const fs::path b = run_folder("b", {150.0});
  const Comparison unchecked = compare_results({a, b});
  ASSERT_EQ(unchecked.groups.size(), 2u);
  EXPECT_EQ(unchecked.groups[1].labels, (std::vector<std::string>{"p1", ""}));
  EXPECT_TRUE(std::isnan(statistic(unchecked, 1, "max_n").values[1]));
  const Comparison checked = compare_results({a, b}, parse_compare_tolerance({"1"}, {}));
  EXPECT_FALSE(checked.passed);
  // Every one of the 8 run statistics of pantographs[1] is missing in b.
  EXPECT_EQ(checked.num_exceeded, 8);
}

TEST_F(Compare, AssessmentStatisticsWhereEveryFolderHasThem) {
  const fs::path a = run_folder("a", {150.0});
  const fs::path b = run_folder("b", {150.0});
  auto assessment = [](double mean) {
    return ordered_json{{"pantographs",
                         {{{"name", "p0"},
                           {"statistics",
                            {{"mean_n", mean},
                             {"std_n", 20.0},
                             {"statistical_max_n", mean + 60.0},
                             {"statistical_min_n", mean - 60.0},
                             {"max_filtered", {{"value_n", 170.0}}},
                             {"min_filtered", {{"value_n", 40.0}}},
                             {"max_support_uplift_m", nullptr},
                             {"loss_of_contact_percent", 0.0},
                             {"nq_percent", 0.0}}}}}}};
  };
  write(a / "assessment.json", assessment(100.0));
  EXPECT_EQ(compare_results({a, b}).groups[0].statistics.size(), 8u);  // b has none: not compared
  write(b / "assessment.json", assessment(103.0));
  const Comparison c = compare_results({a, b});
  EXPECT_EQ(c.groups[0].statistics.size(), 17u);
  EXPECT_EQ(statistic(c, 0, "assess.mean_n").difference[1], 3.0);
  EXPECT_EQ(statistic(c, 0, "assess.max_filtered_n").values[0], 170.0);
  // Fm and Fm +- 3 sigma move by 3 N: 3 %, 1.9 % and 7.5 %; null (no support in the window)
  // in both: equal.
  const Comparison checked = compare_results(
      {a, b}, parse_compare_tolerance({"assess.mean_n=0.03", "assess.statistical_max_n=0.02",
                                       "assess.statistical_min_n=0.08"},
                                      {}));
  EXPECT_TRUE(checked.passed);
  EXPECT_TRUE(statistic(checked, 0, "assess.max_support_uplift_m").within[1]);
  EXPECT_FALSE(compare_results({a, b}, parse_compare_tolerance(
                                           {"assess.mean_n=0.03", "assess.statistical_max_n=0.02",
                                            "assess.statistical_min_n=0.07"},
                                           {}))
                   .passed);
}

TEST_F(Compare, SweepPointsAreMatchedByTheirValues) {
  auto sweep = [this](const std::string& name, const std::vector<std::pair<int, double>>& points) {
    const fs::path dir = root_ / name;
    fs::create_directories(dir);
    ordered_json rows = ordered_json::array();
    for (const auto& [speed, max] : points) {
      rows.push_back({{"run.speed_kmh", speed},
                      {"max_n", max},
                      {"min_n", 10.0},
                      {"mean_n", 90.0},
                      {"std_n", 20.0},
                      {"percent_variation", 40.0},
                      {"loss_of_contact", false},
                      {"loss_fraction", 0.0},
                      {"error", nullptr}});
    }
    write(dir / "sweep.json",
          ordered_json{{"case", "c.toml"},
                       {"vary", {{{"key", "run.speed_kmh"}, {"values", {150, 200}}}}},
                       {"points", rows}});
    return dir;
  };
  // The second sweep lists its points in another order: they are matched by value.
  const Comparison c = compare_results(
      {sweep("a", {{150, 120.0}, {200, 150.0}}), sweep("b", {{200, 151.5}, {150, 120.0}})},
      parse_compare_tolerance({"max_n=0.01"}, {}));
  EXPECT_EQ(c.kind, "sweep");
  ASSERT_EQ(c.groups.size(), 2u);
  EXPECT_EQ(c.groups[1].name, "run.speed_kmh=200");
  EXPECT_EQ(statistic(c, 1, "max_n").difference[1], 1.5);
  EXPECT_TRUE(c.passed);  // 1.5 <= 0.01 x 150
}

TEST_F(Compare, BadInputNamesTheFolderOrTheOption) {
  const fs::path a = run_folder("a", {150.0});
  const fs::path empty = root_ / "empty";
  fs::create_directories(empty);
  try {
    compare_results({a, empty});
    FAIL() << "an empty folder was compared";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "DIR");
    EXPECT_EQ(e.value(), empty.string());
    EXPECT_NE(std::string(e.what()).find("neither summary.json nor sweep.json"), std::string::npos);
  }
  EXPECT_THROW(compare_results({a}), InputError);
  const fs::path broken = root_ / "broken";
  fs::create_directories(broken);
  std::ofstream(broken / "summary.json") << "{\"case\": ";
  EXPECT_THROW(compare_results({a, broken}), InputError);
  for (const char* bad : {"-0.1", "x", "max_n=", "=0.1", "nan", "0.1%"}) {
    EXPECT_THROW(parse_compare_tolerance({bad}, {}), InputError) << bad;
  }
  try {
    compare_results({a, a}, parse_compare_tolerance({"maximum=0.1"}, {}));
    FAIL() << "an unknown statistic was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--tolerance");
    EXPECT_NE(std::string(e.what()).find("max_n, min_n"), std::string::npos) << e.what();
  }
}

TEST_F(Compare, JsonHoldsEverythingAndNullForMissing) {
  const Comparison c = compare_results({run_folder("a", {150.0, 1.0}), run_folder("b", {165.0})},
                                       parse_compare_tolerance({"0.2"}, {}));
  const ordered_json j = ordered_json::parse(comparison_json(c));
  EXPECT_EQ(j["pantosim_version"], version());
  EXPECT_EQ(j["kind"], "run");
  EXPECT_EQ(j["checked"], true);
  EXPECT_EQ(j["passed"], false);
  EXPECT_EQ(j["tolerance"]["relative"], 0.2);
  EXPECT_EQ(j["groups"][0]["statistics"][1]["name"], "max_n");
  EXPECT_EQ(j["groups"][0]["statistics"][1]["difference"][1], 15.0);
  EXPECT_TRUE(j["groups"][1]["statistics"][1]["values"][1].is_null());
  EXPECT_EQ(j["num_exceeded"], c.num_exceeded);
}

}  // namespace
}  // namespace pantosim
