// The case files in cases/ and the built-in default: every file loads, the thesis files hold the
// thesis tables, the built-in texts are the files, and a resolved case reads back unchanged.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>

#include "pantosim/case/case.hpp"
#include "pantosim/error.hpp"
#include "support/source_tree.hpp"

namespace pantosim {
namespace {

namespace fs = std::filesystem;

const fs::path kCaseTree = test::kCases;  // the same tree, as a path

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Writes every field of a spec as "path = value" lines, through visit_fields, so that two
/// specs can be compared whole (NaN equal to NaN, every digit kept).
class Dump {
 public:
  explicit Dump(std::string prefix = {}) : prefix_(std::move(prefix)) {}

  template <class T>
  void field(std::string_view key, T& value, std::string_view, double = 1.0) {
    out_ += prefix_ + std::string(key) + " = ";
    if constexpr (std::is_same_v<T, std::vector<double>> ||
                  std::is_same_v<T, std::vector<std::string>>) {
      for (const auto& v : value) out_ += fmt::format("{} ", v);
    } else {
      out_ += fmt::format("{}", value);
    }
    out_ += "\n";
  }
  template <class T>
  void table(std::string_view key, T& value) {
    Dump inner(prefix_ + std::string(key) + ".");
    visit_fields(inner, value);
    out_ += inner.out_;
  }
  template <class T>
  void tables(std::string_view key, std::vector<T>& values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      Dump inner(fmt::format("{}{}[{}].", prefix_, key, i));
      visit_fields(inner, values[i]);
      out_ += inner.out_;
    }
  }
  const std::string& text() const { return out_; }

