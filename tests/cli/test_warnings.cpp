/// \file
/// The case's warnings on the command line: one "pantosim: warning: FILE:LINE: KEY = VALUE:
/// message" line each on stderr, in --json under "diagnostics", and errors under --strict (exit
/// 2, nothing written); method-specific keys refused with their line.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "cli_process.hpp"
#include "support/source_tree.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using pantosim::test::shell_quote;

using pantosim::test::kProto1;
using pantosim::test::kSourceDir;

class CliWarnings : public pantosim::test::CliFixture {};

/// The thesis case with the contact-wire tension written in kN as N (line 10 of the file).
std::string kilonewton_slip() {
  return "include = [" + json(kProto1).dump() +
         "]\n"
         "[catenary]\n"
         "[[catenary.wires]]\n"
         "name = \"messenger\"\n"
         "tension_n = 24000.0\n"
         "linear_density_kg_m = 1.786\n"
         "bending_stiffness_n_m2 = 861.2\n"
         "[[catenary.wires]]\n"
         "name = \"contact\"\n"
         "tension_n = 28.0\n"
         "linear_density_kg_m = 2.378\n"
         "bending_stiffness_n_m2 = 2584.0\n";
}

TEST_F(CliWarnings, CheckWarnsAboutATensionInKilonewtonsTypedAsNewtons) {
  write("slip.toml", kilonewton_slip());
  const auto o = pantosim("check slip.toml");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find("pantosim: warning: slip.toml:10: catenary.wires[1].tension_n = 28: far "
                       "outside the usual wire tension (usually 5000 to 40000 N; warned outside "
                       "1000 to 100000 N); is the unit right? (docs/case-files.md, "
                       "\"Warnings\")\n"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.out.find("ok: slip.toml"), std::string::npos);
}

TEST_F(CliWarnings, StrictTurnsTheWarningIntoAnErrorAndWritesNothing) {
  write("slip.toml", kilonewton_slip());
  const auto check = pantosim("check slip.toml --strict");
  EXPECT_EQ(check.exit_code, 2);
  EXPECT_NE(check.err.find("pantosim: error: slip.toml:10: catenary.wires[1].tension_n = 28: far "
                           "outside the usual wire tension"),
            std::string::npos)
      << check.err;
  EXPECT_NE(check.err.find("(a warning, an error under --strict)"), std::string::npos);
  const auto run = pantosim("run slip.toml --strict --out out");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_FALSE(fs::exists(work_ / "out"));
  for (const char* command : {"modes slip.toml --strict", "assess slip.toml --strict",
                              "sweep slip.toml --strict --vary run.speed_kmh=150,200"}) {
    EXPECT_EQ(pantosim(command).exit_code, 2) << command;
  }
}

TEST_F(CliWarnings, TheThesisCaseRunsWithoutWarningsAndStatesItsEstimatedError) {
  const auto o = pantosim("run " + shell_quote(kProto1) + " --set run.end_m=50 --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.err, "");
  EXPECT_NE(o.out.find("sine terms         M = 20: estimated error "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("against 10 terms (tolerance 0.5 %, not converged)"), std::string::npos)
      << o.out;
}

TEST_F(CliWarnings, TheJsonSummaryListsTheWarnings) {
  const auto o = pantosim("run " + shell_quote(kProto1) +
                          " --set run.end_m=50 --set run.speed_kmh=300 --json --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json j = json::parse(o.out);
  ASSERT_EQ(j["diagnostics"].size(), 1u);
  EXPECT_EQ(j["diagnostics"][0]["key"], "run.speed_kmh");
  EXPECT_EQ(j["diagnostics"][0]["value"], "300");
  EXPECT_EQ(j["diagnostics"][0]["file"], "<command line>");
  EXPECT_EQ(j["catenary"]["modal"]["sine_terms"], 20);
  EXPECT_EQ(j["catenary"]["modal"]["reference_sine_terms"], 10);
  EXPECT_FALSE(j["catenary"]["modal"]["chosen"].get<bool>());
  EXPECT_NE(o.err.find("pantosim: warning: <command line>: run.speed_kmh = 300: above 70 % of "
                       "the wave speed"),
            std::string::npos)
      << o.err;
}

TEST_F(CliWarnings, AnFeOnlyKeyUnderTheModalMethodIsAnErrorWithItsLine) {
  write("height.toml", "include = [" + json(kProto1).dump() +
                           "]\n"
                           "[catenary]\n"
                           "[[catenary.wires]]\n"
                           "name = \"messenger\"\n"
                           "tension_n = 24000.0\n"
                           "linear_density_kg_m = 1.786\n"
                           "height_m = 1.2\n"
                           "[[catenary.wires]]\n"
                           "name = \"contact\"\n"
                           "tension_n = 28000.0\n"
                           "linear_density_kg_m = 2.378\n");
  const auto o = pantosim("check height.toml");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("pantosim: error: height.toml:7: catenary.wires[0].height_m = 1.2: read by "
                       "catenary.method = \"fe\" only, and this catenary has method = \"modal\" ("),
            std::string::npos)
      << o.err;
}

TEST_F(CliWarnings, TheThesisCatenaryUnderTheFeMethodMustSayItIsShared) {
  const auto o = pantosim("check " + shell_quote(kProto1) + " --set catenary.method=fe");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("catenary.modal.sine_terms = 20: read by catenary.method = \"modal\" only, "
                       "and this catenary has method = \"fe\" (<command line>)"),
            std::string::npos)
      << o.err;
}

TEST_F(CliWarnings, AnFeStepOf20MsWarnsWithTheStepThatWould) {
  const auto o =
      pantosim("check " + shell_quote(kSourceDir + "/cases/standards/benchmark-2015-320.toml") +
               " --set run.time_step_s=0.02 --set run.output_interval_s=0.02");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find(": run.time_step_s = 0.02: under-resolves 20 Hz (20 Hz or the contact "
                       "frequency of a pantograph's contact stiffness on its head mass, whichever "
                       "is higher): 20 steps per period need a step of at most 0.0025 s; use for "
                       "example time_step_s = 0.002\n"),
            std::string::npos)
      << o.err;
}

