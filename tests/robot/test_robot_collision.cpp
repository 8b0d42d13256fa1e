#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "acyclic/core/se3.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/self_collision.hpp"
#include "robot/robot_test_utils.hpp"

using namespace acyclic;
using acyclic::test::errorOf;
using acyclic::test::robotData;
using ::testing::HasSubstr;

namespace {
RobotModel vendorModel() {
  UrdfOptions o;
  o.packageDirs = {robotData("vendor")};
  return RobotModel::fromUrdf(robotData("vendor/vendor_description/urdf/vendor.urdf"), o);
}
bool hasPair(const RobotCollisionModel& cm, const RobotModel& m, const std::string& a, const std::string& b) {
  for (const auto& [i, j] : cm.selfCollisionPairs()) {
    const std::string la = m.frame(cm.geometry(i).frame).name, lb = m.frame(cm.geometry(j).frame).name;
    if ((la == a && lb == b) || (la == b && lb == a)) return true;
  }
  return false;
}
}  // namespace

TEST(RobotCollision, MeshesOfEveryFormatLoadWithScaleAndOrigin) {
  const RobotModel m = vendorModel();
  const RobotCollisionModel cm = RobotCollisionModel::build(m);
  ASSERT_EQ(cm.ngeometries(), 6);
  // DAE (centimetres, node offset 1 m along z, see tests/data/meshes), scaled by 10: a 0.1 cube at z 10,
  // brought back to the link origin by the collision origin z -10.
  const RobotGeometry& dae = cm.geometry(0);
  EXPECT_EQ(dae.shape, GeometryShape::Mesh);
  const auto b = dae.mesh.bounds();
  EXPECT_TRUE(b.sizes().isApprox(Vec3(0.1, 0.1, 0.1), 1e-6)) << b.sizes().transpose();
  EXPECT_NEAR((dae.X_FG * b.center()).norm(), 0.0, 1e-6);
  EXPECT_NE(std::dynamic_pointer_cast<fcl::BVHModel<fcl::OBBRSSd>>(dae.geometry), nullptr);
  // Binary STL (unit cube scaled 0.1 x 0.1 x 0.3), ASCII STL, OBJ.
  EXPECT_TRUE(cm.geometry(2).mesh.bounds().sizes().isApprox(Vec3(0.1, 0.1, 0.3), 1e-6));
  EXPECT_TRUE(cm.geometry(3).mesh.bounds().sizes().isApprox(Vec3(0.1, 0.1, 0.1), 1e-6));
  EXPECT_TRUE(cm.geometry(4).mesh.bounds().sizes().isApprox(Vec3(0.1, 0.1, 0.2), 1e-6));
  // Primitives: fcl shapes with a tessellated mesh.
  EXPECT_EQ(cm.geometry(1).shape, GeometryShape::Box);
  EXPECT_NE(std::dynamic_pointer_cast<fcl::Boxd>(cm.geometry(1).geometry), nullptr);
  EXPECT_EQ(cm.geometry(5).shape, GeometryShape::Sphere);
  EXPECT_EQ(cm.geometry(5).frame, m.frameId("tool_link"));
  EXPECT_EQ(cm.geometry(5).joint, m.jointId("hand_joint"));
  EXPECT_TRUE(cm.geometry(5).X_JG.translation().isApprox(Vec3(0, 0, 0.2)));
  EXPECT_GT(cm.triangleCount(), 12u * 5);
}

TEST(RobotCollision, PairsSkipSameBodyAdjacentBodiesAndSrdf) {
  const RobotModel m = vendorModel();
  const RobotCollisionModel all = RobotCollisionModel::build(m);
  // base (body 0, 2 geometries) - arm (body 1, 2) adjacent; arm - hand adjacent; base - hand/tool: 2 x 2 pairs.
  EXPECT_EQ(all.selfCollisionPairs().size(), 4u);
  EXPECT_FALSE(hasPair(all, m, "base_link", "arm_link"));
  EXPECT_FALSE(hasPair(all, m, "hand_link", "tool_link"));  // welded by a fixed joint: one body
  EXPECT_TRUE(hasPair(all, m, "base_link", "tool_link"));
  CollisionModelOptions o;
  o.srdfPath = robotData("vendor/vendor.srdf");
  const RobotCollisionModel cm = RobotCollisionModel::build(m, o);
  EXPECT_EQ(cm.disabledLinkPairs().size(), 1u);  // the commented-out one is ignored
  EXPECT_FALSE(hasPair(cm, m, "base_link", "tool_link"));
  EXPECT_TRUE(hasPair(cm, m, "base_link", "hand_link"));
  EXPECT_EQ(cm.selfCollisionPairs().size(), 2u);
}

