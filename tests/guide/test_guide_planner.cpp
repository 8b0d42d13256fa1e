#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/guide/guide_planner.hpp"
#include "guide/guide_test_scenes.hpp"

using namespace acyclic;

namespace {
// An abstract "stairs" condition: the root must stay 0.55-0.75 m above a staircase of three
// 15 cm steps 30 cm deep starting at x = 1.
double stepHeight(double x) { return 0.15 * std::clamp(std::floor((x - 1.0) / 0.3) + 1.0, 0.0, 3.0); }
bool stairsValid(const RootConfiguration& q) {
  const double h = q.position.z() - stepHeight(q.position.x());
  return h >= 0.55 && h <= 0.75 && std::abs(q.position.y()) < 0.5;
}

GuideParameters stairsParameters(std::uint64_t seed) {
  GuideParameters p =
      acyclic::testing::uprightGuide(Eigen::AlignedBox3d(Vec3(-0.5, -0.5, 0.4), Vec3(3.0, 0.5, 1.3)), seed, 5.0);
  p.validationResolution = 0.01;  // the abstract condition has 15 cm jumps at the step edges
  return p;
}

RootConfiguration at(double x, double y, double z, double yaw = 0) {
  return RootConfiguration(Vec3(x, y, z), Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())));
}
}  // namespace

TEST(GuidePlanner, SolvesStairsAndEveryKeyIsValid) {
  for (std::uint64_t seed : {1u, 2u, 3u, 42u}) {
    SCOPED_TRACE(seed);
    GuidePlanner planner(stairsValid, stairsParameters(seed));
    const GuideResult r = planner.plan(at(0, 0, 0.65), at(2.5, 0, 0.45 + 0.65, 0.5));
    ASSERT_TRUE(r.solved()) << r.message;
    ASSERT_GE(r.path.size(), 2u);
    EXPECT_TRUE(r.path.waypoints.front().position.isApprox(Vec3(0, 0, 0.65)));
    EXPECT_TRUE(r.path.waypoints.back().position.isApprox(Vec3(2.5, 0, 1.1)));
    ASSERT_GE(r.keyConfigurations.size(), 2u);
    for (const auto& k : r.keyConfigurations) {
      EXPECT_TRUE(stairsValid(k));
      EXPECT_TRUE(planner.withinBounds(k));
      const Vec3 rpy = rpyFromRotation(k.orientation.toRotationMatrix());
      EXPECT_LE(std::abs(rpy[0]), 0.1 + 1e-9);
      EXPECT_LE(std::abs(rpy[1]), 0.1 + 1e-9);
    }
    // Key spacing is the step (up to the last, shorter one).
    for (std::size_t i = 1; i + 1 < r.keyConfigurations.size(); ++i) {
      EXPECT_LE(rootDistance(r.keyConfigurations[i - 1], r.keyConfigurations[i]), planner.parameters().step + 1e-9);
    }
    // Every state at the validation resolution along the path is valid (what the motion
    // validator guarantees).
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      const auto& a = r.path.waypoints[i - 1];
      const auto& b = r.path.waypoints[i];
      const int n = static_cast<int>(std::ceil(rootDistance(a, b) / 0.01));
      for (int k = 0; k <= n; ++k) EXPECT_TRUE(stairsValid(interpolate(a, b, double(k) / n)));
    }
    EXPECT_GT(r.validityChecks, 0);
  }
}

