// view_snapshot_overrides(): frames for the viewer's animation when a case asks for none, the
// case's own snapshots otherwise, and a run that is the same with or without them.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pantosim/error.hpp"
#include "pantosim/simulation/run_plan.hpp"
#include "pantosim/study/run_case.hpp"
#include "pantosim/study/view.hpp"
#include "support/source_tree.hpp"

namespace pantosim {
namespace {

using test::kCases;

std::vector<Override> with(std::vector<Override> a, const std::vector<Override>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The thesis run (228.6 m at 200 km/h, dt = 1 ms, 4115 steps) without its 0.1 s snapshots:
// 4.1148 s / 400 = 10.3 ms, rounded up to 11 steps; 229 points (one per metre) kept.
TEST(ViewSnapshots, ACaseWithoutSnapshotsGetsFramesOnWholeSteps) {
  const std::vector<Override> none = {{"run.snapshot_interval_s", "0"}};
  const Case c = read_case(kCases + "thesis/proto1-200.toml", none);
  const std::vector<Override> view = view_snapshot_overrides(c);
  ASSERT_EQ(view.size(), 1u);
  EXPECT_EQ(view[0].key, "run.snapshot_interval_s");
  const double interval = std::stod(view[0].value);
  EXPECT_NEAR(interval, 0.011, 1e-12);
  EXPECT_NEAR(interval / c.run.time_step, std::round(interval / c.run.time_step), 1e-9);

  const Case framed = read_case(kCases + "thesis/proto1-200.toml", with(none, view));
  const RunPlan plan = validate_run(build_catenary(framed.catenary), framed.run, 1);
  // Frames at 0, 11, 22, ... steps up to 4115: floor(4115 / 11) + 1 = 375, at most kViewFrames.
  EXPECT_EQ(plan.snapshot_steps.size(), 375u);
  EXPECT_LE(plan.snapshot_steps.size(), static_cast<std::size_t>(kViewFrames) + 1);
  EXPECT_EQ(plan.snapshot_steps[1], 11);
  EXPECT_EQ(plan.snapshot_positions.size(), 229u);
}

TEST(ViewSnapshots, TheCasesOwnSnapshotsAreKept) {
  const Case c = read_case(kCases + "thesis/proto1-200.toml");  // snapshots every 0.1 s
  EXPECT_TRUE(view_snapshot_overrides(c).empty());
  const Case times =
      read_case(kCases + "thesis/proto1-200.toml",
                {{"run.snapshot_interval_s", "0"}, {"run.snapshot_times_s", "[1.0]"}});
  EXPECT_TRUE(view_snapshot_overrides(times).empty());
}

// The 2 km example (1980 m, 320 km/h, dt = 0.5 ms): 22.275 s / 400 = 55.7 ms -> 112 steps; the
// line is sampled at 1001 points (every 1.98 m) instead of 1981.
TEST(ViewSnapshots, ALongLineIsSampledAtMostEvery1001Points) {
  const Case c = read_case(kCases + "examples/long-line-2km.toml");
  const std::vector<Override> view = view_snapshot_overrides(c);
  ASSERT_EQ(view.size(), 2u);
  EXPECT_NEAR(std::stod(view[0].value), 112 * 5.0e-4, 1e-12);
  EXPECT_EQ(view[1].key, "run.snapshot_points");
  EXPECT_EQ(view[1].value, "1001");
  // A case that names its own number of points keeps it.
  const Case points =
      read_case(kCases + "examples/long-line-2km.toml", {{"run.snapshot_points", "3000"}});
  ASSERT_EQ(view_snapshot_overrides(points).size(), 1u);
}

TEST(ViewSnapshots, AnInvalidRunIsAnInputError) {
  const Case c = read_case(kCases + "thesis/proto1-200.toml",
                           {{"run.snapshot_interval_s", "0"}, {"run.end_m", "1e6"}});
  EXPECT_THROW(view_snapshot_overrides(c), InputError);
}

// Snapshots sample the wires and nothing else: the histories are bit for bit those of the run
// without them, and the frames are where the overrides put them.
TEST(ViewSnapshots, FramesDoNotChangeTheRun) {
  const std::vector<Override> quick = {
      {"run.snapshot_interval_s", "0"}, {"run.end_m", "40"}, {"catenary.modal.num_modes", "5"}};
  const Case plain = read_case(kCases + "thesis/proto1-200.toml", quick);
  const Case framed =
      read_case(kCases + "thesis/proto1-200.toml", with(quick, view_snapshot_overrides(plain)));
  const CaseResult a = run_case(plain);
  const CaseResult b = run_case(framed);
  EXPECT_TRUE(a.simulation.snapshots.empty());
  EXPECT_GT(b.simulation.snapshots.size(), 300u);
  ASSERT_EQ(a.simulation.pantographs.size(), b.simulation.pantographs.size());
  EXPECT_EQ(a.simulation.pantographs[0].contact_force, b.simulation.pantographs[0].contact_force);
  EXPECT_EQ(a.simulation.pantographs[0].wire_height, b.simulation.pantographs[0].wire_height);
}

}  // namespace
}  // namespace pantosim
