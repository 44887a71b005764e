/// \file
/// The command line's result files and comparisons, end to end: every JSON result records its
/// overrides and the pantosim version; --format writes the MATLAB and HDF5 files; assess --out
/// writes assessment.json; pantosim compare reports differences and, with a tolerance, exits 1
/// exactly when a statistic moves more than allowed. Exit codes and messages are checked to the
/// character.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_process.hpp"
#include "support/source_tree.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Output = pantosim::test::CliOutput;
using pantosim::test::read_text;
using pantosim::test::shell_quote;

using pantosim::test::kProto1;
using pantosim::test::kSourceDir;
/// A short Prototype #1 run (60 m of line, 5 modes), in milliseconds.
const std::string kQuick =
    " --set run.end_m=60 --set catenary.modal.num_modes=5 --set run.window.x_max_m=50";

class Outputs : public pantosim::test::CliFixture {
 protected:
  /// `pantosim run` of the quick case into `dir`, with `extra` arguments; must succeed.
  void run_into(const std::string& dir, const std::string& extra = "") const {
    const Output o =
        pantosim("run " + shell_quote(kProto1) + kQuick + " --out " + dir + " -q" + extra);
    ASSERT_EQ(o.exit_code, 0) << o.err;
  }
};

TEST_F(Outputs, JsonResultsRecordTheOverridesAndTheVersion) {
  const std::vector<std::string> expected = {"run.end_m=60", "catenary.modal.num_modes=5",
                                             "run.window.x_max_m=50"};
  for (const std::string& command :
       {std::string("run"), std::string("assess"), std::string("modes")}) {
    const Output o = pantosim(command + " " + shell_quote(kProto1) + kQuick + " --json");
    ASSERT_EQ(o.exit_code, 0) << command << ": " << o.err;
    const json j = json::parse(o.out);
    EXPECT_EQ(j.at("case"), kProto1) << command;
    EXPECT_EQ(j.at("overrides"), json(expected)) << command;
    EXPECT_EQ(j.at("pantosim_version"), PANTOSIM_VERSION_STRING) << command;
  }
  const Output sweep = pantosim("sweep " + shell_quote(kProto1) + kQuick +
                                " --vary run.speed_kmh=150,200 --json -q");
  ASSERT_EQ(sweep.exit_code, 0) << sweep.err;
  const json j = json::parse(sweep.out);
  EXPECT_EQ(j.at("overrides"), json(expected));
  EXPECT_EQ(j.at("pantosim_version"), PANTOSIM_VERSION_STRING);
  EXPECT_TRUE(j.at("points")[0].at("loss_fraction").is_number());
  // Without overrides the list is there and empty; summary.json equals run --json.
  run_into("plain");
  const json summary = json::parse(read_text(work_ / "plain" / "summary.json"));
  EXPECT_EQ(summary.at("overrides"), json(expected));
  const Output bare = pantosim("run " + shell_quote(kProto1) + " --json");
  EXPECT_EQ(json::parse(bare.out).at("overrides"), json::array());
}

TEST_F(Outputs, FormatChoosesTheResultFiles) {
  run_into("data", " --format mat,hdf5");
  EXPECT_TRUE(fs::is_regular_file(work_ / "data" / "results.mat"));
  EXPECT_TRUE(fs::is_regular_file(work_ / "data" / "results.h5"));
  EXPECT_TRUE(fs::is_regular_file(work_ / "data" / "summary.json"));
  EXPECT_FALSE(fs::exists(work_ / "data" / "history.csv"));
  // A MATLAB v7.3 file: the 128-byte MATLAB header over an HDF5 file (HDF5 signature at 512).
  const std::string mat = read_text(work_ / "data" / "results.mat");
  EXPECT_EQ(mat.rfind("MATLAB 7.3 MAT-file", 0), 0u);
  EXPECT_EQ(mat.substr(512, 4), "\x89HDF");
  run_into("both", " --format csv,mat");
  EXPECT_TRUE(fs::is_regular_file(work_ / "both" / "history.csv"));
  EXPECT_TRUE(fs::is_regular_file(work_ / "both" / "results.mat"));

  Output o = pantosim("run " + shell_quote(kProto1) + " --out x --format xls");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err,
            "pantosim: error: --format = xls: a comma-separated list of csv, mat, hdf5 (e.g. "
            "csv,mat)\n");
  EXPECT_FALSE(fs::exists(work_ / "x"));
  o = pantosim("run " + shell_quote(kProto1) + " --format mat");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, "pantosim: error: --format = mat: given with --out DIR (the files go there)\n");

  o = pantosim("sweep " + shell_quote(kProto1) + kQuick +
               " --vary run.speed_kmh=150,200 --out sw --format csv,mat -q");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(fs::is_regular_file(work_ / "sw" / "sweep.mat"));
  EXPECT_TRUE(fs::is_regular_file(work_ / "sw" / "sweep.csv"));
  EXPECT_TRUE(fs::is_regular_file(work_ / "sw" / "sweep.json"));
}