TEST_F(CliWarnings, AnFeDampingRatioAtTwoFrequenciesPrintsItsRayleighCoefficients) {
  // zeta = 0.02 at 1 and 20 Hz: a = 2 zeta w1 w2 / (w1 + w2), b = 2 zeta / (w1 + w2).
  const double w1 = 2.0 * std::acos(-1.0), w2 = 20.0 * w1;
  const double alpha = 2.0 * 0.02 * w1 * w2 / (w1 + w2), beta = 2.0 * 0.02 / (w1 + w2);
  const std::string args =
      "run " + shell_quote(kSourceDir + "/cases/standards/benchmark-2015-320.toml") +
      " --set run.end_m=240 --set run.window.x_min_m=100 --set run.window.x_max_m=240"
      " --set catenary.fe.rayleigh_alpha_1_s=0 --set catenary.fe.rayleigh_beta_s=0"
      " --set catenary.fe.damping_ratio=0.02 --set 'catenary.fe.damping_frequencies_hz=[1, 20]'"
      " --quiet";
  const auto text = pantosim(args);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("damping            Rayleigh a = 0.2393594403 1/s, b = 0.0003031522726 s "
                          "(zeta = 0.02 at 1 and 20 Hz)\n"),
            std::string::npos)
      << text.out;
  const auto o = pantosim(args + " --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json d = json::parse(o.out)["catenary"]["fe_damping"];
  EXPECT_NEAR(d["rayleigh_alpha_1_s"].get<double>(), alpha, 1e-15 * alpha);
  EXPECT_NEAR(d["rayleigh_beta_s"].get<double>(), beta, 1e-15 * beta);
}

#if defined(__SANITIZE_ADDRESS__)
#define PANTOSIM_UNDER_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PANTOSIM_UNDER_SANITIZER 1
#endif
#endif

TEST_F(CliWarnings, TheLongLineExampleStatesItsChosenMAndWarnsWithItsEstimatedError) {
#ifdef PANTOSIM_UNDER_SANITIZER
  GTEST_SKIP() << "the doubling to 2048 unknowns takes minutes under the sanitizers";
#else
  // 12 spans of 65 m, two wires, the default M: the doubling reaches the automatic budget (1024
  // terms per wire) with the kept modes near 20 Hz still moving by more than 0.5 %.
  const auto o =
      pantosim("modes " + shell_quote(kSourceDir + "/cases/examples/long-line-780m.toml"));
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string head =
      "pantosim: warning: " + kSourceDir +
      "/cases/examples/long-line-780m.toml:18: catenary.modal.sine_terms = 1024 (chosen): the "
      "kept frequencies are not converged to 0.5 %: estimated error ";
  const std::string tail =
      " against 512 terms); the automatic choice stops at 2048 sine-term unknowns; give "
      "sine_terms (up to 4096 unknowns), fewer modes (cutoff_hz, num_modes), or use "
      "catenary.method = \"fe\"\n";
  EXPECT_EQ(o.err.rfind(head, 0), 0u) << o.err;
  EXPECT_NE(o.err.find(tail), std::string::npos) << o.err;
  EXPECT_NE(o.out.find("sine terms: M = 1024, chosen from the line: estimated error "),
            std::string::npos)
      << o.out;
  EXPECT_NE(o.out.find("against 512 terms (tolerance 0.5 %, not converged)"), std::string::npos)
      << o.out;
#endif
}

}  // namespace
