#pragma once
/// \file
/// Paths into the source tree (PANTOSIM_SOURCE_DIR, set by tests/CMakeLists.txt) and constants
/// several test files share. One definition each: the test targets are unity builds, where two
/// files' helpers of one name would collide. Header-only and free of the library, so that the
/// command-line tests can use it too.

#include <numbers>
#include <string>

namespace pantosim::test {

inline const std::string kSourceDir = PANTOSIM_SOURCE_DIR;
/// The case tree, with its trailing slash: kCases + "thesis/proto1-200.toml".
inline const std::string kCases = kSourceDir + "/cases/";
/// The built-in default case, as a file.
inline const std::string kProto1 = kCases + "thesis/proto1-200.toml";

inline constexpr double kPi = std::numbers::pi;

}  // namespace pantosim::test
