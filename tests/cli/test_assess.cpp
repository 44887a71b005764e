/// \file
/// End-to-end tests of `pantosim assess`: the built binary runs thesis cases and its table,
/// JSON, exit codes and errors are checked, and its raw-force figures are checked against
/// `pantosim run` over the same window (two code paths, one answer).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_process.hpp"
#include "support/source_tree.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using pantosim::test::kProto1;
const std::string kThesisDir = pantosim::test::kCases + "thesis/";

using Output = pantosim::test::CliOutput;
using pantosim::test::shell_quote;

/// Every test runs the binary in its own empty work directory.
class CliAssess : public pantosim::test::CliFixture {
 protected:
  /// A case on the thesis baseline with Prototype #1 at 200 km/h and no [run.window].
  std::string case_without_window() const {
    const fs::path file = work_ / "no-window.toml";
    std::ofstream(file) << fmt::format(
        "include = [{}]\n\n[[pantographs]]\nfile = {}\n\n[run]\nspeed_kmh = 200.0\n",
        json(kThesisDir + "baseline-copper.toml").dump(),
        json(kThesisDir + "prototype-1.toml").dump());
    return file.string();
  }
};

const json& criterion(const json& verdict, const std::string& id) {
  for (const json& c : verdict.at("criteria")) {
    if (c.at("id") == id) return c;
  }
  throw std::runtime_error("no criterion " + id);
}

TEST_F(CliAssess, TableHasEveryFigureAndAVerdictPerCriterion) {
  const Output o = pantosim("assess " + shell_quote(kProto1));
  ASSERT_EQ(o.exit_code, 0) << o.err;
  for (const char* label : {"mean Fm",
                            "std sigma",
                            "statistical max",
                            "statistical min",
                            "max, filtered",
                            "min, filtered",
                            "max, raw",
                            "min, raw",
                            "uplift at support",
                            "loss of contact",
                            "NQ",
                            "EN 50367",
                            "mean contact force Fm",
                            "standard deviation sigma",
                            "statistical minimum Fm - 3 sigma",
                            "percentage of arcing NQ",
                            "verdict",
                            "the case's run.window",
                            "Butterworth, 4th order, 20 Hz",
                            "reconstruction"}) {
    EXPECT_NE(o.out.find(label), std::string::npos) << label << "\n" << o.out;
  }
  EXPECT_TRUE(o.out.find("PASS") != std::string::npos || o.out.find("FAIL") != std::string::npos);
  EXPECT_TRUE(o.err.empty()) << o.err;
}

