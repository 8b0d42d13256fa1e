#include <gtest/gtest.h>

#include "guide/guide_test_scenes.hpp"

using namespace acyclic;
using namespace acyclic::testing;

namespace {
const RobotVolumes& hrp2() {
  static const RobotVolumes r = makeRobotVolumes("hrp2", 20000);
  return r;
}
const RobotVolumes& hyq() {
  static const RobotVolumes r = makeRobotVolumes("hyq", 20000);
  return r;
}
}  // namespace

TEST(GuideWithReachability, Hrp2ClimbsTheStairsForFixedSeeds) {
  const Scene scene = stairsScene();
  ReachabilityChecker checker(hrp2().volumes, scene);
  const ReachabilityRequest request = hrp2Request();
  ReachabilityResult res;
  ASSERT_TRUE(checker.check(hrp2Start(), request, res)) << res.reason();
  ASSERT_TRUE(checker.check(hrp2Goal(), request, res)) << res.reason();
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    SCOPED_TRACE(seed);
    GuidePlanner planner(reachabilityValidity(checker, request), hrp2StairsParameters(hrp2().description, seed), 2);
    const GuideResult r = planner.plan(hrp2Start(), hrp2Goal());
    ASSERT_TRUE(r.solved()) << r.message;
    ASSERT_GE(r.keyConfigurations.size(), 10u);  // > 2.2 m at 15 cm steps
    for (const auto& k : r.keyConfigurations) {
      EXPECT_TRUE(checker.check(k, request, res)) << res.reason() << " at " << k.position.transpose();
    }
  }
}

TEST(GuideWithReachability, HyqCrossesTheRubbleForFixedSeeds) {
  const Scene scene = rubbleScene();
  ReachabilityChecker checker(hyq().volumes, scene);
  const ReachabilityRequest request = hyqRequest();
  ReachabilityResult res;
  ASSERT_TRUE(checker.check(hyqStart(), request, res)) << res.reason();
  ASSERT_TRUE(checker.check(hyqGoal(), request, res)) << res.reason();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    GuidePlanner planner(reachabilityValidity(checker, request), hyqRubbleParameters(seed));
    const GuideResult r = planner.plan(hyqStart(), hyqGoal());
    ASSERT_TRUE(r.solved()) << r.message;
    for (const auto& k : r.keyConfigurations) EXPECT_TRUE(checker.check(k, request, res)) << res.reason();
  }
}

TEST(GuideWithReachability, SameSeedSamePathOnTheStairs) {
  const Scene scene = stairsScene();
  ReachabilityChecker checker(hrp2().volumes, scene);
  auto run = [&](std::uint64_t seed) {
    GuidePlanner planner(reachabilityValidity(checker, hrp2Request()), hrp2StairsParameters(hrp2().description, seed),
                         2);
    return planner.plan(hrp2Start(), hrp2Goal());
  };
  const GuideResult a = run(9), b = run(9);
  ASSERT_TRUE(a.solved() && b.solved());
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path.waypoints[i].position, b.path.waypoints[i].position);
    EXPECT_EQ(a.path.waypoints[i].orientation.coeffs(), b.path.waypoints[i].orientation.coeffs());
    EXPECT_EQ(a.path.waypoints[i].extraJoints, b.path.waypoints[i].extraJoints);
  }
  ASSERT_EQ(a.keyConfigurations.size(), b.keyConfigurations.size());
}

TEST(GuideWithReachability, InvalidStartAndGoalGiveAStatus) {
  const Scene scene = stairsScene();
  ReachabilityChecker checker(hrp2().volumes, scene);
  GuidePlanner planner(reachabilityValidity(checker, hrp2Request()), hrp2StairsParameters(hrp2().description, 1), 2);
  RootConfiguration air = hrp2Start();
  air.position.z() = 1.25;  // feet cannot reach the floor
  EXPECT_EQ(planner.plan(air, hrp2Goal()).status, GuideStatus::InvalidStart);
  RootConfiguration inStep = hrp2Goal();
  inStep.position = Vec3(1.45, 0, 0.5);  // trunk through the second step
  const GuideResult r = planner.plan(hrp2Start(), inStep);
  EXPECT_EQ(r.status, GuideStatus::InvalidGoal);
  EXPECT_EQ(r.message, "goal root configuration violates the condition");
  EXPECT_TRUE(r.keyConfigurations.empty());
}
