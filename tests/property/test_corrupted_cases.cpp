/// \file
/// Property test: a valid case with one value broken at random (negative, zero, wrong type,
/// unknown key, a position off the line) always fails with an InputError whose message names
/// the broken key; never another exception, never a case that reads and checks as valid.
/// The command-line side (exit code 2, nothing written) is tests/cli/test_hardening.cpp.

#include <random>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "pantosim/case/case.hpp"
#include "pantosim/error.hpp"
#include "pantosim/study/run_case.hpp"
#include "property/corrupted_case.hpp"

namespace {

using namespace pantosim;

constexpr unsigned kCorruptionSeed = 7031;
constexpr int kCorruptionTrials = 60;

TEST(PropertyCases, TheBaseCaseIsValid) {
  const std::string text = test::case_text(test::base_case_tables());
  const Case c = parse_case(text, "base.toml", ".");
  EXPECT_NO_THROW(check_case(c)) << text;
}

TEST(PropertyCases, OneBrokenValueIsAnInputErrorNamingItsKey) {
  for (int trial = 0; trial < kCorruptionTrials; ++trial) {
    const unsigned seed = kCorruptionSeed + static_cast<unsigned>(trial);
    std::mt19937 rng(seed);
    const test::CorruptedCase bad = test::corrupt_case(rng);
    const std::string note = fmt::format("seed {} ({}):\n{}", seed, bad.what, bad.text);
    try {
      const Case c = parse_case(bad.text, "bad.toml", ".");
      check_case(c);
      ADD_FAILURE() << "accepted; " << note;
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(bad.key), std::string::npos)
          << "the message does not name " << bad.key << ": " << message << "\n"
          << note;
      EXPECT_NE(message.find("bad.toml"), std::string::npos) << message;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what() << "\n" << note;
    }
  }
}

}  // namespace
