// Issue 17: the P2 key-configuration repair (key_repair.hpp), the guide's terrain orientation
// (terrain_orientation.hpp), W0 with the upper limbs and `step: auto` (planner/problem.hpp), and
// the new terrain problems (data/problems; the paper-era meshes skip when ../shared is absent).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "acyclic/contact/key_repair.hpp"
#include "acyclic/contact/state.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/guide/terrain_orientation.hpp"
#include "acyclic/io/problem_io.hpp"
#include "acyclic/planner/problem.hpp"
#include "support/external_data.hpp"

using namespace acyclic;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
const std::string kProblems = std::string(ACYCLIC_DATA_DIR) + "/problems/";

RootConfiguration root(double x, double y, double z) { return RootConfiguration(Vec3(x, y, z), Quat::Identity()); }

}  // namespace

TEST(AutoStep, QuarterOfTheLegsReachIsThePapersStepForHrp2AndHyq) {
  for (const char* name : {"hrp2_stairs", "hyq_rubble"}) {
    const Problem p = loadProblem(kProblems + name + ".yaml");
    EXPECT_FALSE(p.parameters.autoStep) << name << " gives its step";
    const double s = autoStep(*p.robot, p.limbs, p.reachabilityRequest().filters);
    EXPECT_NEAR(s, 0.15, 0.011) << name;
  }
}

TEST(AutoStep, IsTheDefaultAndAutoIsAccepted) {
  const std::string dir = std::string(ACYCLIC_DATA_DIR) + "/problems/";
  const std::string base =
      "robot: ../robots/hyq/hyq.yaml\nscene: ../scenes/ramp_20.yaml\n"
      "start: {root: {xyz: [-0.5, 0, 0.59257]}}\ngoal: {root: {xyz: [3.2, 0, 1.29257]}}\n";
  const Problem none = loadProblemFromString(base, dir + "test_auto.yaml");
  EXPECT_TRUE(none.parameters.autoStep);
  const Problem automatic = loadProblemFromString(base + "parameters: {step: auto}\n", dir + "test_auto.yaml");
  EXPECT_TRUE(automatic.parameters.autoStep);
  EXPECT_DOUBLE_EQ(none.parameters.step, automatic.parameters.step);
  EXPECT_NEAR(none.parameters.step, 0.15, 0.011);
  const Problem fixed = loadProblemFromString(base + "parameters: {step: 0.07}\n", dir + "test_auto.yaml");
  EXPECT_FALSE(fixed.parameters.autoStep);
  EXPECT_DOUBLE_EQ(fixed.parameters.step, 0.07);
  EXPECT_THROW(loadProblemFromString(base + "parameters: {step: fast}\n", dir + "test_auto.yaml"), InputError);
}

TEST(TerrainOrientation, ARampPitchesAQuadrupedsTrunkAndFlatGroundLevelsIt) {
  const Problem p = loadProblem(kProblems + "hyq_ramp_20.yaml");
  EXPECT_TRUE(p.parameters.terrainOrientation);
  TerrainOrientation t(*p.robot, *p.scene, p.limbs, p.reachabilityRequest().filters, Vec3(-1, -1, -1), Vec3(1, 1, 1));
  EXPECT_EQ(t.legs(), 4);
  // Middle of the ramp (x 0.5 .. 2.42, rising 20 deg along +x): nose up, pitch -20 deg.
  RootConfiguration r = root(1.45, 0, 0.35 + 0.59);
  r.orientation = Quat(rotationFromRpy(Vec3(0.2, 0.3, 0.1)));
  ASSERT_TRUE(t.project(r));
  const Vec3 rpy = rpyFromRotation(r.orientation.toRotationMatrix());
  EXPECT_NEAR(rpy.y(), -20.0 * kDeg, 1.0 * kDeg);
  // Roll: the legs' rest positions are not symmetric about the trunk's x axis at this yaw
  // (measured -1.96 deg), so the plane through the supports rolls a little.
  EXPECT_NEAR(rpy.x(), 0.0, 2.5 * kDeg);
  EXPECT_NEAR(rpy.z(), 0.1, 1e-9) << "yaw kept";
  // The floor before the ramp: level.
  RootConfiguration f = root(-0.5, 0, 0.59);
  f.orientation = Quat(rotationFromRpy(Vec3(0.2, -0.3, 0)));
  ASSERT_TRUE(t.project(f));
  EXPECT_NEAR(rpyFromRotation(f.orientation.toRotationMatrix()).y(), 0.0, 1e-6);
  // Clamped to the bounds.
  TerrainOrientation narrow(*p.robot, *p.scene, p.limbs, p.reachabilityRequest().filters, Vec3(-1, -0.1, -1),
                            Vec3(1, 1, 1));
  RootConfiguration c = root(1.45, 0, 0.94);
  ASSERT_TRUE(narrow.project(c));
  EXPECT_NEAR(rpyFromRotation(c.orientation.toRotationMatrix()).y(), -0.1, 1e-9);
}

