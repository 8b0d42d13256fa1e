// The sampling check of ROM and sample-database construction gives the verdict of the robot's
// full self-collision test restricted to the limb (exact mode), and never accepts what that
// test rejects (hull mode).
#include <gtest/gtest.h>

#include <filesystem>

#include "acyclic/core/rng.hpp"
#include "acyclic/reachability/limb_self_collision.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/self_collision.hpp"
#include "support/external_data.hpp"

using namespace acyclic;

namespace {
struct Counts {
  int draws = 0, exactCollisions = 0, hullCollisions = 0;
};

Counts compare(const RobotDescription& d, int limbIndex, int draws) {
  const Limb& limb = d.limbs[static_cast<std::size_t>(limbIndex)];
  const VecX reference = d.defaultConfiguration();
  const LimbSelfCollisionModel exact(d, limbIndex, reference, MeshTest::Exact);
  const LimbSelfCollisionModel hull(d, limbIndex, reference, MeshTest::Hull);
  // The same model from hulls shared through a SamplingHullCache (as the planner builds them).
  const SamplingHullCache cache(d);
  const LimbSelfCollisionModel shared(d, limbIndex, reference, MeshTest::Exact, &cache);
  LimbSelfCollisionData exactData(exact), hullData(hull), sharedData(shared);
  RobotData data(d.model);
  RobotCollisionData cdata(d.collision);
  const std::vector<int> geometries = d.collision.geometriesOfJoints(d.model.subtree(limb.rootJoint));
  SelfCollisionRequest req;
  req.geometries = &geometries;
  SelfCollisionResult res;
  Rng rng(17);
  VecX q = reference;
  Counts c;
  for (int i = 0; i < draws; ++i) {
    for (std::size_t j = 0; j < limb.joints.size(); ++j) {
      const Joint& J = d.model.joint(limb.joints[j]);
      const double lo = std::isfinite(J.lower) ? J.lower : -3.14159, hi = std::isfinite(J.upper) ? J.upper : 3.14159;
      q[limb.qIndices[j]] = rng.uniform(lo, hi);
    }
    forwardKinematics(d.model, data, q);
    cdata.update(d.model, d.collision, data);
    selfCollision(d.model, d.collision, cdata, req, res);
    const bool e = exactData.collides(exact, data), h = hullData.collides(hull, data);
    EXPECT_EQ(e, res.collision) << "draw " << i;
    EXPECT_EQ(sharedData.collides(shared, data), e) << "draw " << i;
    if (res.collision) {
      EXPECT_TRUE(h) << "draw " << i << ": hull mode accepted a colliding configuration";
    }
    ++c.draws;
    c.exactCollisions += e;
    c.hullCollisions += h;
  }
  return c;
}
}  // namespace

TEST(LimbSelfCollision, ExactModeMatchesTheRobotsSelfCollisionTest) {
  for (const char* robot : {"hrp2/hrp2.yaml", "hyq/hyq.yaml"}) {
    const RobotDescription d = loadRobotDescription(std::string(ACYCLIC_DATA_DIR) + "/robots/" + robot);
    for (int k = 0; k < static_cast<int>(d.limbs.size()); ++k) {
      SCOPED_TRACE(d.name + " " + d.limbs[static_cast<std::size_t>(k)].name);
      const LimbSelfCollisionModel m(d, k, d.defaultConfiguration());
      // Only pairs with a geometry on the limb's subtree, moving geometry first.
      const std::vector<int> moving = d.collision.geometriesOfJoints(d.model.subtree(d.limbs[k].rootJoint));
      int expected = 0;
      for (const auto& [a, b] : d.collision.selfCollisionPairs())
        expected += std::count(moving.begin(), moving.end(), a) + std::count(moving.begin(), moving.end(), b) > 0;
      EXPECT_EQ(m.pairCount(), expected);
      for (const auto& [a, b] : m.pairs()) EXPECT_TRUE(m.geometries()[static_cast<std::size_t>(a)].moving);
      const Counts c = compare(d, k, 3000);
      EXPECT_GT(c.exactCollisions, 0);                 // the draws do reach self-collisions
      EXPECT_EQ(c.hullCollisions, c.exactCollisions);  // primitives only: no hull involved
    }
  }
}

TEST(LimbSelfCollision, MeshRobotHullsAreConservativeAndExactModeMatches) {
  ACYCLIC_REQUIRE_EXTERNAL_PACKAGES();
  const std::string urdf =
      findPackageFile("package://example-robot-data/robots/solo_description/robots/solo12.urdf", {});
  if (urdf.empty()) GTEST_SKIP() << "example-robot-data has no solo_description: skipped";
  const std::string yaml = std::filesystem::path(urdf).parent_path().parent_path().string();
  const std::string dir = ::testing::TempDir() + "/acyclic_limb_self_collision";
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/solo12.yaml";
  FILE* f = std::fopen(file.c_str(), "w");
  ASSERT_TRUE(f);
  std::fprintf(f,
               "name: solo12\nurdf: %s/robots/solo12.urdf\nsrdf: %s/srdf/solo.srdf\n"
               "limbs:\n  - {name: fl, root_joint: FL_HAA, effector_frame: FL_FOOT}\n"
               "trunk_volume:\n  links: [base_link]\nreference_postures:\n  standing:\n"
               "    root: {xyz: [0, 0, 0.235], quaternion: [0, 0, 0, 1]}\n"
               "    joints: {FL_HFE: 0.8, FL_KFE: -1.6, HL_HFE: -0.8, HL_KFE: 1.6, FR_HFE: 0.8, FR_KFE: -1.6, HR_HFE: "
               "-0.8, HR_KFE: 1.6}\n",
               yaml.c_str(), yaml.c_str());
  std::fclose(f);
  const RobotDescription d = loadRobotDescription(file);
  const Counts c = compare(d, 0, 400);
  EXPECT_GT(c.exactCollisions, 0);
  EXPECT_GE(c.hullCollisions, c.exactCollisions);
  std::printf("solo12 fl: %d draws, %d in self-collision (meshes), %d with hulls only\n", c.draws, c.exactCollisions,
              c.hullCollisions);
}