TEST(RobotCollision, SrdfWithUnknownLinkNamesIt) {
  const RobotModel m = vendorModel();
  const std::string path = ::testing::TempDir() + "/acyclic_bad_vendor.srdf";
  {
    FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("<robot name=\"vendor\"><disable_collisions link1=\"base_link\" link2=\"wheel\"/></robot>", f);
    std::fclose(f);
  }
  CollisionModelOptions o;
  o.srdfPath = path;
  EXPECT_EQ(errorOf([&] { RobotCollisionModel::build(m, o); }),
            path + ": disable_collisions[0] (line 1): unknown link 'wheel' in robot 'vendor'");
}

TEST(RobotCollision, UnreadableMeshNamesLinkAndUrdf) {
  const std::string urdf = robotData("bad/garbage_mesh.urdf");
  const RobotModel m = RobotModel::fromUrdf(urdf);  // the file exists: resolution succeeds
  const std::string msg = errorOf([&] { RobotCollisionModel::build(m); });
  EXPECT_THAT(msg, HasSubstr(urdf + ": link 'base' collision mesh '../../meshes/garbage.stl': cannot load "));
  EXPECT_THAT(msg, HasSubstr("garbage.stl"));
}

// Self collision of two boxes on a prismatic joint: apart, touching through each other.
TEST(RobotCollision, SelfCollisionOfSlidingBoxes) {
  const std::string xml = R"(<robot name="slide">
    <link name="a"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
    <link name="mid"/>
    <link name="b"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
    <joint name="j1" type="revolute"><parent link="a"/><child link="mid"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="j2" type="prismatic"><parent link="mid"/><child link="b"/><axis xyz="1 0 0"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>)";
  UrdfOptions uo;
  uo.floatingBase = false;
  const RobotModel m = RobotModel::fromUrdfString(xml, "slide.urdf", uo);
  const RobotCollisionModel cm = RobotCollisionModel::build(m);
  ASSERT_EQ(cm.selfCollisionPairs().size(), 1u);  // a and b are not adjacent (mid in between)
  RobotData d(m);
  RobotCollisionData cd(cm);
  SelfCollisionResult r;
  VecX q(2);
  q << 0.3, 0.5;  // 0.5 apart: free
  forwardKinematics(m, d, q);
  cd.update(m, cm, d);
  selfCollision(m, cm, cd, {}, r);
  EXPECT_FALSE(r.collision);
  EXPECT_EQ(r.pairsTested, 1);
  q << 0.3, 0.15;  // overlapping by 0.05
  forwardKinematics(m, d, q);
  cd.update(m, cm, d);
  selfCollision(m, cm, cd, {}, r);
  EXPECT_TRUE(r.collision);
  EXPECT_EQ(r.first, 0);
  EXPECT_EQ(r.second, 1);
  // A subset that names neither geometry tests nothing.
  const std::vector<int> none;
  SelfCollisionRequest req;
  req.geometries = &none;
  selfCollision(m, cm, cd, req, r);
  EXPECT_FALSE(r.collision);
  EXPECT_EQ(r.pairsTested, 0);
}

// Robot geometry against a ground plane (a thin FCL box): above the plane, then through it.
TEST(RobotCollision, RobotBoxAbovePlaneAndThroughPlane) {
  const RobotModel m = RobotModel::fromUrdf(robotData("simple.urdf"));
  const RobotCollisionModel cm = RobotCollisionModel::build(m);
  RobotData d(m);
  RobotCollisionData cd(cm);
  auto ground = std::make_shared<fcl::Boxd>(10, 10, 0.1);
  const fcl::CollisionObjectd plane(ground, Iso3(Eigen::Translation3d(0, 0, -0.05)));  // top face at z = 0
  const int baseBox = cm.geometriesOfFrame(m.frameId("base"))[0];
  VecX q = neutralConfiguration(m);
  q[2] = 0.3;  // base box (0.2 high) bottom at 0.2
  forwardKinematics(m, d, q);
  cd.update(m, cm, d);
  fcl::DistanceRequestd dreq;
  fcl::DistanceResultd dres;
  fcl::distance(&cd.objects[baseBox], &plane, dreq, dres);
  EXPECT_NEAR(dres.min_distance, 0.2, 1e-6);
  fcl::CollisionRequestd creq;
  fcl::CollisionResultd cres;
  fcl::collide(&cd.objects[baseBox], &plane, creq, cres);
  EXPECT_FALSE(cres.isCollision());
  q[2] = 0.05;  // through the plane
  forwardKinematics(m, d, q);
  cd.update(m, cm, d);
  cres.clear();
  fcl::collide(&cd.objects[baseBox], &plane, creq, cres);
  EXPECT_TRUE(cres.isCollision());
  // The world transform follows FK: the cylinder of b_link sits at (0.1, 0, 0.55) rotated.
  const int cyl = cm.geometriesOfFrame(m.frameId("b_link"))[0];
  EXPECT_TRUE(cd.objects[cyl].getTranslation().isApprox(Vec3(0.1, 0, 0.55), 1e-12));
}