 private:
  std::string prefix_;
  std::string out_;
};

template <class Spec>
std::string dump(Spec spec, const std::string& name) {
  Dump d;
  d.table(name, spec);
  return d.text();
}

/// The specs of a case as text.
std::string dump(const Case& c) {
  std::string text = dump(c.catenary, "catenary");
  for (std::size_t i = 0; i < c.pantographs.size(); ++i) {
    text += dump(c.pantographs[i], fmt::format("pantographs[{}]", i));
  }
  return text + dump(c.run, "run");
}

// ---- the built-in default ------------------------------------------------------------------

TEST(BuiltinCase, TextsAreTheFilesInCasesThesis) {
  const auto files = builtin_case_files();
  ASSERT_FALSE(files.empty());
  EXPECT_EQ(files.front().name, "proto1-200.toml");
  for (const BuiltinCaseFile& file : files) {
    const fs::path path = kCaseTree / "thesis" / file.name;
    ASSERT_TRUE(fs::exists(path)) << path;
    EXPECT_EQ(std::string(file.text), read_text(path))
        << "src/io/case_builtin.cpp has drifted from " << path << "; paste the file's text there";
  }
}

TEST(BuiltinCase, DefaultCaseIsProto1At200) {
  const Case builtin = default_case();
  const Case file = read_case(kCaseTree / "thesis" / "proto1-200.toml");
  EXPECT_EQ(dump(builtin), dump(file));
  EXPECT_EQ(builtin.source, "<built-in default>");

  // Locations name the built-in file a key came from.
  EXPECT_EQ(builtin.locations.at("catenary.wires[1].tension_n").file,
            "<built-in default>/baseline-copper.toml");
  EXPECT_EQ(builtin.locations.at("catenary.wires[1].tension_n").line,
            file.locations.at("catenary.wires[1].tension_n").line);

  // With overrides too.
  const std::vector<Override> overrides{{"run.speed_kmh", "180"},
                                        {"catenary.wires[0].tension_n", "2e4"}};
  EXPECT_EQ(dump(default_case(overrides)),
            dump(read_case(kCaseTree / "thesis" / "proto1-200.toml", overrides)));
}

// ---- the thesis data -----------------------------------------------------------------------

TEST(ThesisCases, BaselineCopperAndPrototype1HoldTables41And42) {
  const Case c = read_case(kCaseTree / "thesis" / "proto1-200.toml");
  const CatenarySpec& cat = c.catenary;
  EXPECT_EQ(cat.method, "modal");
  EXPECT_EQ(cat.spans.count, 3);
  EXPECT_DOUBLE_EQ(cat.spans.length, 76.2);
  ASSERT_EQ(cat.wires.size(), 2u);
  EXPECT_EQ(cat.wires[0].name, "messenger");
  EXPECT_DOUBLE_EQ(cat.wires[0].tension, 24000.0);
  EXPECT_DOUBLE_EQ(cat.wires[0].linear_density, 1.786);
  EXPECT_DOUBLE_EQ(cat.wires[0].bending_stiffness, 861.2);
  EXPECT_EQ(cat.wires[1].name, "contact");
  EXPECT_DOUBLE_EQ(cat.wires[1].tension, 28000.0);
  EXPECT_DOUBLE_EQ(cat.wires[1].linear_density, 2.378);
  EXPECT_DOUBLE_EQ(cat.wires[1].bending_stiffness, 2584.0);
  EXPECT_EQ(cat.contact_wire, "contact");
  ASSERT_EQ(cat.supports.size(), 1u);
  EXPECT_EQ(cat.supports[0].wire, "messenger");
  EXPECT_DOUBLE_EQ(cat.supports[0].stiffness, 17.51e6);
  EXPECT_TRUE(cat.supports[0].placement.span_boundaries);
  ASSERT_EQ(cat.droppers.size(), 1u);
  EXPECT_DOUBLE_EQ(cat.droppers[0].stiffness, 43.775e6);
  EXPECT_EQ(cat.droppers[0].placement.per_span, 6);
  EXPECT_FALSE(cat.droppers[0].placement.span_boundaries);
  EXPECT_EQ(cat.modal.sine_terms, 20);
  EXPECT_EQ(cat.modal.num_modes, 20);
  EXPECT_DOUBLE_EQ(cat.modal.damping_ratio, 0.02);

  // Prototype #1 as the library's preset (both from thesis Table 4.2).
  ASSERT_EQ(c.pantographs.size(), 1u);
  EXPECT_EQ(dump(c.pantographs[0], "p"), dump(thesis_prototype_1(), "p"));

  EXPECT_DOUBLE_EQ(c.run.speed, 200.0 / 3.6);
  EXPECT_DOUBLE_EQ(c.run.time_step, 1e-3);
  EXPECT_DOUBLE_EQ(c.run.snapshot_interval, 0.1);
  EXPECT_DOUBLE_EQ(c.run.window.x_min, 0.0);
  EXPECT_DOUBLE_EQ(c.run.window.x_max, 200.0);
}

TEST(ThesisCases, VariantsDifferFromTheBaselineOnlyWhereTheThesisSays) {
  const Case base = read_case(kCaseTree / "thesis" / "proto2-200.toml");
  EXPECT_EQ(dump(base.pantographs[0], "p"), dump(thesis_prototype_2(), "p"));  // Table 4.3

  // Table 4.5: tensions 9830 N and 11470 N.
  Case low = read_case(kCaseTree / "thesis" / "low-wave-speed-proto2-200.toml");
  EXPECT_DOUBLE_EQ(low.catenary.wires[0].tension, 9830.0);
  EXPECT_DOUBLE_EQ(low.catenary.wires[1].tension, 11470.0);
  low.catenary.name = base.catenary.name;
  low.catenary.wires[0].tension = base.catenary.wires[0].tension;
  low.catenary.wires[1].tension = base.catenary.wires[1].tension;
  EXPECT_EQ(dump(low), dump(base));

  // Table 4.6: densities 0.90 / 1.19 kg/m, EI 1604 / 4743 N m^2.
  Case al = read_case(kCaseTree / "thesis" / "aluminium-proto2-200.toml");
  EXPECT_DOUBLE_EQ(al.catenary.wires[0].linear_density, 0.90);
  EXPECT_DOUBLE_EQ(al.catenary.wires[1].linear_density, 1.19);
  EXPECT_DOUBLE_EQ(al.catenary.wires[0].bending_stiffness, 1604.0);
  EXPECT_DOUBLE_EQ(al.catenary.wires[1].bending_stiffness, 4743.0);
  al.catenary.name = base.catenary.name;
  for (int i = 0; i < 2; ++i) {
    al.catenary.wires[i].linear_density = base.catenary.wires[i].linear_density;
    al.catenary.wires[i].bending_stiffness = base.catenary.wires[i].bending_stiffness;
  }
  EXPECT_EQ(dump(al), dump(base));

  // 225 km/h: the same as Prototype #1 at 200 km/h without the snapshots.
  Case fast = read_case(kCaseTree / "thesis" / "proto1-225.toml");
  EXPECT_DOUBLE_EQ(fast.run.speed, 225.0 / 3.6);
  Case slow = read_case(kCaseTree / "thesis" / "proto1-200.toml");
  fast.run.speed = slow.run.speed;
  slow.run.snapshot_interval = 0.0;
  EXPECT_EQ(dump(fast), dump(slow));
}

// ---- every file in cases/ ------------------------------------------------------------------

/// Each file is a case, a pantograph file (top-level [pantograph]) or a fragment to include
/// (a catenary alone). Cases must read; the others must read inside a case.
TEST(CaseFilesInTree, EveryFileLoadsAndItsResolvedTextReadsBack) {
  std::set<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(kCaseTree)) {
    // reference.toml is the thesis's published numbers (io/reference.hpp), not a case.
    if (entry.path().filename() == "reference.toml") continue;
    // study.toml defines the standards study (python/pantosim/standards_study.py), not a case.
    if (entry.path().filename() == "study.toml") continue;
    if (entry.is_regular_file() && entry.path().extension() == ".toml") files.insert(entry.path());
  }
  ASSERT_GE(files.size(), 13u);
  const fs::path pantograph = kCaseTree / "thesis" / "prototype-1.toml";
  const fs::path catenary = kCaseTree / "thesis" / "baseline-copper.toml";
  int num_cases = 0;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const std::string text = read_text(file);
    const bool is_pantograph = text.find("\n[pantograph]") != std::string::npos ||
                               file.parent_path().filename() == "pantographs";
    Case c;
    try {
      if (is_pantograph) {
        c = parse_case(fmt::format("include = ['{}']\n[[pantographs]]\nfile = '{}'\n",
                                   catenary.generic_string(), file.generic_string()),
                       "<test>", ".");
      } else {
        c = read_case(file);
        ++num_cases;
      }
    } catch (const InputError& e) {
      if (is_pantograph || e.key() != "pantographs") {
        ADD_FAILURE() << e.what();
        continue;
      }
      // A catenary fragment: add a pantograph.
      c = parse_case(fmt::format("include = ['{}']\n[[pantographs]]\nfile = '{}'\n",
                                 file.generic_string(), pantograph.generic_string()),
                     "<test>", ".");
    }
    EXPECT_FALSE(c.pantographs.empty());
    EXPECT_FALSE(c.catenary.wires.empty());
    const Case again = parse_case(c.resolved_toml, "<resolved>", ".");
    EXPECT_EQ(dump(again), dump(c)) << c.resolved_toml;
  }
  EXPECT_GE(num_cases, 8);
}

