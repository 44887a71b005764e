#pragma once
/// \file
/// Helpers for tests of bad input, shared by several test files (one definition each: the test
/// target is a unity build).

#include <functional>
#include <string>

#include "pantosim/error.hpp"

namespace pantosim::test {

/// The key of the InputError that `f` throws, or "no error" when it throws none (not "", so
/// that an error with an empty key cannot pass for none).
inline std::string key_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.key();
  }
  return "no error";
}

}  // namespace pantosim::test