TEST(TerrainOrientation, BipedsAreLeftAlone) {
  const Problem p = loadProblem(kProblems + "hrp2_stairs.yaml");
  TerrainOrientation t(*p.robot, *p.scene, p.limbs, p.reachabilityRequest().filters, p.rpyLower, p.rpyUpper);
  EXPECT_EQ(t.legs(), 0);
  RootConfiguration r = root(0, 0, 0.65);
  r.orientation = Quat(rotationFromRpy(Vec3(0.05, 0.05, 0)));
  const Quat before = r.orientation;
  EXPECT_FALSE(t.project(r));
  EXPECT_TRUE(r.orientation.isApprox(before));
}

TEST(TrunkLimbLinks, AddsTheHipsAndUpperLegsOfEachPlannedLimb) {
  const Problem p = loadProblem(kProblems + "hyq_rubble.yaml");
  RobotDescription d = *p.robot;
  const std::size_t before = d.trunkVolume.size();
  addLimbLinksToTrunk(d, p.limbs, 2);
  // The first two bodies of each leg that carry collision geometry (the shipped HyQ's hip
  // assemblies have none: its upper legs only).
  std::size_t expected = before;
  for (int k : p.limbs)
    for (int i = 0; i < 2; ++i)
      expected +=
          !p.robot->collision
               .geometriesOfJoints({p.robot->limbs[static_cast<std::size_t>(k)].joints[static_cast<std::size_t>(i)]})
               .empty();
  ASSERT_GT(expected, before);
  // At least one box per leg; boxes equal to one already in W0 are not added twice.
  ASSERT_GE(d.trunkVolume.size(), before + p.limbs.size());
  ASSERT_LE(d.trunkVolume.size(), expected);
  for (std::size_t i = before; i < d.trunkVolume.size(); ++i) {
    const TrunkBox& b = d.trunkVolume[i];
    EXPECT_GT(b.size.minCoeff(), 0);
    EXPECT_LT(b.X_RB.translation().z(), 0.05) << b.source << ": below the trunk's centre";
    EXPECT_NE(b.source.find("limb "), std::string::npos);
  }
  const std::size_t once = d.trunkVolume.size();
  addLimbLinksToTrunk(d, p.limbs, 2);
  EXPECT_EQ(d.trunkVolume.size(), once) << "bodies already in W0 are not added twice";
  // Through the problem file: the problem's own copy, the description of other problems unchanged.
  const std::string dir = std::string(ACYCLIC_DATA_DIR) + "/problems/";
  const Problem q = loadProblemFromString(
      "robot: ../robots/hyq/hyq.yaml\nscene: ../scenes/ramp_20.yaml\n"
      "start: {root: {xyz: [-0.5, 0, 0.59257]}}\ngoal: {root: {xyz: [3.2, 0, 1.29257]}}\n"
      "parameters: {trunk_limb_links: 2}\n",
      dir + "test_links.yaml");
  EXPECT_EQ(q.robot->trunkVolume.size(), once);
  EXPECT_EQ(p.robot->trunkVolume.size(), before);
}

