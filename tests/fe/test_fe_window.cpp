// The FE moving window (catenary.fe.moving_window_*; docs/fe-model.md, "Moving window"): the
// window's line against the whole line it is cut from, its absorbing layers against their
// integral, and a windowed run against the same run on the whole line.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "pantosim/case/case.hpp"
#include "pantosim/catenary/line.hpp"
#include "pantosim/error.hpp"
#include "pantosim/report/writers.hpp"
#include "pantosim/study/run_case.hpp"
#include "support/errors.hpp"
#include "support/source_tree.hpp"

namespace pantosim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The 2015 benchmark catenary over `spans` spans of 55 m, with the 2 km example's pantographs,
// speed and moving window (350 m ahead, 250 m behind, 100 m layers) unless `whole`.
Case window_case(int spans, bool whole) {
  const double length = 55.0 * spans;
  std::vector<Override> set = {{"catenary.spans.count", std::to_string(spans)},
                               {"run.end_m", std::to_string(length)},
                               {"run.window.x_min_m", std::to_string(0.5 * length - 110.0)},
                               {"run.window.x_max_m", std::to_string(0.5 * length + 110.0)}};
  if (whole) {
    set.push_back({"catenary.fe.moving_window_ahead_m", "0"});
    set.push_back({"catenary.fe.moving_window_behind_m", "0"});
  }
  return read_case(test::kCases + "examples/long-line-2km.toml", set);
}

const FeLine& line_of(const CatenaryLine& line) { return *line.fe(); }

TEST(MovingWindow, AWindowWithoutCutsIsTheWholeLine) {
  const CatenaryLine built = build_line(window_case(4, true).catenary);
  const FeLine& whole = line_of(built);
  const FeLine w = fe_window(whole, -kInf, kInf, 100.0);
  EXPECT_EQ(w.first_dof, 0);
  ASSERT_EQ(w.model.num_dofs, whole.model.num_dofs);
  ASSERT_EQ(w.model.droppers.size(), whole.model.droppers.size());
  EXPECT_EQ(w.model.dampers.size(), whole.model.dampers.size());  // no layer without a cut
  const int n = whole.model.num_dofs;
  const int b = whole.model.bandwidth;
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - b); j <= i; ++j) {
      ASSERT_EQ(w.model.wire_stiffness(i, j), whole.model.wire_stiffness(i, j));
      ASSERT_EQ(w.model.wire_mass(i, j), whole.model.wire_mass(i, j));
    }
  }
  EXPECT_EQ(w.statics.displacement, whole.statics.displacement);
}

TEST(MovingWindow, ACutHoldsTheNodesOnAndBeyondItAndKeepsTheBlockBetween) {
  const CatenaryLine built = build_line(window_case(6, true).catenary);
  const FeLine& whole = line_of(built);
  const double start = 110.0;  // span boundaries: nodes on both cuts
  const double end = 247.5;    // mid-span
  const FeLine w = fe_window(whole, start, end, 50.0);
  const std::vector<double>& x = whole.model.dof_position;
  const long inside = std::count_if(x.begin(), x.end(),
                                    [&](double p) { return p > start + 1e-6 && p < end - 1e-6; });
  ASSERT_EQ(w.model.num_dofs, inside);
  for (int i = 0; i < w.model.num_dofs; ++i) {
    EXPECT_EQ(w.model.dof_position[static_cast<size_t>(i)],
              x[static_cast<size_t>(i + w.first_dof)]);
  }
  const int b = whole.model.bandwidth;
  for (int i = 0; i < w.model.num_dofs; ++i) {
    for (int j = std::max(0, i - b); j <= i; ++j) {
      ASSERT_EQ(w.model.wire_stiffness(i, j),
                whole.model.wire_stiffness(i + w.first_dof, j + w.first_dof));
    }
  }
  // Every element keeps its free DOFs and holds those outside.
  for (size_t e = 0; e < w.model.elements.size(); ++e) {
    const FeElement& el = w.model.elements[e];
    for (size_t k = 0; k < 4; ++k) {
      const int dof = whole.model.elements[e].dofs[k];
      const bool free = dof >= 0 && x[static_cast<size_t>(dof)] > start + 1e-6 &&
                        x[static_cast<size_t>(dof)] < end - 1e-6;
      EXPECT_EQ(el.dofs[k], free ? dof - w.first_dof : -1);
    }
  }
  // The droppers kept are those between the cuts, in order, with their statics.
  for (size_t k = 0; k < w.model.droppers.size(); ++k) {
    const int origin = w.dropper_origin[k];
    EXPECT_GT(w.model.droppers[k].position, start);
    EXPECT_LT(w.model.droppers[k].position, end);
    EXPECT_EQ(w.statics.droppers[k].length,
              whole.statics.droppers[static_cast<size_t>(origin)].length);
  }
}