TEST(CaseFilesInTree, ExamplesHoldWhatTheirNamesSay) {
  const Case two = read_case(kCaseTree / "examples" / "two-pantographs.toml");
  ASSERT_EQ(two.pantographs.size(), 2u);
  EXPECT_DOUBLE_EQ(two.pantographs[0].offset, 0.0);
  EXPECT_DOUBLE_EQ(two.pantographs[1].offset, 60.0);
  for (PantographSpec p : two.pantographs) {
    p.name = thesis_prototype_2().name;
    p.offset = 0.0;
    EXPECT_EQ(dump(p, "p"), dump(thesis_prototype_2(), "p"));
  }
  EXPECT_DOUBLE_EQ(two.run.speed, 200.0 / 3.6);

  const Case trolley = read_case(kCaseTree / "examples" / "trolley-wire.toml");
  EXPECT_EQ(trolley.catenary.wires.size(), 1u);
  EXPECT_EQ(trolley.catenary.supports.size(), 1u);
  EXPECT_TRUE(trolley.catenary.droppers.empty());
  EXPECT_EQ(trolley.pantographs.size(), 1u);

  const Case compound = read_case(kCaseTree / "examples" / "compound.toml");
  ASSERT_EQ(compound.catenary.wires.size(), 3u);
  EXPECT_EQ(compound.catenary.wires[1].name, "auxiliary");
  EXPECT_EQ(compound.catenary.droppers.size(), 2u);
}

}  // namespace
}  // namespace pantosim