TEST(GuidePlanner, SameSeedSamePathDifferentSeedDifferentPath) {
  auto run = [](std::uint64_t seed) {
    GuidePlanner planner(stairsValid, stairsParameters(seed));
    return planner.plan(at(0, 0, 0.65), at(2.5, 0, 1.1));
  };
  const GuideResult a = run(7), b = run(7), c = run(8);
  ASSERT_TRUE(a.solved() && b.solved() && c.solved());
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path.waypoints[i].position, b.path.waypoints[i].position);
    EXPECT_EQ(a.path.waypoints[i].orientation.coeffs(), b.path.waypoints[i].orientation.coeffs());
  }
  EXPECT_EQ(a.validityChecks, b.validityChecks);
  bool differs = a.path.size() != c.path.size();
  for (std::size_t i = 0; !differs && i < a.path.size(); ++i)
    differs = a.path.waypoints[i].position != c.path.waypoints[i].position;
  EXPECT_TRUE(differs);
  // The same planner object planning twice gives the same path too.
  GuidePlanner planner(stairsValid, stairsParameters(7));
  const GuideResult d = planner.plan(at(0, 0, 0.65), at(2.5, 0, 1.1));
  const GuideResult e = planner.plan(at(0, 0, 0.65), at(2.5, 0, 1.1));
  ASSERT_EQ(d.path.size(), e.path.size());
  ASSERT_EQ(d.path.size(), a.path.size());
  for (std::size_t i = 0; i < d.path.size(); ++i) EXPECT_EQ(d.path.waypoints[i].position, e.path.waypoints[i].position);
}

TEST(GuidePlanner, InvalidStartOrGoalIsAStatusNotAnException) {
  GuidePlanner planner(stairsValid, stairsParameters(1));
  const GuideResult s = planner.plan(at(0, 0, 1.2), at(2.5, 0, 1.1));  // floating in the air
  EXPECT_EQ(s.status, GuideStatus::InvalidStart);
  EXPECT_EQ(s.message, "start root configuration violates the condition");
  EXPECT_TRUE(s.path.empty());
  const GuideResult g = planner.plan(at(0, 0, 0.65), at(2.5, 0, 0.6));  // inside the top step
  EXPECT_EQ(g.status, GuideStatus::InvalidGoal);
  EXPECT_EQ(g.message, "goal root configuration violates the condition");
  const GuideResult o = planner.plan(at(0, 0, 0.65), at(9, 0, 0.65));
  EXPECT_EQ(o.status, GuideStatus::InvalidGoal);
  EXPECT_EQ(o.message, "goal root configuration outside the bounds");
  // A tilted start violates the roll/pitch bounds.
  RootConfiguration tilted = at(0, 0, 0.65);
  tilted.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX()));
  EXPECT_EQ(planner.plan(tilted, at(2.5, 0, 1.1)).status, GuideStatus::InvalidStart);
  EXPECT_STREQ(toString(GuideStatus::InvalidGoal), "invalid_goal");
}

TEST(GuidePlanner, UnreachableGoalTimesOut) {
  // Two valid islands separated by a gap: no path, the planner stops at the time limit.
  auto islands = [](const RootConfiguration& q) { return std::abs(q.position.x()) > 0.5 && q.position.z() < 0.8; };
  GuideParameters p = stairsParameters(3);
  p.timeLimit = 0.2;
  p.positionBounds.min().x() = -1.0;
  GuidePlanner planner(islands, p);
  const GuideResult r = planner.plan(at(-0.4 - 0.05, 0, 0.6), at(2.0, 0, 0.6));
  EXPECT_EQ(r.status, GuideStatus::InvalidStart);  // |x| = 0.45 is in the gap
  const GuideResult t = planner.plan(at(-0.6, 0, 0.6), at(2.0, 0, 0.6));
  EXPECT_EQ(t.status, GuideStatus::TimeLimit);
  EXPECT_NE(t.message.find("no guide path found within"), std::string::npos) << t.message;
  // It searched (both trees grew) until the limit stopped it; how long past the limit is
  // measured by bench_guide / bench_resource_check, not asserted here.
  EXPECT_GT(t.treeStates, 2);
  EXPECT_GT(t.validityChecks, 0);
}

