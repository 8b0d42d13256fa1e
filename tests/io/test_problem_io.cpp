#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "acyclic/core/files.hpp"

#include <filesystem>
#include <functional>

#include "acyclic/core/error.hpp"
#include "acyclic/guide/guide_planner.hpp"
#include "acyclic/io/problem_io.hpp"
#include "acyclic/reachability/reachability_checker.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/scene.hpp"
#include "support/error_of.hpp"
#include "support/external_data.hpp"

using namespace acyclic;

namespace {
const std::string kData = ACYCLIC_DATA_DIR;

// A problem text in the data/problems folder (so relative paths resolve like the shipped files).
std::string problemText(const std::string& extra, const std::string& start = "{root: {xyz: [0, 0, 0.6487]}}") {
  return "robot: ../robots/hrp2/hrp2.yaml\nscene: ../scenes/stairs.yaml\nstart: " + start +
         "\ngoal: {root: {xyz: [2.1, 0, 1.0987]}}\n" + extra;
}
const std::string kName = kData + "/problems/test_inline.yaml";

using acyclic::test::errorOf;  // support/error_of.hpp
}  // namespace

TEST(ProblemIo, ShippedStairsProblemLoads) {
  const Problem p = loadProblem(kData + "/problems/hrp2_stairs.yaml");
  EXPECT_EQ(p.name, "hrp2_stairs");
  EXPECT_EQ(p.robot->name, "hrp2");
  EXPECT_EQ(p.scene->size(), 7u);
  ASSERT_EQ(p.limbs.size(), 3u);
  EXPECT_EQ(p.robot->limbs[static_cast<std::size_t>(p.limbs[2])].name, "rarm");
  EXPECT_EQ(p.heuristics[static_cast<std::size_t>(p.robot->limbIndex("rarm"))], "efort");
  EXPECT_NEAR(p.start.position.z(), 0.6487, 1e-12);
  EXPECT_NEAR(p.goal.position.x(), 2.1, 1e-12);
  EXPECT_DOUBLE_EQ(p.parameters.scale, 1.2);
  EXPECT_NEAR(p.surfaceFilters.at("rleg").maxAngle, 30.0 * M_PI / 180.0, 1e-12);
  const ReachabilityRequest r = p.reachabilityRequest();
  ASSERT_EQ(r.requiredLimbs.size(), 2u);
  ASSERT_EQ(r.filters.size(), 4u);
  const GuideParameters g = p.guideParameters();
  EXPECT_NEAR(g.step, 0.7 * 0.15, 1e-12);
  EXPECT_TRUE(g.positionBounds.contains(p.start.position));
}

TEST(ProblemIo, DefaultsWhenKeysAreMissing) {
  const Problem p = loadProblemFromString(problemText(""), kName);
  EXPECT_EQ(p.name, "test_inline");
  EXPECT_EQ(p.limbs.size(), 4u);  // all limbs of the robot
  const ProblemParameters d;
  EXPECT_EQ(p.parameters.samples, d.samples);
  EXPECT_DOUBLE_EQ(p.parameters.friction, d.friction);
  EXPECT_EQ(p.parameters.seed, 0u);
  EXPECT_TRUE(p.requiredLimbs.empty());
}

TEST(ProblemIo, FullStartConfiguration) {
  const Problem p = loadProblemFromString(
      problemText(
          "", "{configuration: {posture: half_sitting, root: {xyz: [0.1, 0, 0.6487]}, joints: {RARM_JOINT0: -0.5}}}"),
      kName);
  ASSERT_TRUE(p.startConfiguration.has_value());
  EXPECT_NEAR(p.start.position.x(), 0.1, 1e-12);
  const auto& m = p.robot->model;
  EXPECT_DOUBLE_EQ(p.startConfiguration->q[m.joint(m.jointId("RARM_JOINT0")).idxQ], -0.5);
}

