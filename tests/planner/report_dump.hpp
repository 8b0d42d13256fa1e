#pragma once
// A verify report as text, for the failure messages of tests that check plans.
#include <string>

#include "acyclic/planner/verify.hpp"

namespace acyclic::test {

inline std::string dump(const VerifyReport& r) {
  std::string out;
  for (const auto& v : r.violations) out += "[" + std::to_string(v.state) + " " + v.check + "] " + v.message + "\n";
  return out;
}

}  // namespace acyclic::test
