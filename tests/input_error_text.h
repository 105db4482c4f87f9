#pragma once
/// \file Test helper: what a refused input says.

#include "geometry/input_error.h"

#include <functional>
#include <string>

namespace clm::test {

/// "field: rule" of the InputError the call throws, or "(no error)".
inline std::string error_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.field() + ": " + e.rule();
  }
  return "(no error)";
}

}  // namespace clm::test
