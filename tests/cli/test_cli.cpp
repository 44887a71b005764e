/// \file
/// End-to-end tests of the pantosim command line: the built binary is run in a fresh temporary
/// directory and its exit code, stdout, stderr and files are checked. The thesis cases run in
/// milliseconds, so the whole file takes a few seconds.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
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

using pantosim::test::kProto1;
using pantosim::test::kSourceDir;
const std::string kThesis = pantosim::test::kCases + "thesis/";

using Output = pantosim::test::CliOutput;
using pantosim::test::read_text;
using pantosim::test::shell_quote;

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

/// File names and contents of a directory (non-recursive).
std::map<std::string, std::string> directory_contents(const fs::path& dir) {
  std::map<std::string, std::string> files;
  if (!fs::exists(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    files[entry.path().filename().string()] = read_text(entry.path());
  }
  return files;
}

/// Every test runs the binary in its own empty work directory; stderr is captured beside it.
class Cli : public pantosim::test::CliFixture {};

/// A case on the thesis baseline whose messenger tension is negative; `line` receives the line
/// of the bad value.
std::string negative_tension_case(int& line) {
  const std::string head = fmt::format(
      "include = [{}]\n"
      "\n"
      "[catenary]\n"
      "[[catenary.wires]]\n"
      "name = \"messenger\"\n",
      json(kThesis + "baseline-copper.toml").dump());
  line = static_cast<int>(std::count(head.begin(), head.end(), '\n')) + 1;
  return head +
         "tension_n = -24000.0\n"
         "linear_density_kg_m = 1.786\n"
         "\n"
         "[[catenary.wires]]\n"
         "name = \"contact\"\n"
         "tension_n = 28000.0\n"
         "linear_density_kg_m = 2.378\n"
         "\n"
         "[[pantographs]]\n" +
         fmt::format("file = {}\n", json(kThesis + "prototype-1.toml").dump()) +
         "\n"
         "[run]\n"
         "speed_kmh = 200.0\n";
}

void expect_one_error_line(const Output& o) {
  EXPECT_EQ(o.err.rfind("pantosim: error: ", 0), 0u) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
}

// ---- run -------------------------------------------------------------------------------------

TEST_F(Cli, RunNamesTheMovingWindowInItsSummary) {
  // The 2 km example's window over 300 m of an 18-span line: it moves on a few times.
  const std::string args = "run " +
                           shell_quote(pantosim::test::kCases + "examples/long-line-2km.toml") +
                           " --set catenary.spans.count=18 --set run.end_m=300" +
                           " --set run.window.x_min_m=100 --set run.window.x_max_m=200";
  const Output text = pantosim(args);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  const json j = json::parse(pantosim(args + " --json").out);
  const json& window = j.at("run").at("fe_moving_window");
  const long moves = window.at("moves").get<long>();
  EXPECT_GT(moves, 2);
  EXPECT_NE(text.out.find(fmt::format("moving window      350 m ahead, 250 m behind, 100 m "
                                      "absorbing layers; {} moves (off the window the wire is "
                                      "at rest)\n",
                                      moves)),
            std::string::npos)
      << text.out;
  EXPECT_TRUE(
      json::parse(
          pantosim("run " + shell_quote(kProto1) + " --json").out)["run"]["fe_moving_window"]
          .is_null());
}

TEST_F(Cli, RunJsonHasTheSummaryKeys) {
  const Output o = pantosim("run " + shell_quote(kProto1) + " --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  // stdout is the JSON document and nothing else.
  const json j = json::parse(o.out);
  EXPECT_EQ(j.at("case"), kProto1);
  for (const char* key : {"name", "length_m", "wave_speed_m_s"}) {
    EXPECT_TRUE(j.at("catenary").contains(key)) << key;
  }
  EXPECT_NEAR(j["catenary"]["length_m"].get<double>(), 3 * 76.2, 1e-9);
  for (const char* key : {"speed_kmh", "time_step_s", "duration_s", "num_steps"}) {
    EXPECT_TRUE(j.at("run").contains(key)) << key;
  }
  EXPECT_EQ(j["run"]["speed_kmh"].get<double>(), 200.0);
  ASSERT_EQ(j.at("pantographs").size(), 1u);
  EXPECT_TRUE(j["pantographs"][0].contains("name"));
  EXPECT_EQ(j["pantographs"][0]["contact"], j.at("contact"));

  const json& c = j["contact"];
  for (const char* key :
       {"max_n", "min_n", "mean_n", "std_n", "percent_variation", "t_max_s", "t_min_s", "x_max_m",
        "x_min_m", "loss_of_contact", "loss_fraction", "loss_events", "window_start_s",
        "window_end_s", "num_samples", "static_uplift_n"}) {
    EXPECT_TRUE(c.contains(key)) << key;
  }
  EXPECT_TRUE(c["loss_of_contact"].is_boolean());
  EXPECT_TRUE(c["loss_events"].is_array());
  EXPECT_EQ(c["static_uplift_n"].get<double>(), 90.0);  // thesis Table 4.2
  // Internal consistency of the report: ordering, the window x <= 200 m, the thesis measure of
  // variation from the reported high and low (docs/sources.md#thesis-reporting).
  const double max = c["max_n"], min = c["min_n"], mean = c["mean_n"], f0 = 90.0;
  EXPECT_LE(min, mean);
  EXPECT_LE(mean, max);
  EXPECT_LE(c["x_max_m"].get<double>(), 200.0 + 1e-9);
  EXPECT_LE(c["x_min_m"].get<double>(), 200.0 + 1e-9);
  EXPECT_NEAR(c["percent_variation"].get<double>(), 100.0 * std::max(max - f0, f0 - min) / f0,
              1e-9);
}

TEST_F(Cli, RunDefaultCasePrintsATable) {
  const Output o = pantosim("run --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  for (const char* word : {"case", "catenary", "speed", "window", "high", "low", "mean", "std",
                           "variation", "loss of contact"}) {
    EXPECT_NE(o.out.find(word), std::string::npos) << word << "\n" << o.out;
  }
  EXPECT_NE(o.out.find("<built-in default>"), std::string::npos) << o.out;
  EXPECT_EQ(o.err, "");  // not a terminal: no progress line
}

TEST_F(Cli, RunOutWritesEveryFileAndTheSameSummary) {
  const Output json_run = pantosim("run " + shell_quote(kProto1) + " --json");
  ASSERT_EQ(json_run.exit_code, 0) << json_run.err;
  const Output o = pantosim("run " + shell_quote(kProto1) + " --out results --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto files = directory_contents(work_ / "results");
  // Exactly the result files: no temporary file is left behind.
  std::set<std::string> names;
  for (const auto& [name, text] : files) names.insert(name);
  EXPECT_EQ(names, (std::set<std::string>{"case.toml", "history.csv", "modes-shapes.csv",
                                          "modes.csv", "snapshots.csv", "summary.json"}));

  EXPECT_EQ(first_line(files.at("history.csv")),
            "pantograph,t_s,x_m,contact_force_n,wire_height_m,frame_m,head_m,in_contact");
  EXPECT_EQ(first_line(files.at("snapshots.csv")), "t_s,wire,x_m,displacement_m,pantograph_0_x_m");
  EXPECT_EQ(first_line(files.at("modes.csv")), "mode,frequency_hz,modal_mass_kg,damping_ratio");
  EXPECT_EQ(first_line(files.at("modes-shapes.csv")), "mode,wire,x_m,displacement");
  // Every CSV row has as many fields as the header (no field holds a comma here).
  for (const char* name : {"history.csv", "snapshots.csv", "modes.csv", "modes-shapes.csv"}) {
    std::istringstream lines(files.at(name));
    std::string line;
    std::getline(lines, line);
    const auto num_fields = std::count(line.begin(), line.end(), ',');
    int rows = 0;
    while (std::getline(lines, line)) {
      ASSERT_EQ(std::count(line.begin(), line.end(), ','), num_fields) << name << ": " << line;
      ++rows;
    }
    EXPECT_GT(rows, 0) << name;
  }
  // 20 kept modes, the thesis model.
  EXPECT_EQ(std::count(files.at("modes.csv").begin(), files.at("modes.csv").end(), '\n'), 21);
  // summary.json is the document `run --json` prints, from the same builder.
  EXPECT_EQ(files.at("summary.json"), json_run.out);
  // case.toml is the merged case: it reads back and names the same line.
  const Output check = pantosim("check results/case.toml");
  EXPECT_EQ(check.exit_code, 0) << check.err;
}

// ---- input errors ----------------------------------------------------------------------------

TEST_F(Cli, NegativeTensionNamesTheKeyAndTheLine) {
  int line = 0;
  const std::string file = write("bad.toml", negative_tension_case(line));
  for (const std::string& command : std::vector<std::string>{"run", "check", "modes"}) {
    const Output o = pantosim(command + " " + file);
    EXPECT_EQ(o.exit_code, 2) << command;
    expect_one_error_line(o);
    EXPECT_NE(o.err.find("tension_n"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find(fmt::format("bad.toml:{}", line)), std::string::npos) << o.err;
    EXPECT_EQ(o.out, "") << command;
  }
}

TEST_F(Cli, UnknownKeyIsBadInput) {
  const std::string file =
      write("typo.toml", fmt::format("include = [{}]\n[[pantographs]]\nfile = {}\n[run]\n"
                                     "speeed_kmh = 200.0\n",
                                     json(kThesis + "baseline-copper.toml").dump(),
                                     json(kThesis + "prototype-1.toml").dump()));
  const Output o = pantosim("check " + file);
  EXPECT_EQ(o.exit_code, 2);
  expect_one_error_line(o);
  EXPECT_NE(o.err.find("speeed_kmh"), std::string::npos) << o.err;

  const Output set = pantosim("run --set run.no_such_key=1");
  EXPECT_EQ(set.exit_code, 2);
  expect_one_error_line(set);
  EXPECT_NE(set.err.find("no_such_key"), std::string::npos) << set.err;
}

TEST_F(Cli, MissingFileBadSetAndBadCommandLineAreBadInput) {
  for (const std::string& args : std::vector<std::string>{
           "run missing.toml", "check missing.toml", "run --set run.speed_kmh", "run --set =1",
           "run --no-such-option", "frobnicate", "", "modes", "sweep " + shell_quote(kProto1)}) {
    const Output o = pantosim(args);
    EXPECT_EQ(o.exit_code, 2) << args;
    expect_one_error_line(o);
    EXPECT_EQ(o.out, "") << args;
  }
}

TEST_F(Cli, BadVaryIsBadInput) {
  for (const std::string& vary : std::vector<std::string>{
           "run.speed_kmh", "=150", "run.speed_kmh=", "run.speed_kmh=150:250",
           "run.speed_kmh=150:250:0", "run.speed_kmh=250:150:25", "run.speed_kmh=150:x:25",
           "run.speed_kmh=150,,200", "run.no_such_key=1,2"}) {
    const Output o = pantosim("sweep " + shell_quote(kProto1) + " --vary " + shell_quote(vary));
    EXPECT_EQ(o.exit_code, 2) << vary;
    expect_one_error_line(o);
    EXPECT_EQ(o.out, "") << vary;
  }
  const Output o = pantosim("sweep --vary run.speed_kmh=150:250");
  EXPECT_NE(o.err.find("--vary"), std::string::npos) << o.err;
}

TEST_F(Cli, NothingIsWrittenAfterAnError) {
  int line = 0;
  const std::string bad = write("bad.toml", negative_tension_case(line));
  // A new result directory is not even created.
  EXPECT_EQ(pantosim("run " + bad + " --out fresh").exit_code, 2);
  EXPECT_FALSE(fs::exists(work_ / "fresh"));
  EXPECT_EQ(pantosim("modes " + bad + " --shapes shapes.csv").exit_code, 2);
  EXPECT_FALSE(fs::exists(work_ / "shapes.csv"));
  EXPECT_EQ(pantosim("sweep " + bad + " --vary run.speed_kmh=150,200 --out swept").exit_code, 2);
  EXPECT_FALSE(fs::exists(work_ / "swept"));

  // An earlier result stays whole when a later run into the same directory fails.
  ASSERT_EQ(pantosim("run " + shell_quote(kProto1) + " --out results --quiet").exit_code, 0);
  const auto before = directory_contents(work_ / "results");
  ASSERT_EQ(before.size(), 6u);
  for (const std::string& args : std::vector<std::string>{
           "run " + bad + " --out results",
           "run " + shell_quote(kProto1) + " --set run.speed_kmh=-1 --out results",
           "run " + shell_quote(kProto1) + " --set run.time_step_s=10 --out results"}) {
    const Output o = pantosim(args);
    EXPECT_EQ(o.exit_code, 2) << args << "\n" << o.err;
    EXPECT_EQ(directory_contents(work_ / "results"), before) << args;
  }
}

TEST_F(Cli, OutputPathThatIsAFileIsBadInput) {
  write("taken", "not a directory\n");
  const Output o = pantosim("run --out taken");
  EXPECT_EQ(o.exit_code, 2);
  expect_one_error_line(o);
  EXPECT_EQ(read_text(work_ / "taken"), "not a directory\n");
}

// ---- modes -----------------------------------------------------------------------------------

TEST_F(Cli, ModesJsonHasTheModeKeys) {
  const Output o = pantosim("modes " + shell_quote(kProto1) + " --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json j = json::parse(o.out);
  for (const char* key :
       {"modes", "sine_terms", "num_candidates", "num_physical", "spurious_threshold_hz"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["sine_terms"], 20);
  EXPECT_EQ(j["num_candidates"], 40);  // 2 wires x 20 sine terms
  EXPECT_LE(j["num_physical"].get<int>(), 40);
  ASSERT_EQ(j["modes"].size(), 20u);
  double previous = 0.0;
  for (std::size_t i = 0; i < j["modes"].size(); ++i) {
    const json& m = j["modes"][i];
    EXPECT_EQ(m.at("index"), i + 1);
    const double f = m.at("frequency_hz");
    EXPECT_GE(f, previous);  // ascending
    EXPECT_LT(f, j["spurious_threshold_hz"].get<double>());
    EXPECT_GT(m.at("modal_mass_kg").get<double>(), 0.0);
    previous = f;
  }
  // Thesis section 4.2: the first mode is about 0.7 Hz.
  EXPECT_NEAR(j["modes"][0]["frequency_hz"].get<double>(), 0.7, 0.15);
}

TEST_F(Cli, ModesShapesAreNormalisedAndConvergenceIsTabulated) {
  const Output o = pantosim("modes " + shell_quote(kProto1) + " --shapes shapes.csv --convergence");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  for (const char* level : {"M=20 Hz", "M=40 Hz", "M=80 Hz", "M=160 Hz"}) {
    EXPECT_NE(o.out.find(level), std::string::npos) << level << "\n" << o.out;
  }
  std::istringstream lines(read_text(work_ / "shapes.csv"));
  std::string line;
  std::getline(lines, line);
  ASSERT_EQ(line, "mode,wire,x_m,displacement");
  // Each shape's largest displacement over all wires is 1 (ModalBasis normalisation), and the
  // wires are pinned at both ends.
  std::map<int, double> largest;
  std::set<std::string> wires;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string mode, wire, x, y;
    std::getline(fields, mode, ',');
    std::getline(fields, wire, ',');
    std::getline(fields, x, ',');
    std::getline(fields, y, ',');
    wires.insert(wire);
    const double displacement = std::stod(y);
    double& m = largest[std::stoi(mode)];
    m = std::max(m, std::abs(displacement));
    if (std::stod(x) == 0.0) {
      EXPECT_NEAR(displacement, 0.0, 1e-12) << line;
    }
  }
  EXPECT_EQ(wires, (std::set<std::string>{"messenger", "contact"}));
  ASSERT_EQ(largest.size(), 20u);
  for (const auto& [mode, value] : largest) EXPECT_NEAR(value, 1.0, 1e-9) << "mode " << mode;

  const Output j = pantosim("modes " + shell_quote(kProto1) + " --json --convergence");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const json levels = json::parse(j.out).at("convergence");
  ASSERT_EQ(levels.size(), 4u);
  EXPECT_EQ(levels[3]["sine_terms"], 160);
  // More sine terms lower the first frequency (the series converges from above, Rayleigh-Ritz).
  EXPECT_LE(levels[3]["frequency_hz"][0].get<double>(),
            levels[0]["frequency_hz"][0].get<double>() + 1e-12);
}

// ---- sweep -----------------------------------------------------------------------------------

TEST_F(Cli, SweepIsTheSameForAnyThreadCountAndMatchesSingleRuns) {
  const std::string base = "sweep " + shell_quote(kProto1) + " --vary run.speed_kmh=200:225:25";
  const Output one = pantosim(base + " -j1 --json --out one");
  const Output two = pantosim(base + " -j2 --json --out two");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  EXPECT_EQ(directory_contents(work_ / "one"), directory_contents(work_ / "two"));
  EXPECT_EQ(read_text(work_ / "one" / "sweep.json"), one.out);

  const json j = json::parse(one.out);
  ASSERT_EQ(j.at("points").size(), 2u);
  EXPECT_EQ(j["points"][0]["run.speed_kmh"], 200);
  EXPECT_EQ(j["points"][1]["run.speed_kmh"], 225);
  // The 200 km/h point is the single run of the same case, number for number.
  const json single =
      json::parse(pantosim("run " + shell_quote(kProto1) + " --json").out).at("contact");
  for (const char* key :
       {"max_n", "min_n", "mean_n", "std_n", "percent_variation", "loss_of_contact"}) {
    EXPECT_EQ(j["points"][0][key], single[key]) << key;
  }
  // Thesis section 4.2: Prototype #1 keeps contact at 200 km/h and loses it at 225 km/h.
  EXPECT_EQ(j["points"][0]["loss_of_contact"], false);
  EXPECT_EQ(j["points"][1]["loss_of_contact"], true);
  EXPECT_EQ(j["points"][1]["min_n"], 0.0);
  for (const json& p : j["points"]) EXPECT_TRUE(p["error"].is_null());
  EXPECT_EQ(first_line(read_text(work_ / "one" / "sweep.csv")),
            "run.speed_kmh,max_n,min_n,mean_n,std_n,percent_variation,loss_of_contact,"
            "loss_fraction,error");
}

TEST_F(Cli, SweepRangesIncludeTheirEndAndPrintCleanValues) {
  // 0.01 + 2 x 0.01 is 0.030000000000000002 in doubles; the sweep must give the case 0.03.
  const Output o = pantosim("sweep " + shell_quote(kProto1) +
                            " --vary catenary.modal.damping_ratio=0.01:0.03:0.01 --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json values = json::parse(o.out).at("vary").at(0).at("values");
  EXPECT_EQ(values, json::parse("[0.01, 0.02, 0.03]"));

  const Output table = pantosim("sweep " + shell_quote(kProto1) + " --vary run.speed_kmh=225");
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("LOSS"), std::string::npos) << table.out;
}

TEST_F(Cli, SweepGridHasTheFirstKeySlowest) {
  const Output o =
      pantosim("sweep " + shell_quote(kProto1) +
               " --vary run.speed_kmh=150,200 --vary pantographs[0].static_uplift_n=80,90"
               " --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json points = json::parse(o.out).at("points");
  ASSERT_EQ(points.size(), 4u);
  const double expected[4][2] = {{150, 80}, {150, 90}, {200, 80}, {200, 90}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(points[i]["run.speed_kmh"].get<double>(), expected[i][0]);
    EXPECT_EQ(points[i]["pantographs[0].static_uplift_n"].get<double>(), expected[i][1]);
  }
}

TEST_F(Cli, SweepZipStepsKeysTogetherAfterTheVaryAxes) {
  const Output o = pantosim("sweep " + shell_quote(kProto1) +
                            " --set run.end_m=60 --vary catenary.modal.damping_ratio=0.01,0.02"
                            " --zip run.speed_kmh=150,200 pantographs[0].static_uplift_n=80,90"
                            " --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json doc = json::parse(o.out);
  const json& points = doc.at("points");
  ASSERT_EQ(points.size(), 4u);
  const double expected[4][3] = {
      {0.01, 150, 80}, {0.01, 200, 90}, {0.02, 150, 80}, {0.02, 200, 90}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(points[i]["catenary.modal.damping_ratio"].get<double>(), expected[i][0]);
    EXPECT_EQ(points[i]["run.speed_kmh"].get<double>(), expected[i][1]);
    EXPECT_EQ(points[i]["pantographs[0].static_uplift_n"].get<double>(), expected[i][2]);
  }
  EXPECT_TRUE(doc.at("vary").at(1).at("zip").get<bool>());
  EXPECT_FALSE(doc.at("vary").at(0).contains("zip"));
  const Output bad = pantosim("sweep " + shell_quote(kProto1) +
                              " --zip run.speed_kmh=150,200 pantographs[0].static_uplift_n=80");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--zip"), std::string::npos) << bad.err;
}

// ---- modes of a catenary alone and of an FE line; statics ------------------------------------

TEST_F(Cli, ModesReadsACatenaryFileWithoutPantographs) {
  const Output o = pantosim("modes " + shell_quote(kThesis + "baseline-copper.toml") + " --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json j = json::parse(o.out);
  EXPECT_EQ(j["sine_terms"], 20);
  EXPECT_EQ(j["modes"].size(), 20u);
}

TEST_F(Cli, ModesOfAnFeLineUpToAFrequency) {
  const std::string file = kSourceDir + "/cases/standards/benchmark-2015-catenary.toml";
  const Output o = pantosim("modes " + shell_quote(file) + " --json --max-hz 5 --shapes fe.csv");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json j = json::parse(o.out);
  EXPECT_EQ(j["method"], "fe");
  ASSERT_GT(j["modes"].size(), 5u);
  double previous = 0.0;
  for (const json& m : j["modes"]) {
    const double f = m["frequency_hz"];
    EXPECT_GE(f, previous);
    EXPECT_LE(f, 5.0);
    previous = f;
  }
  EXPECT_EQ(first_line(read_text(work_ / "fe.csv")), "mode,wire,x_m,displacement");
  // Every mode up to 5 Hz is listed, and counted.
  EXPECT_EQ(j["max_hz"], 5.0);
  EXPECT_EQ(j["modes_below_max_hz"], j["modes"].size());
  // Capped: the lowest of them, and the summary says how many there are.
  const Output capped = pantosim("modes " + shell_quote(file) + " --max-hz 5 --max-modes 10");
  ASSERT_EQ(capped.exit_code, 0) << capped.err;
  EXPECT_NE(capped.out.find(fmt::format("the lowest 10 of the {} modes up to 5 Hz (--max-modes 10;",
                                        j["modes"].size())),
            std::string::npos)
      << capped.out;
  const Output none = pantosim("modes " + shell_quote(file) + " --max-modes 0");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("--max-modes = 0: at least 1"), std::string::npos) << none.err;
  const Output convergence = pantosim("modes " + shell_quote(file) + " --convergence");
  EXPECT_EQ(convergence.exit_code, 2);
  EXPECT_NE(convergence.err.find("element_length_m"), std::string::npos) << convergence.err;
}

TEST_F(Cli, StaticsReportsDroppersArmsAndSagAndWritesItsFiles) {
  const std::string file = kSourceDir + "/cases/examples/staggered.toml";
  const Output o = pantosim("statics " + shell_quote(file) + " --json --out st");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json j = json::parse(o.out);
  EXPECT_EQ(j["droppers"].size(), 90u);      // 10 spans x 9
  EXPECT_EQ(j["registrations"].size(), 9u);  // the interior supports
  EXPECT_LT(j["profile_error_m"].get<double>(), 1e-6);
  for (const json& r : j["registrations"]) {
    EXPECT_NEAR(r["height_m"].get<double>(), 0.0, 1e-9);  // held at the design height
    EXPECT_NEAR(r["pull_off_n"].get<double>(), 4 * 22000.0 * 0.2 / 55.0, 1e-9);
  }
  ASSERT_EQ(j["sag"].size(), 10u);
  for (const json& g : j["sag"]) {
    // Point loads against the uniform cable formula: within a few per cent.
    EXPECT_NEAR(g["ratio"].get<double>(), 1.0, 0.1) << g.dump();
  }
  for (const char* name : {"droppers.csv", "registrations.csv", "supports.csv", "sag.csv",
                           "heights.csv", "statics.json"}) {
    EXPECT_TRUE(fs::exists(work_ / "st" / name)) << name;
  }
  EXPECT_EQ(json::parse(read_text(work_ / "st" / "statics.json")), j);
}

TEST_F(Cli, StaticsOfAModalCaseNamesTheMethod) {
  const Output o = pantosim("statics " + shell_quote(kProto1));
  EXPECT_EQ(o.exit_code, 2);
  expect_one_error_line(o);
  EXPECT_NE(o.err.find("catenary.method"), std::string::npos) << o.err;
}

TEST_F(Cli, ProfileCsvErrorsNameTheFileAndLine) {
  {
    std::ofstream csv(work_ / "dz.csv");
    csv << "x_m,dz_m\n0,0\n10,0.002\n20,abc\n";
  }
  {
    std::ofstream toml(work_ / "case.toml");
    toml << fmt::format("include = [{}]\n[[catenary.irregularities]]\ncsv = \"dz.csv\"\n",
                        json(kProto1).dump());
  }
  const Output o = pantosim("check case.toml");
  EXPECT_EQ(o.exit_code, 2);
  expect_one_error_line(o);
  EXPECT_NE(o.err.find("dz.csv line 4"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("catenary.irregularities[0].csv"), std::string::npos) << o.err;
  {
    std::ofstream csv(work_ / "dz.csv");
    csv << "# measured\nx_m,dz_m\n0,0\n10,0.002\n20,0\n";
  }
  const Output ok = pantosim("check case.toml");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST_F(Cli, SweepSpreadOverASeed) {
  const std::string file = kSourceDir + "/cases/thesis/proto1-200.toml";
  {
    std::ofstream toml(work_ / "irregular.toml");
    toml << fmt::format(
        "include = [{}]\n[[catenary.irregularities]]\nrms_m = 0.002\nmin_wavelength_m = 2.0\n"
        "max_wavelength_m = 20.0\n",
        json(file).dump());
  }
  const Output o = pantosim(
      "sweep irregular.toml --vary 'catenary.irregularities[0].seed=1:4:1' --spread "
      "'catenary.irregularities[0].seed' --out mc -q");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string spread = read_text(work_ / "mc" / "spread.csv");
  EXPECT_EQ(first_line(spread), "pantograph,statistic,n,failed,mean,std,min,p05,median,p95,max");
  EXPECT_NE(spread.find("0,std_n,4,0,"), std::string::npos) << spread;
  const Output bad = pantosim("sweep irregular.toml --vary run.speed_kmh=190,200 --spread seed");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--spread"), std::string::npos) << bad.err;
}

TEST_F(Cli, VersionPrintsTheLibraryVersion) {
  const Output o = pantosim("--version");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_EQ(o.out, "pantosim " + std::string(PANTOSIM_VERSION_STRING) + "\n");
}

TEST_F(Cli, SweepReportsAFailedPointAndExitsTwo) {
  // A 10 s step passes the reader but not the simulation's step check.
  const Output o =
      pantosim("sweep " + shell_quote(kProto1) + " --vary run.time_step_s=0.001,10 --json");
  EXPECT_EQ(o.exit_code, 2);
  const json points = json::parse(o.out).at("points");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_TRUE(points[0]["error"].is_null());
  EXPECT_TRUE(points[0]["max_n"].is_number());
  EXPECT_TRUE(points[1]["error"].is_string());
  EXPECT_NE(points[1]["error"].get<std::string>().find("time_step_s"), std::string::npos);
  EXPECT_TRUE(points[1]["max_n"].is_null());

  const Output table =
      pantosim("sweep " + shell_quote(kProto1) + " --vary run.time_step_s=0.001,10");
  EXPECT_EQ(table.exit_code, 2);
  EXPECT_NE(table.out.find("error: "), std::string::npos) << table.out;
}

// ---- check and warnings ----------------------------------------------------------------------

TEST_F(Cli, CheckPrintsOk) {
  const Output o = pantosim("check " + shell_quote(kProto1));
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out, "ok: " + kProto1 + "\n");
  EXPECT_EQ(o.err, "");
}

TEST_F(Cli, SpeedAboveTheWaveSpeedWarnsButRuns) {
  // Baseline contact wire: sqrt(28000 / 2.378) = 108.5 m/s = 390.6 km/h (thesis Table 4.1).
  const Output o = pantosim("check " + shell_quote(kProto1) + " --set run.speed_kmh=400");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find("pantosim: warning:"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("wave speed"), std::string::npos) << o.err;
  // Below 70 % of the wave speed (273.4 km/h), the usual design limit: no warning.
  const Output below = pantosim("check " + shell_quote(kProto1) + " --set run.speed_kmh=270");
  EXPECT_EQ(below.err, "");
}

TEST_F(Cli, PlotNeedsAResultsFolder) {
  // run --plot writes its figures next to the results, so it needs --out; plot needs a folder.
  const Output no_out = pantosim("run --plot --quiet");
  EXPECT_EQ(no_out.exit_code, 2);
  EXPECT_NE(no_out.err.find("--plot"), std::string::npos) << no_out.err;
  EXPECT_FALSE(std::filesystem::exists("figures"));
  EXPECT_EQ(pantosim("plot no-such-folder").exit_code, 2);
}

// ---- view (the Python viewer, docs/viewer.md) -------------------------------------------------

// The command line runs the viewer in Python, which imports the extension; an ASan build's
// extension loads only with the sanitizer runtimes preloaded, which the Python tests do
// (python/tests/test_viewer.py runs these commands there too).
#if defined(__SANITIZE_ADDRESS__)
#define SKIP_UNDER_SANITIZERS() GTEST_SKIP() << "the viewer runs in Python: covered by python_tests"
#else
#define SKIP_UNDER_SANITIZERS() (void)0
#endif

// A short thesis run: 40 m of line, 5 modes.
const std::string kQuickView =
    " --set run.end_m=40 --set catenary.modal.num_modes=5 --set run.window.x_max_m=30";

TEST_F(Cli, RunViewAnimatesACaseWithoutSnapshots) {
  SKIP_UNDER_SANITIZERS();
  const Output o = pantosim("run " + shell_quote(kProto1) + kQuickView +
                            " --set run.snapshot_interval_s=0 --out results --view");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  // 40 m at 200 km/h is 0.72 s: 400 frames would be 1.8 ms, rounded up to 2 steps of 1 ms.
  EXPECT_NE(o.err.find("pantosim: note: --view: the case has no snapshots; animating with --set "
                       "run.snapshot_interval_s=0.002"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.out.find("view               results/view.html"), std::string::npos) << o.out;
  const auto files = directory_contents(work_ / "results");
  ASSERT_EQ(files.count("view.html"), 1u);
  EXPECT_EQ(files.at("view.html").rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(files.at("view.html").find("id=\"pantosim-data\""), std::string::npos);
  // The frames are in the results: 0, 2, ..., 720 steps = 361 snapshots of 229 points (one per
  // metre of the 228.6 m line), 2 wires.
  const std::string& snapshots = files.at("snapshots.csv");
  EXPECT_EQ(std::count(snapshots.begin(), snapshots.end(), '\n'), 1 + 361 * 229 * 2);
  EXPECT_NE(files.at("case.toml").find("snapshot_interval_s = 0.002"), std::string::npos);
  // A case with its own snapshots keeps them (every 0.1 s: 8 frames in 0.72 s), without a note.
  const Output own =
      pantosim("run " + shell_quote(kProto1) + kQuickView + " --out own --view --quiet");
  ASSERT_EQ(own.exit_code, 0) << own.err;
  EXPECT_EQ(own.err, "");
  EXPECT_EQ(own.out.find("view    "), std::string::npos) << own.out;  // --quiet
  const std::string own_snapshots = read_text(work_ / "own" / "snapshots.csv");
  EXPECT_EQ(std::count(own_snapshots.begin(), own_snapshots.end(), '\n'), 1 + 8 * 229 * 2);
}

TEST_F(Cli, ViewWritesOnePageForOneOrSeveralFolders) {
  SKIP_UNDER_SANITIZERS();
  ASSERT_EQ(pantosim("run " + shell_quote(kProto1) + kQuickView + " --out a --quiet").exit_code, 0);
  ASSERT_EQ(pantosim("run " + shell_quote(kProto1) + kQuickView +
                     " --set run.speed_kmh=150 --out b --quiet")
                .exit_code,
            0);
  const Output one = pantosim("view a");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, "view               a/view.html\n");
  EXPECT_TRUE(fs::is_regular_file(work_ / "a" / "view.html"));
  // Several folders: one page, here unless --out says where; both folders in it.
  const Output both = pantosim("view a b");
  ASSERT_EQ(both.exit_code, 0) << both.err;
  const std::string page = read_text(work_ / "view.html");
  EXPECT_NE(page.find("\"label\":\"a\""), std::string::npos);
  EXPECT_NE(page.find("\"label\":\"b\""), std::string::npos);
  const Output there = pantosim("view a b --out a/both.html --quiet");
  ASSERT_EQ(there.exit_code, 0) << there.err;
  EXPECT_EQ(there.out, "");
  EXPECT_EQ(read_text(work_ / "a" / "both.html"), page);
}

TEST_F(Cli, ViewRefusesWhatIsNotAResultAndWritesNothing) {
  SKIP_UNDER_SANITIZERS();
  fs::create_directories(work_ / "empty");
  const Output empty = pantosim("view empty");
  EXPECT_EQ(empty.exit_code, 2);
  expect_one_error_line(empty);
  EXPECT_NE(empty.err.find("empty: not a pantosim results folder"), std::string::npos) << empty.err;
  const Output missing = pantosim("view no-such-folder --out page.html");
  EXPECT_EQ(missing.exit_code, 2);
  expect_one_error_line(missing);
  EXPECT_NE(missing.err.find("no-such-folder: no such folder"), std::string::npos) << missing.err;
  const Output no_dir = pantosim("view empty --out no/such/dir/page.html");
  EXPECT_EQ(no_dir.exit_code, 2);
  EXPECT_NE(no_dir.err.find("existing directory"), std::string::npos) << no_dir.err;
  // Nothing was written anywhere.
  EXPECT_TRUE(fs::is_empty(work_ / "empty"));
  EXPECT_EQ(std::distance(fs::directory_iterator(work_), fs::directory_iterator()), 1);
}

TEST_F(Cli, RunViewNeedsAnOutFolder) {
  const Output o = pantosim("run --view --quiet");
  EXPECT_EQ(o.exit_code, 2);
  expect_one_error_line(o);
  EXPECT_NE(o.err.find("--view"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(work_ / "view.html"));
}

TEST_F(Cli, HelpExitsZero) {
  for (const char* args :
       {"--help", "run --help", "sweep --help", "plot --help", "study --help", "view --help"}) {
    const Output o = pantosim(args);
    EXPECT_EQ(o.exit_code, 0) << args;
    EXPECT_NE(o.out.find("pantosim"), std::string::npos) << args;
  }
}

}  // namespace
