// build_catenary(): layout expansion and every bad-input path, each naming its case key.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pantosim/catenary/catenary_model.hpp"
#include "pantosim/catenary/fe_model.hpp"
#include "pantosim/error.hpp"
#include "support/thesis_specs.hpp"

namespace pantosim {
namespace {

// The key of the InputError that building `spec` throws ("" if none).
std::string error_key(const CatenarySpec& spec) {
  try {
    build_catenary(spec);
  } catch (const InputError& e) {
    return e.key();
  }
  return "";
}

TEST(BuildCatenary, ThesisLayoutHasTowersAtSpanBoundariesAndUniformDroppers) {
  const CatenaryModel model = build_catenary(test::thesis_baseline());
  EXPECT_DOUBLE_EQ(model.length, 228.6);
  ASSERT_EQ(model.supports.size(), 2u);
  EXPECT_DOUBLE_EQ(model.supports[0].position, 76.2);
  EXPECT_DOUBLE_EQ(model.supports[1].position, 152.4);
  EXPECT_EQ(model.supports[0].wire_b, -1);
  ASSERT_EQ(model.droppers.size(), 18u);
  EXPECT_NEAR(model.droppers[0].position, 6.35, 1e-12);   // half a dropper spacing in
  EXPECT_NEAR(model.droppers[1].position, 19.05, 1e-12);  // spacing span / 6 = 12.7 m
  EXPECT_NEAR(model.droppers[17].position, 222.25, 1e-12);
  EXPECT_EQ(model.contact_wire, 1);  // the last wire by default
  EXPECT_NEAR(model.contact_wave_speed(), std::sqrt(28000.0 / 2.378), 1e-12);
}

TEST(BuildCatenary, SpanListAndExplicitOffsetsAndPositions) {
  CatenarySpec spec = test::thesis_baseline();
  spec.spans = {};
  spec.spans.lengths = {50.0, 60.0, 70.0};
  spec.droppers[0].placement = {};
  spec.droppers[0].placement.span_offsets = {5.0, 25.0};
  const CatenaryModel model = build_catenary(spec);
  EXPECT_DOUBLE_EQ(model.length, 180.0);
  ASSERT_EQ(model.droppers.size(), 6u);
  EXPECT_DOUBLE_EQ(model.droppers[2].position, 55.0);
  EXPECT_DOUBLE_EQ(model.supports[1].position, 110.0);
  spec.droppers[0].placement = {};
  spec.droppers[0].placement.positions = {1.0, 2.0};
  EXPECT_EQ(build_catenary(spec).droppers.size(), 2u);
}

TEST(BuildCatenary, NonPositiveWirePropertiesNameTheirKey) {
  CatenarySpec spec = test::thesis_baseline();
  spec.wires[1].tension = -28000.0;
  EXPECT_EQ(error_key(spec), "catenary.wires[1].tension_n");
  spec = test::thesis_baseline();
  spec.wires[0].linear_density = 0.0;
  EXPECT_EQ(error_key(spec), "catenary.wires[0].linear_density_kg_m");
  spec = test::thesis_baseline();
  spec.wires[0].bending_stiffness = -1.0;
  EXPECT_EQ(error_key(spec), "catenary.wires[0].bending_stiffness_n_m2");
  spec = test::thesis_baseline();
  spec.wires[1].name = "messenger";
  EXPECT_EQ(error_key(spec), "catenary.wires[1].name");
}

TEST(BuildCatenary, PointElementsAreChecked) {
  CatenarySpec spec = test::thesis_baseline();
  spec.droppers[0].lower_wire = "auxiliary";
  EXPECT_EQ(error_key(spec), "catenary.droppers[0].lower_wire");
  spec = test::thesis_baseline();
  spec.supports[0].stiffness = 0.0;
  EXPECT_EQ(error_key(spec), "catenary.supports[0].stiffness_n_m");
  spec = test::thesis_baseline();
  spec.droppers[0].placement.positions = {10.0};  // two placements at once
  EXPECT_EQ(error_key(spec), "catenary.droppers[0]");
  spec = test::thesis_baseline();
  spec.droppers[0].placement = {};
  spec.droppers[0].placement.positions = {10.0, 300.0};
  EXPECT_EQ(error_key(spec), "catenary.droppers[0].positions_m[1]");
  spec.droppers[0].placement.positions = {20.0, 10.0};
  EXPECT_EQ(error_key(spec), "catenary.droppers[0].positions_m[1]");
  spec.droppers[0].placement = {};
  spec.droppers[0].placement.span_offsets = {80.0};
  EXPECT_EQ(error_key(spec), "catenary.droppers[0].span_offsets_m[0]");
  spec = test::thesis_baseline();
  PointMassSpec m;
  m.wire = "contact";
  m.mass = -1.0;
  m.placement.per_span = 1;
  spec.point_masses = {m};
  EXPECT_EQ(error_key(spec), "catenary.point_masses[0].mass_kg");
}

TEST(BuildCatenary, SpansAndDiscretisationAreChecked) {
  CatenarySpec spec = test::thesis_baseline();
  spec.spans.lengths = {10.0};  // both ways at once
  EXPECT_EQ(error_key(spec), "catenary.spans");
  spec = test::thesis_baseline();
  spec.spans.length = -76.2;
  EXPECT_EQ(error_key(spec), "catenary.spans.length_m");
  spec = test::thesis_baseline();
  spec.modal.sine_terms = -1;  // 0 is valid: M chosen from the line
  EXPECT_EQ(error_key(spec), "catenary.modal.sine_terms");
  spec = test::thesis_baseline();
  spec.modal.num_modes = 41;
  EXPECT_EQ(error_key(spec), "catenary.modal.num_modes");
  spec = test::thesis_baseline();
  spec.modal.damping_ratio = 1.5;
  EXPECT_EQ(error_key(spec), "catenary.modal.damping_ratio");
  spec = test::thesis_baseline();
  spec.wires.clear();
  EXPECT_EQ(error_key(spec), "catenary.wires");
  spec = test::thesis_baseline();
  spec.contact_wire = "trolley";
  EXPECT_EQ(error_key(spec), "catenary.contact_wire");
}

// The size caps (catenary_spec.hpp) refuse an oversized line by the key that makes it large,
// counted before anything of that size is made: each case below would otherwise take gigabytes
// or minutes (the 3e10-term irregularity about ten).
TEST(BuildCatenary, OversizedLinesAreRefusedByTheKeyThatMakesThemLarge) {
  CatenarySpec spec = test::thesis_baseline();
  spec.spans.count = kMaxSpans + 1;
  EXPECT_EQ(error_key(spec), "catenary.spans.count");
  spec = test::thesis_baseline();
  spec.spans = {};
  spec.spans.lengths.assign(static_cast<size_t>(kMaxSpans) + 1, 50.0);
  EXPECT_EQ(error_key(spec), "catenary.spans.lengths_m");

  // One family placing more than the cap (1000 per span on 10000 spans), then three families
  // within it one by one but over it together.
  spec = test::thesis_baseline();
  spec.spans.count = kMaxSpans;
  spec.droppers[0].placement.per_span = 1000;
  EXPECT_EQ(error_key(spec), "catenary.droppers[0]");
  spec.droppers[0].placement.per_span = static_cast<int>(kMaxPointElements / kMaxSpans);
  PointMassSpec clamps{"contact", 0.2, {}};
  clamps.placement.per_span = 1;
  spec.point_masses = {clamps};
  EXPECT_EQ(error_key(spec), "catenary");

  // A random irregularity: a wavelength giving more harmonics than an int holds, and one whose
  // table would sum 3e10 sine terms (22860 harmonics at 1.5e6 samples on 2286 m).
  spec = test::thesis_baseline();
  IrregularitySpec rough;
  rough.rms = 1e-3;
  rough.min_wavelength = 1e-9;
  spec.irregularities = {rough};
  EXPECT_EQ(error_key(spec), "catenary.irregularities[0].min_wavelength_m");
  spec.irregularities[0].min_wavelength = 0.1;
  spec.spans.count = 30;
  EXPECT_EQ(error_key(spec), "catenary.irregularities[0].min_wavelength_m");
  spec.spans.count = 3;  // 228.6 m at 1 m: 224 harmonics at 14631 samples, within the caps
  spec.irregularities[0].min_wavelength = 1.0;
  EXPECT_EQ(error_key(spec), "");

  // An FE mesh of 1.1e8 nodes (55 km of two wires at 1 mm).
  spec = test::slack_dropper_span();
  spec.spans = {};
  spec.spans.count = 1000;
  spec.spans.length = 55.0;
  spec.fe.element_length = 1e-3;
  try {
    build_fe_model(spec);
    ADD_FAILURE() << "a mesh of 1.1e8 nodes was built";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "catenary.fe.element_length_m");
    EXPECT_NE(std::string(e.what()).find("at most 8000000 nodes"), std::string::npos) << e.what();
  }
}

TEST(BuildCatenary, ErrorMessageCarriesValueAndWhatIsValid) {
  CatenarySpec spec = test::thesis_baseline();
  spec.wires[1].tension = -5.0;
  try {
    build_catenary(spec);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.value(), "-5");
    EXPECT_NE(std::string(e.what()).find("> 0"), std::string::npos) << e.what();
    InputError located = e;
    located.set_location("case.toml", 12);
    EXPECT_EQ(
        std::string(located.what()).rfind("case.toml:12: catenary.wires[1].tension_n = -5", 0), 0u)
        << located.what();
  }
}

}  // namespace
}  // namespace pantosim