TEST_F(Outputs, AssessOutWritesTheRunAndItsAssessment) {
  const Output o = pantosim("assess " + shell_quote(kProto1) + kQuick + " --out a --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(read_text(work_ / "a" / "assessment.json"), o.out);
  for (const char* file : {"summary.json", "history.csv", "snapshots.csv", "case.toml"}) {
    EXPECT_TRUE(fs::is_regular_file(work_ / "a" / file)) << file;
  }
  // The run in the folder is the run `pantosim run` makes of the same case.
  run_into("r");
  EXPECT_EQ(read_text(work_ / "a" / "history.csv"), read_text(work_ / "r" / "history.csv"));
  EXPECT_EQ(read_text(work_ / "a" / "summary.json"), read_text(work_ / "r" / "summary.json"));
}

TEST_F(Outputs, CompareReportsDifferencesAndChecksTolerances) {
  run_into("a");
  run_into("same");
  run_into("b", " --set pantographs[0].static_uplift_n=95");

  // The same run twice: every difference zero, a zero tolerance passes.
  Output o = pantosim("compare a same --tolerance 0");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.err, "");
  EXPECT_NE(o.out.find("check: PASS, every statistic within the tolerance"), std::string::npos)
      << o.out;

  // Another uplift: F0 moves by 5/90 = 5.6 %, so a 1 % tolerance fails and 100 % passes.
  o = pantosim("compare a b --tolerance 0.01");
  EXPECT_EQ(o.exit_code, 1);
  const json report = json::parse(pantosim("compare a b --tolerance 0.01 --json").out);
  const int exceeded = report.at("num_exceeded").get<int>();
  EXPECT_GT(exceeded, 0);
  EXPECT_EQ(o.err, fmt::format("pantosim: compare: {} statistic value{} moved more than allowed\n",
                               exceeded, exceeded == 1 ? "" : "s"));
  EXPECT_NE(o.out.find("static_uplift_n"), std::string::npos);
  EXPECT_NE(o.out.find("FAIL (allowed 0.9)"), std::string::npos) << o.out;
  EXPECT_EQ(pantosim("compare a b --tolerance 1").exit_code, 0);
  // Without a tolerance the comparison only reports.
  o = pantosim("compare a b");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_EQ(o.out.find("check:"), std::string::npos);
  const json j = json::parse(pantosim("compare a b --json").out);
  EXPECT_EQ(j.at("checked"), false);
  const json& uplift = j.at("groups")[0].at("statistics")[0];
  EXPECT_EQ(uplift.at("name"), "static_uplift_n");
  EXPECT_EQ(uplift.at("values"), json({90.0, 95.0}));
  EXPECT_EQ(uplift.at("difference")[1], 5.0);
  EXPECT_EQ(j.at("folders")[1].at("overrides").back(), "pantographs[0].static_uplift_n=95");
}

TEST_F(Outputs, CompareRefusesBadInputWithExitTwo) {
  run_into("a");
  fs::create_directories(work_ / "empty");
  Output o = pantosim("compare a empty");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err,
            "pantosim: error: DIR = empty: a complete results folder of pantosim run, assess or "
            "sweep --out (it holds neither summary.json nor sweep.json)\n");
  o = pantosim("compare a nowhere");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, "pantosim: error: DIR = nowhere: a results folder (this is not a directory)\n");
  o = pantosim("compare a a --tolerance -1");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err,
            "pantosim: error: --tolerance = -1: FRACTION or STATISTIC=FRACTION, a finite number "
            ">= 0 (0.01 is 1 %)\n");
  o = pantosim("compare a a --tolerance highest=0.1");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err.rfind("pantosim: error: --tolerance = highest=0.1: a statistic of run folders: "
                        "static_uplift_n, max_n, min_n,",
                        0),
            0u)
      << o.err;
  o = pantosim("compare a");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err.rfind("pantosim: error: ", 0), 0u) << o.err;
  ASSERT_EQ(pantosim("sweep " + shell_quote(kProto1) + kQuick +
                     " --vary run.speed_kmh=150,200 --out sw -q")
                .exit_code,
            0);
  o = pantosim("compare a sw");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err,
            "pantosim: error: DIR = sw: a run folder, as the first one (a); a sweep folder is "
            "not compared with a run folder\n");
}

}  // namespace
