#include <gtest/gtest.h>

#include <cmath>

#include "acyclic/core/error.hpp"
#include "acyclic/guide/root_path.hpp"

using namespace acyclic;

TEST(RootDistance, PaperWeights) {
  const RootConfiguration a(Vec3(0, 0, 0), Quat::Identity());
  const RootConfiguration b(Vec3(1, 0, 0), Quat(Eigen::AngleAxisd(0.5, Vec3::UnitZ())));
  EXPECT_NEAR(rootDistance(a, b), 0.7 * 1.0 + 0.3 * 0.5, 1e-12);
  EXPECT_NEAR(rootDistance(b, a), rootDistance(a, b), 1e-12);
  // q and -q are the same orientation.
  const RootConfiguration c(Vec3(1, 0, 0), Quat(-b.orientation.coeffs()));
  EXPECT_NEAR(rootDistance(a, c), rootDistance(a, b), 1e-9);
  RootDistanceWeights w{1.0, 0.0, 0.0};
  EXPECT_NEAR(rootDistance(a, b, w), 1.0, 1e-12);
}

TEST(RootPath, DiscretizeEveryStepWithEndpoints) {
  RootPath path;
  path.waypoints.emplace_back(Vec3(0, 0, 0), Quat::Identity());
  path.waypoints.emplace_back(Vec3(1, 0, 0), Quat::Identity());
  path.waypoints.emplace_back(Vec3(1, 1, 0), Quat::Identity());
  EXPECT_NEAR(path.length(), 1.4, 1e-12);
  const auto keys = path.discretize(0.7 * 0.15);
  // 2 m of translation every 0.15 m: 0, 0.15, ..., 1.95 (14 keys) and the goal.
  ASSERT_EQ(keys.size(), 15u);
  EXPECT_TRUE(keys.front().position.isApprox(Vec3::Zero()));
  EXPECT_TRUE(keys.back().position.isApprox(Vec3(1, 1, 0)));
  for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
    if (i == 7) continue;  // keys 6 and 7 straddle the corner: their chord is shorter than the step
    EXPECT_NEAR(rootDistance(keys[i - 1], keys[i]), 0.7 * 0.15, 1e-9) << i;
  }
  EXPECT_NEAR((keys[7].position - Vec3(1, 0.05, 0)).norm(), 0.0, 1e-9) << keys[7].position.transpose();
  EXPECT_TRUE(path.at(0.7).position.isApprox(Vec3(1, 0, 0)));
}

TEST(RootPath, RotationOnlyPathIsDiscretizedByAngle) {
  RootPath path;
  path.waypoints.emplace_back(Vec3::Zero(), Quat::Identity());
  path.waypoints.emplace_back(Vec3::Zero(), Quat(Eigen::AngleAxisd(1.0, Vec3::UnitZ())));
  const auto keys = path.discretize(0.3 * 0.25);
  ASSERT_EQ(keys.size(), 5u);
  EXPECT_NEAR(keys[2].orientation.angularDistance(Quat::Identity()), 0.5, 1e-9);
}

TEST(RootPath, BadStepIsAnInputError) {
  RootPath path;
  path.waypoints.emplace_back(Vec3::Zero(), Quat::Identity());
  try {
    path.discretize(0.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "step");
    EXPECT_NE(e.message().find("step > 0"), std::string::npos);
  }
}