TEST(ProblemIo, ErrorsNameFileFieldAndExpectation) {
  const std::string f = kName;
  EXPECT_EQ(errorOf([&] {
              loadProblemFromString(problemText("paramters: {}\n"), f);
            }).rfind(f + ": paramters: unknown key", 0),
            0u);
  EXPECT_NE(errorOf([&] {
              loadProblemFromString(problemText("parameters: {step: 0}\n"), f);
            }).find("parameters.step (line 5): expected a number in (0.001, 10], got 0"),
            std::string::npos);
  EXPECT_NE(
      errorOf([&] { loadProblemFromString(problemText("parameters: {scale: 0.9}\n"), f); }).find("expected s >= 1"),
      std::string::npos);
  EXPECT_NE(errorOf([&] {
              loadProblemFromString(problemText("parameters: {friction: -1}\n"), f);
            }).find("parameters.friction"),
            std::string::npos);
  EXPECT_NE(
      errorOf([&] { loadProblemFromString(problemText("parameters: {seed: .nan}\n"), f); }).find("parameters.seed"),
      std::string::npos);
  EXPECT_NE(errorOf([&] {
              loadProblemFromString(problemText("limbs: [rleg, tail]\n"), f);
            }).find("limbs[1] (line 5): unknown limb 'tail' of robot hrp2 (limbs: rleg, lleg, rarm, larm)"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              loadProblemFromString(problemText("heuristics: {rleg: fastest}\n"), f);
            }).find("unknown heuristic 'fastest'"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              loadProblemFromString(problemText("", "{root: {xyz: [0, 0, 0.6], quaternion: [0, 0, 0, 0]}}"), f);
            }).find("start.root.quaternion"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              loadProblemFromString(problemText("bounds: {position: {min: [-1, -1, 0.5], max: [1, 1, 1]}}\n"), f);
            }).find("goal (line 4): root position (2.1, 0, 1.0987) is outside the bounds"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              loadProblemFromString("robot: ../robots/nope.yaml\nscene: ../scenes/stairs.yaml\nstart: {}\ngoal: {}\n",
                                    f);
            }).find("robot (line 1): robot description"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              loadProblemFromString("robot: ../robots/hrp2/hrp2.yaml\nstart: {root: {}}\ngoal: {root: {}}\n", f);
            }).find("give exactly one of 'scene'"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              loadProblemFromString(problemText("", "{configuration: {joints: {RLEG_JOINT3: 3.5}}}"), f);
            }).find("outside the joint limits"),
            std::string::npos);
}

TEST(ProblemIo, InlineObstacles) {
  const std::string text =
      "robot: ../robots/hyq/hyq.yaml\n"
      "obstacles:\n"
      "  - {name: ground, box: {size: [4, 4, 0.1]}, pose: {xyz: [0, 0, -0.05]}}\n"
      "start: {root: {xyz: [0, 0, 0.58]}}\n"
      "goal: {root: {xyz: [1, 0, 0.58]}}\n";
  const Problem p = loadProblemFromString(text, kName);
  EXPECT_EQ(p.scene->size(), 1u);
  EXPECT_TRUE(p.sceneFile.empty());
  EXPECT_EQ(p.robot->name, "hyq");
}

namespace {
// True when the problem file, its robot description or its scene names a package:// file.
bool namesAPackage(const std::string& problem) {
  const std::string text = readFile(problem);
  if (text.find("package://") != std::string::npos) return true;
  for (const char* key : {"\nrobot: ", "\nscene: "}) {
    const auto at = text.find(key);
    if (at == std::string::npos) continue;
    const auto begin = at + std::string(key).size();
    std::string file = text.substr(begin, text.find_first_of(" \n#", begin) - begin);
    const std::string path = resolveRelativeTo(problem, file);
    if (fileExists(path) && readFile(path).find("package://") != std::string::npos) return true;
  }
  return false;
}
}  // namespace

TEST(ProblemIo, EveryShippedProblemLoads) {
  // The example-robot-data robots and hpp-environments scenes come from the package search
  // path (ACYCLIC_EXTERNAL_DATA here); the problems that name a package:// file (in the problem,
  // its robot description or its scene) are skipped where that data is absent.
  const bool realData = acyclic::testing::useExternalPackages();
  int loaded = 0;
  for (const auto& e : std::filesystem::directory_iterator(kData + "/problems")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    if (!realData && namesAPackage(e.path().string())) {
      std::printf("skipped %s: %s\n", e.path().filename().c_str(), acyclic::testing::externalPackagesMissing().c_str());
      continue;
    }
    ++loaded;
    const Problem p = loadProblem(e.path().string());
    EXPECT_FALSE(p.scene->empty());
    EXPECT_TRUE(p.positionBounds.contains(p.start.position));
    EXPECT_TRUE(p.positionBounds.contains(p.goal.position));
  }
  EXPECT_GE(loaded, 10);  // the problems of the shipped robots and scenes load on a clone alone
}
