// The data the repository does not ship (docs/testing.md, "External data"): the public
// example-robot-data and hpp-environments packages and the peer's equilibrium reference cases.
// Tests find it through one variable, ACYCLIC_EXTERNAL_DATA, a folder laid out as
//   robots/example-robot-data/   scenes/hpp-environments/   equilibrium/cases.json
// or, for the two packages, through the package search path already set (ROS_PACKAGE_PATH, ...).
// Where it is absent the tests that need it skip with one line naming what is missing.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include "acyclic/core/files.hpp"

namespace acyclic::testing {

/// The folder named by ACYCLIC_EXTERNAL_DATA; empty when unset or empty.
inline std::string externalDataDir() {
  const char* env = std::getenv("ACYCLIC_EXTERNAL_DATA");
  return env ? std::string(env) : std::string();
}

/// `relative` under ACYCLIC_EXTERNAL_DATA when it exists there; empty otherwise.
inline std::string externalFile(const std::string& relative) {
  const std::string dir = externalDataDir();
  if (dir.empty()) return {};
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::path(dir) / relative;
  return std::filesystem::exists(p, ec) ? p.string() : std::string();
}

/// A marker file of each external package (resolved on the package search path).
inline constexpr const char* kRobotsMarker =
    "package://example-robot-data/robots/hyq_description/robots/hyq_no_sensors.urdf";
inline constexpr const char* kScenesMarker = "package://hpp-environments/meshes/multicontact/darpareduced.stl";

/// Makes example-robot-data and hpp-environments resolvable by package:// URIs: prepends
/// ACYCLIC_EXTERNAL_DATA's robots/ and scenes/ to ROS_PACKAGE_PATH (when they are there) and
/// checks that both packages resolve. False when either is missing.
inline bool useExternalPackages() {
  const std::string robots = externalFile("robots/example-robot-data");
  const std::string scenes = externalFile("scenes/hpp-environments");
  std::string path;
  if (!robots.empty()) path += std::filesystem::path(robots).parent_path().string();
  if (!scenes.empty()) path += (path.empty() ? "" : ":") + std::filesystem::path(scenes).parent_path().string();
  if (!path.empty()) {
    const char* old = std::getenv("ROS_PACKAGE_PATH");
    const std::string oldPath = old ? old : "";
    if (oldPath.rfind(path, 0) != 0)
      setenv("ROS_PACKAGE_PATH", (oldPath.empty() ? path : path + ":" + oldPath).c_str(), 1);
  }
  return !findPackageFile(kRobotsMarker, {}).empty() && !findPackageFile(kScenesMarker, {}).empty();
}

/// The one line a test skipped for want of the external packages prints.
inline std::string externalPackagesMissing() {
  return "example-robot-data / hpp-environments not found (set ACYCLIC_EXTERNAL_DATA, docs/testing.md)";
}

}  // namespace acyclic::testing

/// Skips the current test unless the external packages resolve.
#define ACYCLIC_REQUIRE_EXTERNAL_PACKAGES() \
  if (!acyclic::testing::useExternalPackages()) GTEST_SKIP() << acyclic::testing::externalPackagesMissing()
