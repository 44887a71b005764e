// parse_vary() grammar, the sweep's independence from the thread count, and its points on one
// thread each.

#include <gtest/gtest.h>

#include "pantosim/error.hpp"
#include "pantosim/study/run_case.hpp"
#include "pantosim/study/sweep.hpp"
#include "pantosim/task_team.hpp"

namespace pantosim {
namespace {

TEST(ParseVary, RangesIncludeStopWhenReachedAndNeverPassIt) {
  EXPECT_EQ(parse_vary("run.speed_kmh=150:250:25").values,
            (std::vector<std::string>{"150", "175", "200", "225", "250"}));
  EXPECT_EQ(parse_vary("run.speed_kmh=150:280:50").values,
            (std::vector<std::string>{"150", "200", "250"}));
  EXPECT_EQ(parse_vary("a=0.01:0.03:0.01").values,
            (std::vector<std::string>{"0.01", "0.02", "0.03"}));
  EXPECT_EQ(parse_vary("a=3:1:-1").values, (std::vector<std::string>{"3", "2", "1"}));
  EXPECT_EQ(parse_vary("run.speed_kmh=150:280:50").key, "run.speed_kmh");
}

TEST(ParseVary, ListsKeepBracketsAndQuotesWhole) {
  const Vary v = parse_vary("run.snapshot_times_s=[0.1, 0.2],[0.3]");
  EXPECT_EQ(v.values, (std::vector<std::string>{"[0.1, 0.2]", "[0.3]"}));
  EXPECT_EQ(parse_vary("catenary.name=\"a,b\",c").values.size(), 2u);
}

// Zipped keys step together as one axis where the first of them stands; the other keys grid.
TEST(SweepGrid, ZippedKeysStepTogetherAsOneAxis) {
  Vary speed = parse_vary("run.speed_kmh=150,200,250");
  speed.zip = true;
  Vary uplift = parse_vary("pantographs[0].static_uplift_n=80,90,100");
  uplift.zip = true;
  const Vary damping = parse_vary("catenary.modal.damping_ratio=0.01,0.02");
  const auto grid = sweep_grid({damping, speed, uplift});
  ASSERT_EQ(grid.size(), 6u);
  const auto at = [&](std::size_t i) {
    return grid[i][0].value + " " + grid[i][1].value + " " + grid[i][2].value;
  };
  EXPECT_EQ(at(0), "0.01 150 80");
  EXPECT_EQ(at(1), "0.01 200 90");
  EXPECT_EQ(at(2), "0.01 250 100");
  EXPECT_EQ(at(3), "0.02 150 80");
  // The zipped axis first: it turns slowest, the damping fastest.
  const auto first = sweep_grid({speed, uplift, damping});
  EXPECT_EQ(first[1][0].value + " " + first[1][2].value, "150 0.02");
  EXPECT_EQ(first[2][0].value + " " + first[2][1].value, "200 90");
  uplift.values.pop_back();
  try {
    sweep_grid({speed, uplift});
    FAIL() << "zipped keys of different lengths";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--zip");
    EXPECT_NE(std::string(e.what()).find("as many values as run.speed_kmh (3)"), std::string::npos)
        << e.what();
  }
}

TEST(ParseVary, MalformedTextNamesTheOption) {
  for (const char* bad :
       {"run.speed_kmh", "=1,2", "a=1:2", "a=1:2:0", "a=2:1:1", "a=x:2:1", "a="}) {
    try {
      parse_vary(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "--vary") << bad;
    }
  }
}

TEST(Sweep, ResultsDoNotDependOnTheThreadCount) {
  const CaseSource source{PANTOSIM_SOURCE_DIR "/cases/thesis/proto2-200.toml", {}};
  const std::vector<Vary> vary = {parse_vary("run.speed_kmh=150,250,200"),
                                  parse_vary("pantographs[0].stages[1].stiffness_n_m=0,7000")};
  const auto one = sweep(source, vary, 1);
  const auto two = sweep(source, vary, 2);
  ASSERT_EQ(one.size(), 6u);
  ASSERT_EQ(two.size(), 6u);
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].overrides[0].value, two[i].overrides[0].value);
    ASSERT_TRUE(one[i].error.empty()) << one[i].error;
    EXPECT_EQ(one[i].statistics[0].max, two[i].statistics[0].max);
    EXPECT_EQ(one[i].statistics[0].min, two[i].statistics[0].min);
    EXPECT_EQ(one[i].statistics[0].std, two[i].statistics[0].std);
  }
  // Grid order: the first Vary slowest.
  EXPECT_EQ(one[1].overrides[0].value, "150");
  EXPECT_EQ(one[1].overrides[1].value, "7000");
  EXPECT_EQ(one[2].overrides[0].value, "250");
}

// A case that asks for two threads: run alone it makes a team (where two CPUs are free to it),
// as a sweep's point it runs on one thread, with the same statistics bit for bit.
TEST(Sweep, PointsRunOnOneThreadEachWhateverTheCaseAsks) {
  const std::vector<Override> set = {{"run.end_m", "60"},
                                     {"run.window.x_min_m", "20"},
                                     {"run.window.x_max_m", "60"},
                                     {"run.threads", "2"}};
  const CaseSource source{PANTOSIM_SOURCE_DIR "/cases/standards/benchmark-2015-320.toml", set};
  const long before = TaskTeam::made();
  const CaseResult alone = run_case(load_case(source));
  const bool team = TaskTeam::available_cpus() >= 2;
  EXPECT_EQ(TaskTeam::made(), before + (team ? 1 : 0));
  for (int workers : {1, 2}) {
    const long now = TaskTeam::made();
    const auto points = sweep(source, {parse_vary("run.speed_kmh=320,300")}, workers);
    EXPECT_EQ(TaskTeam::made(), now) << workers << " workers";
    ASSERT_EQ(points.size(), 2u);
    ASSERT_TRUE(points[0].error.empty()) << points[0].error;
    EXPECT_EQ(points[0].statistics[0].mean, alone.statistics[0].mean);
    EXPECT_EQ(points[0].statistics[0].std, alone.statistics[0].std);
    EXPECT_EQ(points[0].statistics[0].max, alone.statistics[0].max);
  }
}

}  // namespace
}  // namespace pantosim