TEST(GuidePlanner, ExtraRootJointsArePlannedWithinTheirBounds) {
  // Valid iff the extra joint follows the x position (a "waist" that must turn as it moves).
  auto coupled = [](const RootConfiguration& q) {
    return q.position.z() < 0.9 && std::abs(q.extraJoints[0] - 0.3 * q.position.x()) < 0.15;
  };
  GuideParameters p = stairsParameters(5);
  p.extraLower = VecX::Constant(1, -1.0);
  p.extraUpper = VecX::Constant(1, 1.0);
  GuidePlanner planner(coupled, p, 1);
  RootConfiguration s = at(0, 0, 0.6), g = at(2.5, 0, 0.6);
  s.extraJoints = ExtraRootJoints::Constant(1, 0.0);
  g.extraJoints = ExtraRootJoints::Constant(1, 0.75);
  const GuideResult r = planner.plan(s, g);
  ASSERT_TRUE(r.solved()) << r.message;
  for (const auto& k : r.keyConfigurations) EXPECT_TRUE(coupled(k));
  EXPECT_NEAR(r.keyConfigurations.back().extraJoints[0], 0.75, 1e-12);
  RootConfiguration wrong = at(0, 0, 0.6);
  try {
    planner.plan(wrong, g);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected 1 extra root joint values"), std::string::npos);
  }
}

TEST(GuidePlanner, SimplificationKeepsEveryStateValidAndShortens) {
  GuideParameters p = stairsParameters(11);
  GuidePlanner plain(stairsValid, p);
  p.simplify = true;
  GuidePlanner simplified(stairsValid, p);
  const GuideResult a = plain.plan(at(0, 0, 0.65), at(2.5, 0, 1.1));
  const GuideResult b = simplified.plan(at(0, 0, 0.65), at(2.5, 0, 1.1));
  ASSERT_TRUE(a.solved() && b.solved());
  EXPECT_LE(b.path.length(), a.path.length() + 1e-9);
  for (std::size_t i = 1; i < b.path.size(); ++i) {
    const auto& x = b.path.waypoints[i - 1];
    const auto& y = b.path.waypoints[i];
    const int n = static_cast<int>(std::ceil(rootDistance(x, y) / 0.01));
    for (int k = 0; k <= n; ++k) EXPECT_TRUE(stairsValid(interpolate(x, y, double(k) / n)));
  }
  for (const auto& k : b.keyConfigurations) EXPECT_TRUE(stairsValid(k));
}

TEST(GuidePlanner, BadParametersAreInputErrors) {
  GuideParameters p = stairsParameters(1);
  p.timeLimit = 0;
  try {
    GuidePlanner planner(stairsValid, p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "guide.time_limit");
  }
  p = stairsParameters(1);
  try {
    GuidePlanner planner(stairsValid, p, 2);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "guide.extra_joint_bounds");
    EXPECT_NE(e.message().find("expected 2 lower and upper bounds"), std::string::npos);
  }
  p.positionBounds = Eigen::AlignedBox3d(Vec3(0, 0, 0), Vec3(1, 0, 1));
  try {
    GuidePlanner planner(stairsValid, p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "guide.position_bounds");
  }
}

TEST(GuidePlanner, ConcurrentPlannersGiveTheSerialPaths) {
  // OMPL's global seed is not used: planners on several threads reproduce the serial paths.
  auto run = [](std::uint64_t seed) {
    GuidePlanner planner(stairsValid, stairsParameters(seed));
    return planner.plan(at(0, 0, 0.65), at(2.5, 0, 1.1));
  };
  std::vector<GuideResult> serial;
  for (std::uint64_t s = 20; s < 24; ++s) serial.push_back(run(s));
  std::vector<GuideResult> parallel(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) threads.emplace_back([&, i] { parallel[i] = run(20 + i); });
  for (auto& t : threads) t.join();
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(serial[i].solved() && parallel[i].solved());
    ASSERT_EQ(serial[i].path.size(), parallel[i].path.size());
    for (std::size_t k = 0; k < serial[i].path.size(); ++k) {
      EXPECT_EQ(serial[i].path.waypoints[k].position, parallel[i].path.waypoints[k].position);
    }
  }
}
