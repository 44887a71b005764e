// The FE step on two threads (run.threads = 2, docs/fe-model.md "Threads"): the team runs
// every member once per call; the partitioned solver with its lanes in two groups solves and
// multiplies exactly as with one; and whole runs give the same results bit for bit with one
// thread or two, whole line, moving window and consistent mass, without allocating.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "pantosim/case/case.hpp"
#include "pantosim/catenary/fe_banded.hpp"
#include "pantosim/simulation/simulation.hpp"
#include "pantosim/task_team.hpp"
#include "support/allocation_counter.hpp"
#include "support/band_matrices.hpp"
#include "support/errors.hpp"
#include "support/source_tree.hpp"

namespace pantosim {
namespace {

TEST(FeThreads, TeamRunsEveryMemberOnceMemberZeroOnTheCaller) {
  const int cpus = TaskTeam::available_cpus();
  ASSERT_GE(cpus, 1);
  for (int size : {1, 2, 3}) {
    TaskTeam team(size);
    ASSERT_EQ(team.size(), size);
    // The set the caller had, not the one CPU the team may have bound it to (a run made while
    // another run's team lives must see the same CPUs).
    EXPECT_EQ(TaskTeam::available_cpus(), cpus) << size;
    const std::thread::id caller = std::this_thread::get_id();
    std::vector<long> counts(static_cast<size_t>(size), 0);
    std::atomic<int> on_caller{0};
    for (int call = 0; call < 2000; ++call) {
      const auto task = [&](int member) {
        ++counts[static_cast<size_t>(member)];  // each member its own entry
        if (member == 0 && std::this_thread::get_id() == caller) ++on_caller;
      };
      team.run(task);
    }
    for (int m = 0; m < size; ++m) EXPECT_EQ(counts[static_cast<size_t>(m)], 2000) << size;
    EXPECT_EQ(on_caller.load(), 2000) << size;
  }
}

TEST(FeThreads, TwoGroupsSolveAndMultiplyExactlyAsOne) {
  std::mt19937 generator(5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  TaskTeam team(2);
  for (const std::string& variant : available_simd_variants()) {
    for (int b : {1, 2, 3, 5, 8, 9, 11}) {
      for (int n : {60 * b + 40, 997, 3001}) {
        const BandedMatrix a = test::mass_dominated_band(n, b, generator);
        BandedPartitionedLdlt one;
        BandedPartitionedLdlt two;
        ASSERT_TRUE(one.factor(a, variant, 1));
        ASSERT_TRUE(two.factor(a, variant, 2));
        ASSERT_EQ(two.groups(), one.lanes() > 1 ? 2 : 1) << variant << " b " << b << " n " << n;
        ASSERT_EQ(two.storage_size(), one.storage_size());
        // The groups split the interiors into equal parts, the separators after them.
        const int size = two.storage_size();
        std::vector<int> seen(static_cast<size_t>(size), 0);
        for (int i = 0; i < n; ++i) ++seen[static_cast<size_t>(two.storage_index(i))];
        for (int k = 0; k < size; ++k) ASSERT_LE(seen[static_cast<size_t>(k)], 1);
        if (two.groups() == 2) {
          EXPECT_EQ(two.group_begin(1) - two.group_begin(0),
                    two.group_begin(2) - two.group_begin(1));
        }
        // The same solution, entry by entry, without a team and with one.
        std::vector<double> r(static_cast<size_t>(n));
        for (double& v : r) v = uniform(generator);
        std::vector<double> r1(static_cast<size_t>(size), 0.0);
        std::vector<double> r2(static_cast<size_t>(size), 0.0);
        for (int i = 0; i < n; ++i) {
          r1[static_cast<size_t>(one.storage_index(i))] = r[static_cast<size_t>(i)];
          r2[static_cast<size_t>(two.storage_index(i))] = r[static_cast<size_t>(i)];
        }
        std::vector<double> x1(static_cast<size_t>(size));
        std::vector<double> x2(static_cast<size_t>(size));
        std::vector<double> x3(static_cast<size_t>(size));
        one.solve_stored(r1.data(), x1.data());
        two.solve_stored(r2.data(), x2.data());
        int alongside_calls = 0;
        const auto count = [&alongside_calls] { ++alongside_calls; };
        const Alongside alongside = Alongside::of(count);
        two.solve_stored(r2.data(), x3.data(), &team, &alongside);
        EXPECT_EQ(alongside_calls, 1);
        for (int i = 0; i < n; ++i) {
          const double want = x1[static_cast<size_t>(one.storage_index(i))];
          ASSERT_EQ(x2[static_cast<size_t>(two.storage_index(i))], want)
              << variant << " b " << b << " n " << n << " row " << i;
          ASSERT_EQ(x3[static_cast<size_t>(two.storage_index(i))], want)
              << variant << " b " << b << " n " << n << " row " << i;
        }
        // The product in either layout, entry by entry, and with the groups shared by a team.
        const StoredBandedProduct p1(a, one);
        const StoredBandedProduct p2(a, two);
        std::vector<double> y1(static_cast<size_t>(size), 1.0);
        std::vector<double> y2(static_cast<size_t>(size), 1.0);
        std::vector<double> y3(static_cast<size_t>(size), 1.0);
        p1.multiply(r1.data(), y1.data());
        p2.multiply(r2.data(), y2.data());
        p2.multiply(r2.data(), y3.data(), &team);
        for (int i = 0; i < n; ++i) {
          const double want = y1[static_cast<size_t>(one.storage_index(i))];
          ASSERT_EQ(y2[static_cast<size_t>(two.storage_index(i))], want)
              << variant << " b " << b << " n " << n << " row " << i;
          ASSERT_EQ(y3[static_cast<size_t>(two.storage_index(i))], want)
              << variant << " b " << b << " n " << n << " row " << i;
        }
      }
    }
  }
}

// A case file as written, shortened, with run.threads set and the team used as `mode` says.
SimulationResult run_with_threads(const std::string& file, std::vector<Override> set, int threads,
                                  TeamChoice::Mode mode = TeamChoice::Mode::adaptive) {
  set.push_back({"run.threads", std::to_string(threads)});
  const Case c = read_case(test::kCases + file, set);
  const CatenaryLine line = build_line(c.catenary);
  const RunModel model = prepare_run(line, c.pantographs, c.run);
  RunData d = make_run_data(model);
  // No team where the process has one CPU to run on (the results are the same).
  const bool team = threads > 1 && TaskTeam::available_cpus() >= 2;
  EXPECT_EQ(d.team != nullptr, team) << file;
  d.team_choice = TeamChoice(mode);
  while (!run_done(model, d)) step(model, d);
  const long steps = d.statistics.steps;
  const long shared = d.statistics.team_steps;
  if (!team || mode == TeamChoice::Mode::never) {
    EXPECT_EQ(shared, 0) << file;
  }
  // Every step of a line split in two groups of lanes (the moving window's windows are).
  if (team && mode == TeamChoice::Mode::always) {
    EXPECT_EQ(shared, steps) << file;
  }
  if (team && mode == TeamChoice::Mode::alternate) {
    EXPECT_GE(shared, steps / 2) << file;
    EXPECT_LE(shared, (steps + 1) / 2) << file;
  }
  return std::move(d.result);
}

void expect_same_runs(const std::string& file, const std::vector<Override>& set,
                      TeamChoice::Mode mode) {
  const SimulationResult one = run_with_threads(file, set, 1);
  const SimulationResult two = run_with_threads(file, set, 2, mode);
  ASSERT_EQ(one.pantographs.size(), two.pantographs.size()) << file;
  for (size_t p = 0; p < one.pantographs.size(); ++p) {
    const PantographHistory& h1 = one.pantographs[p];
    const PantographHistory& h2 = two.pantographs[p];
    ASSERT_GT(h1.time.size(), 100u) << file;
    EXPECT_EQ(h1.time, h2.time) << file << " pantograph " << p;
    EXPECT_EQ(h1.contact_force, h2.contact_force) << file << " pantograph " << p;
    EXPECT_EQ(h1.wire_height, h2.wire_height) << file << " pantograph " << p;
    EXPECT_EQ(h1.body_displacement, h2.body_displacement) << file << " pantograph " << p;
  }
  EXPECT_EQ(one.support_uplift, two.support_uplift) << file;
  ASSERT_EQ(one.snapshots.size(), two.snapshots.size()) << file;
  for (size_t k = 0; k < one.snapshots.size(); ++k) {
    EXPECT_EQ(one.snapshots[k].wire_displacement, two.snapshots[k].wire_displacement)
        << file << " snapshot " << k;
  }
}

TEST(FeThreads, RunsGiveTheSameResultsBitForBitOnOneThreadOrTwo) {
  // The 2015 benchmark over its first spans (lumped and consistent mass), and the 2 km line
  // with its moving window far enough for two moves; two threads at every step, by turns (a
  // switch at every step, window moves included) and as the run chooses.
  using Mode = TeamChoice::Mode;
  const Override x_min{"run.window.x_min_m", "20"};
  for (Mode mode : {Mode::always, Mode::alternate, Mode::adaptive}) {
    SCOPED_TRACE(static_cast<int>(mode));
    expect_same_runs("standards/benchmark-2015-320.toml",
                     {{"run.end_m", "150"},
                      x_min,
                      {"run.window.x_max_m", "150"},
                      {"run.snapshot_interval_s", "0.2"}},
                     mode);
  }
  expect_same_runs("standards/benchmark-2015-320.toml",
                   {{"run.end_m", "120"},
                    x_min,
                    {"run.window.x_max_m", "120"},
                    {"catenary.fe.mass_matrix", "\"consistent\""}},
                   Mode::always);
  for (Mode mode : {Mode::always, Mode::alternate}) {
    SCOPED_TRACE(static_cast<int>(mode));
    expect_same_runs(
        "examples/long-line-2km.toml",
        {{"run.end_m", "480"}, {"run.window.x_min_m", "300"}, {"run.window.x_max_m", "480"}}, mode);
  }
}

// TeamChoice fed with made-up step times: each measurement takes kSettle untimed and kTimed
// timed steps with the team, then the same alone; the faster way holds for kBetween steps.
TEST(FeThreads, TeamChoiceTakesTheFasterWayAndMeasuresAgain) {
  TeamChoice choice;
  long step = 0;
  std::vector<bool> used;
  // Steps take `team` s with the team and `alone` s without; one timed step in each
  // measurement takes 100 times longer (a window move).
  const auto advance = [&](long steps, double team, double alone) {
    for (long k = 0; k < steps; ++k, ++step) {
      const bool with = choice.use_team();
      used.push_back(with);
      const double t = (with ? team : alone) * (step % 997 == 10 ? 100.0 : 1.0);
      choice.record(choice.timed() ? t : -1.0);
    }
  };
  constexpr long kMeasure = TeamChoice::kSettle + TeamChoice::kTimed;
  constexpr long kCycle = 2 * kMeasure + TeamChoice::kBetween;
  EXPECT_TRUE(std::isnan(choice.team_time()));
  advance(kMeasure, 20e-6, 27e-6);
  EXPECT_TRUE(std::isnan(choice.alone_time()));
  advance(kMeasure, 20e-6, 27e-6);
  EXPECT_EQ(choice.team_time(), 20e-6);  // the median, not the long step
  EXPECT_EQ(choice.alone_time(), 27e-6);
  for (long k = 0; k < kMeasure; ++k) {
    EXPECT_TRUE(used[static_cast<size_t>(k)]) << k;
  }
  for (long k = kMeasure; k < 2 * kMeasure; ++k) {
    EXPECT_FALSE(used[static_cast<size_t>(k)]) << k;
  }
  advance(TeamChoice::kBetween, 20e-6, 27e-6);
  for (long k = 2 * kMeasure; k < kCycle; ++k) {
    EXPECT_TRUE(used[static_cast<size_t>(k)]) << k;
  }
  // The team gets slow: the next measurement sees it, and the steps after go alone.
  advance(2 * kMeasure + TeamChoice::kBetween, 38e-6, 27e-6);
  EXPECT_EQ(choice.team_time(), 38e-6);
  for (long k = 2 * kMeasure; k < kCycle; ++k) {
    EXPECT_FALSE(used[static_cast<size_t>(kCycle + k)]) << k;
  }
  EXPECT_TRUE(choice.use_team());  // the next measurement starts with the team
  // The fixed modes.
  for (TeamChoice::Mode mode : {TeamChoice::Mode::always, TeamChoice::Mode::never}) {
    TeamChoice fixed(mode);
    for (int k = 0; k < 3000; ++k) {
      EXPECT_EQ(fixed.use_team(), mode == TeamChoice::Mode::always);
      EXPECT_FALSE(fixed.timed());
      fixed.record(1.0);
    }
  }
  TeamChoice turns(TeamChoice::Mode::alternate);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(turns.use_team(), k % 2 == 0);
    turns.record(1.0);
  }
}

TEST(FeThreads, SteppingOnTwoThreadsAllocatesNothing) {
  const Case c =
      read_case(test::kCases + "standards/benchmark-2015-320.toml", {{"run.end_m", "100"},
                                                                     {"run.window.x_min_m", "20"},
                                                                     {"run.window.x_max_m", "100"},
                                                                     {"run.threads", "2"}});
  const CatenaryLine line = build_line(c.catenary);
  const RunModel model = prepare_run(line, c.pantographs, c.run);
  ASSERT_EQ(std::get<FeDynamics>(model.dynamics).solver.full_factor().groups(), 2);
  RunData d = make_run_data(model);
  ASSERT_EQ(d.team != nullptr, TaskTeam::available_cpus() >= 2);
  d.team_choice = TeamChoice(TeamChoice::Mode::alternate);
  test::allocations::start();
  while (!run_done(model, d)) step(model, d);
  test::allocations::stop();
  EXPECT_EQ(test::allocations::count(), 0);
}

TEST(FeThreads, ThreadsOutsideTheirRangeAreAnInputError) {
  for (const char* bad : {"0", "-1", "300"}) {
    EXPECT_EQ(test::key_of([&] {
                const Case c = read_case(test::kCases + "standards/benchmark-2015-320.toml",
                                         {{"run.threads", bad}});
                const CatenaryLine line = build_line(c.catenary);
                prepare_run(line, c.pantographs, c.run);
              }),
              "run.threads")
        << bad;
  }
}

}  // namespace
}  // namespace pantosim
