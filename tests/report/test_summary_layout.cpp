// summary.json's "layout" (span boundaries, supports, droppers, by wire name) and the offsets of
// the collector strips: the positions the case file gives, placed the way its comments say.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pantosim/report/writers.hpp"
#include "pantosim/study/run_case.hpp"
#include "support/source_tree.hpp"

namespace pantosim {
namespace {

using nlohmann::json;

using test::kCases;

json summary_of(const std::string& file, const std::vector<Override>& overrides) {
  const Case c = read_case(kCases + file, overrides);
  return json::parse(summary_json(c, run_case(c)));
}

// The thesis baseline (Table 4.1): 3 spans of 76.2 m, towers on the messenger at the interior
// span boundaries, 6 droppers per span at (i + 1/2) 76.2 / 6 from each span's start.
TEST(SummaryLayout, ThesisBaselineHasItsSpansTowersAndDroppers) {
  const json j = summary_of("thesis/proto1-200.toml", {{"run.end_m", "10"}});
  const json& layout = j.at("layout");
  const std::vector<double> spans = layout.at("span_boundaries_m");
  ASSERT_EQ(spans.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(spans[static_cast<std::size_t>(k)], 76.2 * k, 1e-9);

  const json& supports = layout.at("supports");
  ASSERT_EQ(supports.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(supports[static_cast<std::size_t>(k)].at("wire"), "messenger");
    EXPECT_NEAR(supports[static_cast<std::size_t>(k)].at("x_m").get<double>(), 76.2 * (k + 1),
                1e-9);
  }
  const json& droppers = layout.at("droppers");
  ASSERT_EQ(droppers.size(), 18u);
  for (int span = 0; span < 3; ++span) {
    for (int i = 0; i < 6; ++i) {
      const json& d = droppers[static_cast<std::size_t>(6 * span + i)];
      EXPECT_NEAR(d.at("x_m").get<double>(), 76.2 * span + (i + 0.5) * 76.2 / 6.0, 1e-9);
      EXPECT_EQ(d.at("upper_wire"), "messenger");
      EXPECT_EQ(d.at("lower_wire"), "contact");
    }
  }
}

// Two strips 0.25 m either side of the head's centre (cases/examples/two-strips.toml), FE.
TEST(SummaryLayout, StripsCarryTheirOffsets) {
  const json j =
      summary_of("examples/two-strips.toml",
                 {{"run.end_m", "2"}, {"run.window.x_max_m", "2"}, {"run.window.x_min_m", "0"}});
  const json& strips = j.at("pantographs").at(0).at("strips");
  ASSERT_EQ(strips.size(), 2u);
  EXPECT_EQ(strips[0].at("name"), "front");
  EXPECT_EQ(strips[0].at("offset_m").get<double>(), 0.25);
  EXPECT_EQ(strips[1].at("name"), "rear");
  EXPECT_EQ(strips[1].at("offset_m").get<double>(), -0.25);
  // The benchmark's droppers: 9 per span at the listed offsets, 10 spans of 55 m.
  const json& droppers = j.at("layout").at("droppers");
  ASSERT_EQ(droppers.size(), 90u);
  EXPECT_NEAR(droppers[9].at("x_m").get<double>(), 55.0 + 4.5, 1e-9);
  EXPECT_EQ(j.at("layout").at("span_boundaries_m").back().get<double>(), 550.0);
}

}  // namespace
}  // namespace pantosim
