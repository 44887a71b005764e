// Regression against the thesis (Armbruster 1983, Chapter 4): every row of "Results to
// reproduce" in THESIS-NOTES.md, run from the case files in cases/thesis/ as a user runs them.
// Tolerances (from the core issue, written beside each case): highs +-3 N, lows +-5 N
// (Prototype #2 at 150 km/h: +-10 N, a row that matches only with the pinned end inside the
// statistics window), loss-of-contact classification exact.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <string>
#include <vector>

#include "pantosim/study/run_case.hpp"

namespace pantosim {
namespace {

const std::string kCases = PANTOSIM_SOURCE_DIR "/cases/thesis/";

ContactStatistics run_thesis(const std::string& file, const std::vector<Override>& overrides) {
  const Case c = read_case(kCases + file, overrides);
  return run_case(c).statistics.at(0);
}

struct ForceRow {
  std::string label;                  // thesis table and row
  std::string file;                   // case file in cases/thesis/
  std::vector<Override> overrides;    // the row's changes to the case
  double high, low;                   // N, as printed in the thesis
  double high_tolerance, low_tolerance;  // N
};

std::vector<Override> speed(double kmh) { return {{"run.speed_kmh", fmt::format("{}", kmh)}}; }
std::vector<Override> dampers(double head, double frame) {
  return {{"pantographs[0].stages[1].damping_n_s_m", fmt::format("{}", head)},
          {"pantographs[0].stages[0].damping_n_s_m", fmt::format("{}", frame)}};
}

class ThesisForces : public ::testing::TestWithParam<ForceRow> {};

TEST_P(ThesisForces, HighAndLowWithinToleranceAndContactKept) {
  const ForceRow& row = GetParam();
  const ContactStatistics s = run_thesis(row.file, row.overrides);
  EXPECT_NEAR(s.max, row.high, row.high_tolerance) << row.label;
  EXPECT_NEAR(s.min, row.low, row.low_tolerance) << row.label;
  EXPECT_FALSE(s.loss_of_contact) << row.label;
}

const std::string kP1 = "proto1-200.toml";
const std::string kP2 = "proto2-200.toml";
const std::string kHeadK = "pantographs[0].stages[1].stiffness_n_m";

INSTANTIATE_TEST_SUITE_P(
    Fig415, ThesisForces,
    ::testing::Values(ForceRow{"Fig 4.15 Proto #1 150 km/h", kP1, speed(150), 122, 58, 3, 5},
                      ForceRow{"Fig 4.15 Proto #1 175 km/h", kP1, speed(175), 125, 41, 3, 5},
                      ForceRow{"Fig 4.15 Proto #1 200 km/h", kP1, speed(200), 152, 16, 3, 5},
                      ForceRow{"Fig 4.15 Proto #2 150 km/h", kP2, speed(150), 113, 61, 3, 10},
                      ForceRow{"Fig 4.15 Proto #2 175 km/h", kP2, speed(175), 114, 60, 3, 5},
                      ForceRow{"Fig 4.15 Proto #2 200 km/h", kP2, speed(200), 133, 44, 3, 5},
                      ForceRow{"Fig 4.15 Proto #2 225 km/h", kP2, speed(225), 143, 28, 3, 5},
                      ForceRow{"Fig 4.15 Proto #2 250 km/h", kP2, speed(250), 166, 13, 3, 5}));

INSTANTIATE_TEST_SUITE_P(
    Fig416HeadStiffness, ThesisForces,
    ::testing::Values(ForceRow{"Fig 4.16 K_h = 0", kP2, {{kHeadK, "0"}}, 115, 72, 3, 5},
                      ForceRow{"Fig 4.16 K_h = 1750", kP2, {{kHeadK, "1750"}}, 119, 60, 3, 5},
                      ForceRow{"Fig 4.16 K_h = 3500", kP2, {{kHeadK, "3500"}}, 126, 54, 3, 5},
                      ForceRow{"Fig 4.16 K_h = 7000", kP2, {{kHeadK, "7000"}}, 133, 44, 3, 5},
                      ForceRow{"Fig 4.16 K_h = 15000", kP2, {{kHeadK, "15000"}}, 144, 28, 3, 5}));

INSTANTIATE_TEST_SUITE_P(
    Fig418To420AndTable44Damping, ThesisForces,
    ::testing::Values(ForceRow{"Fig 4.18 zeta .125/.125", kP2, dampers(63, 87), 130, 49, 3, 5},
                      ForceRow{"Fig 4.18 zeta .25/.25", kP2, dampers(126, 174), 130, 62, 3, 5},
                      ForceRow{"Fig 4.18 zeta .5/.5", kP2, dampers(252, 347), 144, 63, 3, 5},
                      ForceRow{"Fig 4.19 zeta .125/0", kP2, dampers(63, 0), 136, 33, 3, 5},
                      ForceRow{"Fig 4.19 zeta .25/0", kP2, dampers(126, 0), 135, 38, 3, 5},
                      ForceRow{"Fig 4.19 zeta .5/0", kP2, dampers(252, 0), 136, 43, 3, 5},
                      ForceRow{"Fig 4.20 zeta .04/.125", kP2, dampers(20, 87), 131, 42, 3, 5},
                      ForceRow{"Fig 4.20 zeta .04/.25", kP2, dampers(20, 174), 128, 58, 3, 5},
                      ForceRow{"Fig 4.20 zeta .04/.5", kP2, dampers(20, 347), 142, 64, 3, 5},
                      ForceRow{"Table 4.4 B = 65/65", kP2, dampers(65, 65), 131, 46, 3, 5},
                      ForceRow{"Table 4.4 B = 126/87", kP2, dampers(126, 87), 129, 53, 3, 5},
                      ForceRow{"Table 4.4 B = 130/130", kP2, dampers(130, 130), 126, 59, 3, 5},
                      ForceRow{"Table 4.4 B = 252/87", kP2, dampers(252, 87), 130, 58, 3, 5},
                      ForceRow{"Table 4.4 B = 260/260", kP2, dampers(260, 260), 139, 66, 3, 5}));

TEST(ThesisLossOfContact, Prototype1LosesContactJustAfterTheTowersAt225And250) {
  // Fig 4.15 LOC rows; Figs 4.13-4.14: losses just after the towers, about 1.2 s and 2.4 s.
  const ContactStatistics at225 = run_thesis("proto1-225.toml", {});
  ASSERT_TRUE(at225.loss_of_contact);
  ASSERT_GE(at225.loss_events.size(), 2u);
  EXPECT_NEAR(at225.loss_events[0].start_time, 1.2, 0.1);
  EXPECT_GT(at225.loss_events[0].start_position, 76.2);  // after the first tower
  EXPECT_LT(at225.loss_events[0].start_position, 76.2 + 5.0);
  bool near_second_tower = false;
  for (const auto& e : at225.loss_events) near_second_tower |= std::abs(e.start_time - 2.4) < 0.1;
  EXPECT_TRUE(near_second_tower);
  EXPECT_TRUE(run_thesis(kP1, speed(250)).loss_of_contact);
}

TEST(ThesisLossOfContact, LowWaveSpeedCatenaryBouncesFromTheFirstTower) {
  // Table 4.5 / Fig 4.22: growing oscillation, over 200 N, loss of contact at the first tower
  // (1.37 s), then the pantograph bounces.
  const Case c = read_case(kCases + "low-wave-speed-proto2-200.toml");
  const CaseResult r = run_case(c);
  const ContactStatistics& s = r.statistics.at(0);
  ASSERT_TRUE(s.loss_of_contact);
  EXPECT_NEAR(s.loss_events[0].start_time, 1.37, 0.15);
  EXPECT_GE(s.loss_events.size(), 2u);  // bouncing
  const PantographHistory& h = r.simulation.pantographs[0];
  double peak_before_loss = 0.0;
  for (int k = 0; k < h.num_samples() && h.time[static_cast<size_t>(k)] < s.loss_events[0].start_time; ++k) {
    peak_before_loss = std::max(peak_before_loss, h.contact_force[static_cast<size_t>(k)]);
  }
  EXPECT_GT(peak_before_loss, 200.0);
}

TEST(ThesisCatenaries, AluminiumVariesLessThanCopper) {
  // Table 4.6: 38 % for aluminium against 51 % for copper (tolerance +-3 %).
  const ContactStatistics aluminium = run_thesis("aluminium-proto2-200.toml", {});
  const ContactStatistics copper = run_thesis(kP2, {});
  EXPECT_NEAR(aluminium.percent_variation, 38.0, 3.0);
  EXPECT_NEAR(copper.percent_variation, 51.1, 3.0);
  EXPECT_LT(aluminium.percent_variation, copper.percent_variation);
  EXPECT_LT(aluminium.t_max, copper.t_max);  // "the peaks in force appear earlier"
}

TEST(ThesisCatenaries, BaselineNaturalFrequencies) {
  // Table 4.1 and Fig 4.4: first mode about 0.7 Hz (0.70-0.74), mode 20 4.74 Hz (4.71-4.77);
  // wave speed about 112 m/s.
  const Case c = read_case(kCases + kP1);  // its catenary is baseline-copper.toml
  const CatenaryModel model = build_catenary(c.catenary);
  const ModalBasis modes = compute_modes(model);
  ASSERT_EQ(modes.num_modes(), 20);
  EXPECT_GE(modes.frequency_hz(0), 0.70);
  EXPECT_LE(modes.frequency_hz(0), 0.74);
  EXPECT_GE(modes.frequency_hz(19), 4.71);
  EXPECT_LE(modes.frequency_hz(19), 4.77);
  EXPECT_NEAR(model.contact_wave_speed(), 108.5, 0.5);  // the thesis averages both wires: 112
}

}  // namespace
}  // namespace pantosim