TEST_F(CliAssess, JsonIsConsistentAndAgreesWithRun) {
  const Output o = pantosim("assess " + shell_quote(kProto1) + " --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json doc = json::parse(o.out);
  EXPECT_EQ(doc.at("window").at("source"), "case");
  EXPECT_EQ(doc.at("window").at("x_min_m"), 0.0);
  EXPECT_EQ(doc.at("window").at("x_max_m"), 200.0);
  EXPECT_EQ(doc.at("filter").at("order"), 4);
  EXPECT_EQ(doc.at("filter").at("cutoff_hz"), 20.0);
  ASSERT_EQ(doc.at("pantographs").size(), 1u);
  const json& s = doc.at("pantographs")[0].at("statistics");
  const json& v = doc.at("pantographs")[0].at("verdict");
  const double mean = s.at("mean_n");
  const double std = s.at("std_n");
  EXPECT_NEAR(s.at("statistical_max_n").get<double>(), mean + 3 * std, 1e-9);
  EXPECT_NEAR(s.at("statistical_min_n").get<double>(), mean - 3 * std, 1e-9);
  EXPECT_NEAR(v.at("target_mean_force_n").get<double>(), 108.8, 1e-9);
  ASSERT_EQ(v.at("criteria").size(), 4u);
  bool all = true;
  for (const json& c : v.at("criteria")) {
    all = all && c.at("pass").get<bool>();
    EXPECT_TRUE(c.at("reconstruction").get<bool>());
  }
  EXPECT_EQ(v.at("pass").get<bool>(), all);
  EXPECT_EQ(doc.at("pass").get<bool>(), all);
  EXPECT_NEAR(criterion(v, "mean_force").at("value").get<double>(), mean, 1e-12);
  EXPECT_NEAR(criterion(v, "std").at("upper").get<double>(), 0.3 * mean, 1e-9);
  // Uplift at a support inside 0..200 m (76.2 or 152.4 m), in metres.
  EXPECT_EQ(s.at("num_supports_in_window"), 2);
  EXPECT_GT(s.at("max_support_uplift_m").get<double>(), 0.0);
  EXPECT_LT(s.at("max_support_uplift_m").get<double>(), 0.2);

  // The raw figures are the thesis statistics of `pantosim run` over the same window.
  const Output r = pantosim("run " + shell_quote(kProto1) + " --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json run = json::parse(r.out);
  const json& contact = run.at("contact");
  EXPECT_NEAR(s.at("mean_raw_n").get<double>(), contact.at("mean_n").get<double>(), 1e-9);
  EXPECT_NEAR(s.at("std_raw_n").get<double>(), contact.at("std_n").get<double>(), 1e-9);
  EXPECT_EQ(s.at("max_raw").at("value_n"), contact.at("max_n"));
  EXPECT_EQ(s.at("min_raw").at("value_n"), contact.at("min_n"));
  EXPECT_EQ(s.at("num_samples"), contact.at("num_samples"));
  EXPECT_NEAR(s.at("loss_of_contact_percent").get<double>(),
              100.0 * contact.at("loss_fraction").get<double>(), 1e-9);
  // Contact-force content of this run lies well below 20 Hz: filtering changes Fm little.
  EXPECT_NEAR(mean, contact.at("mean_n").get<double>(), 0.5);
}

TEST_F(CliAssess, CentralSpansWhenTheCaseHasNoWindow) {
  const Output o = pantosim("assess " + shell_quote(case_without_window()) + " --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json doc = json::parse(o.out);
  EXPECT_EQ(doc.at("window").at("source"), "central_spans");
  EXPECT_EQ(doc.at("window").at("num_edge_spans"), 1);
  EXPECT_DOUBLE_EQ(doc.at("window").at("x_min_m").get<double>(), 76.2);
  EXPECT_DOUBLE_EQ(doc.at("window").at("x_max_m").get<double>(), 152.4);
  const json& s = doc.at("pantographs")[0].at("statistics");
  EXPECT_GE(s.at("window_start_m").get<double>(), 76.2);
  EXPECT_LE(s.at("window_end_m").get<double>(), 152.4);
  EXPECT_GT(s.at("window_start_m").get<double>(), 76.0);
  EXPECT_LT(s.at("window_end_m").get<double>(), 152.5);
  // The table names where the window came from.
  const Output table = pantosim("assess " + shell_quote(case_without_window()));
  EXPECT_NE(table.out.find("central spans: 1 span skipped at each end"), std::string::npos)
      << table.out;
  // Three spans: skipping two at each end leaves none.
  const Output bad = pantosim("assess " + shell_quote(case_without_window()) + " --edge-spans 2");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--edge-spans"), std::string::npos) << bad.err;
  EXPECT_TRUE(bad.out.empty());
}

TEST_F(CliAssess, OptionsChangeTheFilterAndTheLimits) {
  const Output o = pantosim("assess " + shell_quote(kProto1) +
                            " --json --cutoff-hz 2 --filter-order 6 --arc-ms 8 "
                            "--force-tolerance 25");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json doc = json::parse(o.out);
  EXPECT_EQ(doc.at("filter").at("order"), 6);
  const json& s = doc.at("pantographs")[0].at("statistics");
  const json& v = doc.at("pantographs")[0].at("verdict");
  EXPECT_EQ(s.at("cutoff_hz"), 2.0);
  EXPECT_DOUBLE_EQ(s.at("arc_threshold_s").get<double>(), 0.008);
  // A 2 Hz filter removes most of the span-passing content: sigma falls below the raw one.
  EXPECT_LT(s.at("std_n").get<double>(), 0.9 * s.at("std_raw_n").get<double>());
  // Fm is about 18 % under the 200 km/h target: inside a 25 % band.
  const json& mean = criterion(v, "mean_force");
  EXPECT_NEAR(mean.at("lower").get<double>(), 0.75 * 108.8, 1e-9);
  EXPECT_TRUE(mean.at("pass").get<bool>());
}

TEST_F(CliAssess, CoarseSamplingAndBadOptionsAreBadInput) {
  // 30 ms between samples is under 2.5 x 20 Hz: named by its key and line, before any run.
  const Output coarse =
      pantosim("assess " + shell_quote(kProto1) + " --set run.output_interval_s=0.03");
  EXPECT_EQ(coarse.exit_code, 2);
  EXPECT_NE(coarse.err.find("run.output_interval_s"), std::string::npos) << coarse.err;
  EXPECT_NE(coarse.err.find("0.02 s"), std::string::npos) << coarse.err;
  EXPECT_TRUE(coarse.out.empty());
  // 20 ms exactly is enough.
  EXPECT_EQ(pantosim("assess " + shell_quote(kProto1) + " --set run.output_interval_s=0.02 --json")
                .exit_code,
            0);
  for (const char* args : {"--cutoff-hz 0", "--filter-order 0", "--filter-order 17", "--arc-ms -1",
                           "--force-tolerance -5", "--edge-spans -1"}) {
    const Output o = pantosim("assess " + shell_quote(kProto1) + " " + args);
    EXPECT_EQ(o.exit_code, 2) << args;
    EXPECT_NE(o.err.find("pantosim: error:"), std::string::npos) << args << ": " << o.err;
  }
  // 600 Hz cannot be filtered from 1 kHz samples.
  const Output high = pantosim("assess " + shell_quote(kProto1) + " --cutoff-hz 600");
  EXPECT_EQ(high.exit_code, 2);
  EXPECT_EQ(pantosim("assess").exit_code, 2);  // the case is required
  EXPECT_EQ(pantosim("assess no-such-file.toml").exit_code, 2);
}

}  // namespace