TEST(MovingWindow, EachAbsorbingLayerAddsTenImpedancesOfDamping) {
  // c(s) = 30 Z (1 - s/L)^2 / L per metre of wire integrates to 10 Z over a layer; the nodes'
  // shares make it a sum, exact to O(h / L) (h = 0.25 m, L = 100 m): 1 % tolerance.
  const CatenaryLine built = build_line(window_case(12, true).catenary);
  const FeLine& whole = line_of(built);
  const double layer = 100.0;
  const FeLine w = fe_window(whole, 110.0, 550.0, layer);
  for (size_t wire = 0; wire < w.model.wires.size(); ++wire) {
    const WireSpec& spec = w.model.catenary.wires[wire];
    const double impedance = std::sqrt(spec.tension * spec.linear_density);
    double low = 0.0;
    double high = 0.0;
    for (const FeDamper& d : w.model.dampers) {
      if (d.wire != static_cast<int>(wire)) continue;
      (d.position < 330.0 ? low : high) += d.coefficient;
    }
    EXPECT_NEAR(low, 10.0 * impedance, 0.01 * 10.0 * impedance) << spec.name;
    EXPECT_NEAR(high, 10.0 * impedance, 0.01 * 10.0 * impedance) << spec.name;
  }
}

// The 2 km example (36 spans); under AddressSanitizer, where it would take minutes, 18 spans.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kWindowRunSpans = 18;
#else
constexpr int kWindowRunSpans = 36;
#endif

TEST(MovingWindow, ARunMatchesTheWholeLineWithinOnePercentOfSigma) {
  // The window (about 850 m with both pantographs) moves every 50 m of travel. Tolerance, fixed
  // before the comparison: each statistic within 1 % of the whole line's standard deviation,
  // for both pantographs, over the two central spans.
  const CaseResult whole = run_case(window_case(kWindowRunSpans, true));
  const CaseResult windowed = run_case(window_case(kWindowRunSpans, false));
  EXPECT_EQ(whole.run_statistics.factorizations, 1);
  EXPECT_GT(windowed.run_statistics.factorizations, kWindowRunSpans / 2);
  // The summary names the window and its moves.
  const nlohmann::json summary =
      nlohmann::json::parse(summary_json(window_case(kWindowRunSpans, false), windowed));
  const nlohmann::json& window = summary["run"]["fe_moving_window"];
  EXPECT_EQ(window["ahead_m"], 350.0);
  EXPECT_EQ(window["behind_m"], 250.0);
  EXPECT_EQ(window["absorbing_m"], 100.0);
  EXPECT_EQ(window["moves"], windowed.run_statistics.factorizations - 1);
  EXPECT_TRUE(nlohmann::json::parse(summary_json(window_case(kWindowRunSpans, true),
                                                 whole))["run"]["fe_moving_window"]
                  .is_null());
  ASSERT_EQ(whole.statistics.size(), 2u);
  ASSERT_EQ(windowed.statistics.size(), 2u);
  for (size_t p = 0; p < 2; ++p) {
    const ContactStatistics& a = whole.statistics[p];
    const ContactStatistics& b = windowed.statistics[p];
    const double tol = 0.01 * a.std;
    EXPECT_GT(a.std, 10.0);
    EXPECT_NEAR(b.mean, a.mean, tol) << p;
    EXPECT_NEAR(b.std, a.std, tol) << p;
    EXPECT_NEAR(b.max, a.max, tol) << p;
    EXPECT_NEAR(b.min, a.min, tol) << p;
  }
}

TEST(MovingWindow, MarginsShorterThanTheLayerAreRefusedByName) {
  const auto error = [](std::vector<Override> set) {
    try {
      build_case_line(read_case(test::kCases + "examples/long-line-2km.toml", set));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string short_margin = error({{"catenary.fe.moving_window_behind_m", "60"}});
  EXPECT_NE(short_margin.find("catenary.fe.moving_window_behind_m"), std::string::npos)
      << short_margin;
  EXPECT_NE(short_margin.find("a moving window needs both margins at least as long as its "
                              "absorbing layer, catenary.fe.moving_window_absorbing_m = 100 m"),
            std::string::npos)
      << short_margin;
  EXPECT_EQ(test::key_of([] {
              build_case_line(read_case(test::kCases + "examples/long-line-2km.toml",
                                        {{"catenary.fe.moving_window_absorbing_m", "0"}}));
            }),
            "catenary.fe.moving_window_absorbing_m");
  EXPECT_EQ(test::key_of([] {
              build_case_line(read_case(test::kCases + "examples/long-line-2km.toml",
                                        {{"catenary.fe.moving_window_ahead_m", "-1"}}));
            }),
            "catenary.fe.moving_window_ahead_m");
}

TEST(MovingWindow, AConductorRailIsRefusedNamingTheWire) {
  std::string message = "no error";
  try {
    build_case_line(read_case(test::kCases + "examples/conductor-rail.toml",
                              {{"catenary.fe.moving_window_ahead_m", "200"},
                               {"catenary.fe.moving_window_behind_m", "200"}}));
  } catch (const InputError& e) {
    message = e.what();
    EXPECT_EQ(e.key(), "catenary.fe.moving_window_ahead_m");
  }
  EXPECT_NE(message.find("a moving window needs every wire under tension (its absorbing layers "
                         "are matched to sqrt(T rho)); wire \""),
            std::string::npos)
      << message;
}

TEST(MovingWindow, IsAnFeKeyThatTheModalMethodRefuses) {
  const std::string key = test::key_of([] {
    build_case_line(read_case(test::kCases + "thesis/proto1-200.toml",
                              {{"catenary.fe.moving_window_ahead_m", "300"}}));
  });
  EXPECT_EQ(key, "catenary.fe.moving_window_ahead_m");
}

}  // namespace
}  // namespace pantosim
