// Keys that one catenary method reads are refused under the other (visit_fields()'s fe_only()
// and modal_only() tags), with the key, the value, the file and line and catenary.method;
// shared_methods lets a catenary written for both carry them.

#include <gtest/gtest.h>

#include <string>

#include "pantosim/case/case.hpp"
#include "pantosim/error.hpp"

namespace pantosim {
namespace {

/// A two-wire modal catenary with one pantograph; `extra_catenary` goes into [catenary] before
/// the wires (line 6 on), `extra_wire` into the contact wire's table (line 17 on), `tail` last.
std::string case_text(const std::string& method, const std::string& extra_catenary = "",
                      const std::string& extra_wire = "", const std::string& tail = "") {
  return "description = \"test\"\n"  // 1
         "\n"                        // 2
         "[catenary]\n"              // 3
         "method = \"" +
         method +
         "\"\n"                            // 4
         "contact_wire = \"contact\"\n" +  // 5
         extra_catenary +                  //
         "[catenary.spans]\n"
         "count = 3\n"
         "length_m = 50.0\n"
         "[[catenary.wires]]\n"
         "name = \"messenger\"\n"
         "tension_n = 16000.0\n"
         "linear_density_kg_m = 1.08\n"
         "[[catenary.wires]]\n"
         "name = \"contact\"\n"
         "tension_n = 22000.0\n"
         "linear_density_kg_m = 1.35\n" +
         extra_wire +
         "[[catenary.supports]]\n"
         "wire = \"messenger\"\n"
         "stiffness_n_m = 5.0e5\n"
         "[[catenary.droppers]]\n"
         "upper_wire = \"messenger\"\n"
         "lower_wire = \"contact\"\n"
         "stiffness_n_m = 2.0e5\n"
         "per_span = 5\n" +
         tail +
         "[[pantographs]]\n"
         "static_uplift_n = 90.0\n"
         "contact_stiffness_n_m = 50000.0\n"
         "[[pantographs.stages]]\n"
         "mass_kg = 10.0\n"
         "damping_n_s_m = 50.0\n"
         "[run]\n"
         "speed_kmh = 200.0\n";
}

std::string error_text(const std::string& text) {
  try {
    parse_case(text, "line.toml", ".");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MethodKeys, AnFeOnlyWireKeyUnderTheModalMethodIsAnErrorWithItsLine) {
  EXPECT_EQ(error_text(case_text("modal", "", "height_m = 1.2\n")),
            "line.toml:17: catenary.wires[1].height_m = 1.2: read by catenary.method = \"fe\" "
            "only, and this catenary has method = \"modal\" (line.toml:4); remove the key, or "
            "write catenary.shared_methods = [\"modal\", \"fe\"] if the catenary is shared "
            "between the methods on purpose");
}

TEST(MethodKeys, TheDefaultMethodIsNamedAsTheDefault) {
  const std::string written = case_text("modal", "", "height_m = 1.2\n");
  const std::size_t at = written.find("method = \"modal\"");
  const std::string text = written.substr(0, at) + written.substr(at + 16);  // same lines
  EXPECT_NE(error_text(text).find("this catenary has method = \"modal\" (the default)"),
            std::string::npos)
      << error_text(text);
}

TEST(MethodKeys, FeOnlyTablesAndDropperKeysUnderTheModalMethodAreErrors) {
  EXPECT_NE(error_text(case_text("modal", "", "", "[catenary.fe]\npresag_m = 0.05\n"))
                .find("catenary.fe.presag_m = 0.05: read by catenary.method = \"fe\" only"),
            std::string::npos);
  EXPECT_NE(error_text(case_text("modal", "", "",
                                 "[[catenary.droppers]]\nupper_wire = "
                                 "\"messenger\"\nlower_wire = \"contact\"\n"
                                 "stiffness_n_m = 1e5\nper_span = 2\nslack = true\n"))
                .find("catenary.droppers[1].slack = true: read by catenary.method = \"fe\" only"),
            std::string::npos);
}

TEST(MethodKeys, ModalKeysUnderTheFeMethodAreErrors) {
  EXPECT_EQ(error_text(case_text("fe", "", "", "[catenary.modal]\nsine_terms = 20\n")),
            "line.toml:26: catenary.modal.sine_terms = 20: read by catenary.method = \"modal\" "
            "only, and this catenary has method = \"fe\" (line.toml:4); remove the key, or write "
            "catenary.shared_methods = [\"modal\", \"fe\"] if the catenary is shared between the "
            "methods on purpose");
}

TEST(MethodKeys, AnOverrideOfTheMethodIsCheckedToo) {
  const std::string text = case_text("modal", "", "", "[catenary.modal]\nsine_terms = 20\n");
  try {
    parse_case(text, "line.toml", ".", {{"catenary.method", "fe"}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "catenary.modal.sine_terms");
    EXPECT_NE(std::string(e.what()).find("method = \"fe\" (<command line>)"), std::string::npos)
        << e.what();
  }
}

TEST(MethodKeys, ASharedCatenaryCarriesTheKeysOfBothMethods) {
  const std::string shared = "shared_methods = [\"modal\", \"fe\"]\n";
  const std::string text =
      case_text("modal", shared, "height_m = 0.0\n", "[catenary.fe]\npresag_m = 0.05\n");
  const Case modal = parse_case(text, "line.toml", ".");
  EXPECT_EQ(modal.catenary.fe.presag, 0.05);  // read, and ignored by the modal method
  const Case fe = parse_case(case_text("fe", shared, "", "[catenary.modal]\nsine_terms = 20\n"),
                             "line.toml", ".");
  EXPECT_EQ(fe.catenary.modal.sine_terms, 20);
}

TEST(MethodKeys, KeysEveryMethodReadsAreAcceptedByBoth) {
  EXPECT_NO_THROW(parse_case(case_text("modal"), "line.toml", "."));
  EXPECT_NO_THROW(parse_case(case_text("fe"), "line.toml", "."));
}

}  // namespace
}  // namespace pantosim
