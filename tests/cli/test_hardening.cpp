/// \file
/// Hardening of the command line (docs/robustness.md): randomly corrupted cases exit 2 naming
/// the key and write nothing; the same case gives bit-identical files twice; a sweep's files do
/// not depend on -j; a too-large step exits 2 with a step that works; a diverging run exits 3.

#include <random>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "../property/corrupted_case.hpp"
#include "cli_process.hpp"
#include "support/source_tree.hpp"

namespace {

using namespace pantosim::test;

class Hardening : public CliFixture {};

TEST_F(Hardening, CorruptedCasesExitTwoNamingTheKeyAndWriteNothing) {
  constexpr unsigned kSeed = 9001;
  for (int trial = 0; trial < 16; ++trial) {
    const unsigned seed = kSeed + static_cast<unsigned>(trial);
    std::mt19937 rng(seed);
    const CorruptedCase bad = corrupt_case(rng);
    write("bad.toml", bad.text);
    for (const char* command : {"run bad.toml --out out", "check bad.toml",
                                "sweep bad.toml --vary pantographs[0].offset_m=0,1 --out out"}) {
      const CliOutput o = pantosim(command);
      const std::string note = fmt::format("seed {} ({}), {}:\n{}", seed, bad.what, command, o.err);
      EXPECT_EQ(o.exit_code, 2) << note;
      EXPECT_EQ(o.err.rfind("pantosim: error: ", 0), 0u) << note;
      EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << note;
      EXPECT_NE(o.err.find(bad.key), std::string::npos) << note;
      EXPECT_FALSE(fs::exists(work_ / "out")) << note;
    }
  }
}

TEST_F(Hardening, TheSameRunTwiceGivesBitIdenticalFiles) {
  ASSERT_EQ(pantosim("run " + shell_quote(kProto1) + " --out a --quiet").exit_code, 0);
  ASSERT_EQ(pantosim("run " + shell_quote(kProto1) + " --out b --quiet").exit_code, 0);
  const auto a = tree_contents(work_ / "a");
  EXPECT_EQ(a.size(), 6u);
  EXPECT_EQ(a, tree_contents(work_ / "b"));
  // And the JSON on stdout.
  EXPECT_EQ(pantosim("run " + shell_quote(kProto1) + " --json").out,
            pantosim("run " + shell_quote(kProto1) + " --json").out);
}

TEST_F(Hardening, SweepFilesDoNotDependOnTheThreadCount) {
  const std::string args = "sweep " + shell_quote(kProto1) +
                           " --vary run.speed_kmh=150:250:25 --vary pantographs[0].offset_m=0,1"
                           " --quiet --out ";
  ASSERT_EQ(pantosim(args + "one -j1").exit_code, 0);
  ASSERT_EQ(pantosim(args + "two -j2").exit_code, 0);
  const auto one = tree_contents(work_ / "one");
  EXPECT_EQ(one.count("sweep.csv"), 1u);
  EXPECT_EQ(one.count("sweep.json"), 1u);
  EXPECT_EQ(one.size(), 2u + 10u);  // and one file per point in points/
  EXPECT_EQ(one, tree_contents(work_ / "two"));
}

TEST_F(Hardening, TooLargeAStepExitsTwoWithAStepThatWorks) {
  const CliOutput o =
      pantosim("run " + shell_quote(kProto1) + " --set run.time_step_s=0.05 --out out");
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_NE(o.err.find("run.time_step_s"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(work_ / "out"));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(o.err, m, std::regex("use for example time_step_s = ([0-9.e+-]+)")))
      << o.err;
  const CliOutput fixed =
      pantosim("run " + shell_quote(kProto1) + " --quiet --set run.time_step_s=" + m[1].str());
  EXPECT_EQ(fixed.exit_code, 0) << m[1].str() << "\n" << fixed.err;
}

// Exit code 3 needs inputs that pass every check and still diverge. The step check bounds
// every rate of the coupled system (wire modes, stages, stops, dampers, contact strip), so no
// physically plausible case is known to; an absurd but finite static uplift (1e308 N) does,
// by overflowing the contact force, and exercises the path.
TEST_F(Hardening, ADivergingRunExitsThreeAndWritesNothing) {
  const CliOutput o = pantosim("run " + shell_quote(kProto1) +
                               " --set pantographs[0].static_uplift_n=1.7e308 --out out");
  EXPECT_EQ(o.exit_code, 3) << o.err;
  EXPECT_EQ(o.err.rfind("pantosim: error: ", 0), 0u) << o.err;
  EXPECT_NE(o.err.find("non-finite"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(work_ / "out"));
}

TEST_F(Hardening, ResumeNeedsOut) {
  const CliOutput o = pantosim("sweep --vary run.speed_kmh=150,200 --resume");
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_NE(o.err.find("--resume"), std::string::npos) << o.err;
}

}  // namespace