TEST(KeyRepair, CandidatesAreBoundedSeededAndInTheirOrder) {
  KeyRepairParameters rp;
  rp.seed = 7;
  State previous;
  previous.root = root(0, 0, 0.65);
  LimbContact c;
  c.X_WC.linear() = Eigen::AngleAxisd(0.3, Vec3::UnitY()).toRotationMatrix();  // a sloped support
  previous.contacts.push_back(c);
  const std::vector<RootConfiguration> keys = {root(0, 0, 0.65), root(0.1, 0, 0.66), root(0.2, 0, 0.67)};
  const auto a = keyRepairCandidates(rp, previous, keys, 1);
  const auto b = keyRepairCandidates(rp, previous, keys, 1);
  ASSERT_EQ(a.size(), 12u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(a[i].position.isApprox(b[i].position)) << "same seed, same candidates";
    EXPECT_LT((a[i].position - keys[1].position).norm(), 0.2) << "a small neighbourhood";
  }
  EXPECT_NEAR(a[0].position.z(), 0.66 - rp.heightStep, 1e-12) << "lowered first";
  EXPECT_NEAR(a[1].position.z(), 0.66 - 2 * rp.heightStep, 1e-12);
  EXPECT_NEAR(a[2].position.z(), 0.66 + rp.heightStep, 1e-12);
  // The fourth tilts the trunk's z towards the support normal, by at most maxTilt.
  const Vec3 z = a[3].orientation * Vec3::UnitZ();
  EXPECT_NEAR(std::acos(z.z()), std::min(0.3, rp.maxTilt), 1e-9);
  EXPECT_GT(z.x(), 0) << "towards the normal";
  rp.seed = 8;
  const auto other = keyRepairCandidates(rp, previous, keys, 1);
  EXPECT_FALSE(other.back().position.isApprox(a.back().position)) << "the random ones follow the seed";
  // Bounds and the validity function filter candidates; maxCandidates bounds them.
  rp.positionBounds = Eigen::AlignedBox3d(Vec3(-1, -1, 0.655), Vec3(1, 1, 1));
  rp.rootValid = [](const RootConfiguration& r) { return r.position.x() <= 0.1 + 1e-12; };
  for (const RootConfiguration& r : keyRepairCandidates(rp, previous, keys, 1)) {
    EXPECT_GE(r.position.z(), 0.655);
    EXPECT_LE(r.position.x(), 0.1 + 1e-12);
  }
  rp.maxCandidates = 3;
  EXPECT_LE(keyRepairCandidates(rp, previous, keys, 1).size(), 3u);
}

TEST(KeyRepair, SplicedGuideKeepsThePathAndPassesThroughTheRepairedKey) {
  RootPath guide;
  guide.waypoints = {root(0, 0, 0.65), root(0.5, 0.2, 0.65), root(1.0, 0, 0.65)};
  const std::vector<RootConfiguration> keys = guide.discretize(0.1);
  ASSERT_GE(keys.size(), 6u);
  EXPECT_EQ(spliceRepairedKeys(guide, keys, keys, {}).size(), guide.size()) << "no repair: the guide itself";
  std::vector<RootConfiguration> used = keys;
  used[3].position.z() -= 0.04;
  const RootPath spliced = spliceRepairedKeys(guide, keys, used, {3});
  auto onPath = [&](const RootConfiguration& r) {
    double best = 1e9;
    const double length = spliced.length();
    for (int i = 0; i <= 20000; ++i) best = std::min(best, rootDistance(spliced.at(length * i / 20000), r));
    return best;
  };
  for (const RootConfiguration& k : used) EXPECT_LT(onPath(k), 1e-3);
  // The P1 waypoint next to the repaired key stays within 2 cm of the spliced path (measured
  // 1.4 cm: the splice re-joins the guide at the keys around the repair).
  EXPECT_LT(onPath(guide.waypoints[1]), 0.02) << "the P1 waypoint away from the repair is kept";
  EXPECT_TRUE(spliced.waypoints.front().position.isApprox(guide.waypoints.front().position));
  EXPECT_TRUE(spliced.waypoints.back().position.isApprox(guide.waypoints.back().position));
}

TEST(TerrainProblems, LoadWithTheirScenes) {
  for (const char* name : {"hyq_ramp_20", "hyq_ramp_25", "hyq_ramp_20_down", "hrp2_gap_30", "hrp2_gap_40",
                           "hrp2_steps_20", "hyq_stepping_stones"}) {
    const Problem p = loadProblem(kProblems + name + ".yaml");
    EXPECT_GE(p.scene->size(), 3u) << name;
  }
}

TEST(TerrainProblems, PaperEraMeshesLoadFromThePackageSearchPath) {
  // The scene files name their meshes package://hpp-environments/...
  ACYCLIC_REQUIRE_EXTERNAL_PACKAGES();
  for (const char* name : {"hrp2_paper_polaris", "hrp2_paper_stair_bauzil", "hyq_paper_darpa"}) {
    const Problem p = loadProblem(kProblems + name + ".yaml");
    EXPECT_GE(p.scene->obstacle(0).localMesh().triangles.size(), 74u) << name;
  }
  const Problem darpa = loadProblem(kProblems + "hyq_paper_darpa.yaml");
  EXPECT_TRUE(darpa.parameters.terrainOrientation);
  EXPECT_EQ(darpa.parameters.trunkLimbLinks, 2);
}
