#pragma once
// The error-message helper of the tests that check what bad input reports.
#include <string>
#include <utility>

#include "acyclic/core/error.hpp"

namespace acyclic::test {

/// The message (what()) of the InputError that `f()` throws, or "(no InputError)" when it
/// throws none (other exceptions propagate, failing the test).
template <typename F>
std::string errorOf(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace acyclic::test
