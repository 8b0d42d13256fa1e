#pragma once
// Shared helpers of the robot tests.
#include <functional>
#include <string>

#include "acyclic/core/error.hpp"
#include "support/error_of.hpp"

namespace acyclic::test {

inline std::string robotData(const std::string& rel) { return std::string(ACYCLIC_TEST_DATA_DIR) + "/robots/" + rel; }
inline std::string dataDir(const std::string& rel) { return std::string(ACYCLIC_DATA_DIR) + "/robots/" + rel; }

}  // namespace acyclic::test
