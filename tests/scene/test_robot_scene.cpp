#include <gtest/gtest.h>

#include "acyclic/core/se3.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/robot_scene.hpp"
#include "acyclic/scene/scene_io.hpp"

using namespace acyclic;

namespace {
// A floating two-link "leg": a 0.2 m trunk cube and a 0.1 x 0.1 x 0.4 shank box hanging
// below it on a revolute hip about y (shank from 0.1 to 0.5 m below the trunk origin), plus
// a 0.1 m mesh foot (the test cube, 12 triangles) from 0.5 to 0.6 m below it.
const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="leg">
  <link name="trunk">
    <inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision>
  </link>
  <link name="shank">
    <inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.2"/><geometry><box size="0.1 0.1 0.4"/></geometry></collision>
    <collision><origin xyz="0 0 -0.45"/><geometry><mesh filename="MESH" scale="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="hip" type="revolute">
    <parent link="trunk"/><child link="shank"/><origin xyz="0 0 -0.1"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1"/>
  </joint>
</robot>)";

struct Leg {
  RobotModel model;
  RobotCollisionModel collision;
  RobotData kin;
  RobotCollisionData data;
  VecX q;
  explicit Leg(RobotModel m)
      : model(std::move(m)),
        collision(RobotCollisionModel::build(model)),
        kin(model),
        data(collision),
        q(neutralConfiguration(model)) {}
  void place(const Vec3& root, double hip) {
    setRootPlacement(model, q, makeIso(root));
    q[model.joint(model.jointId("hip")).idxQ] = hip;
    forwardKinematics(model, kin, q);
    data.update(model, collision, kin);
  }
};

Leg makeLeg() {
  std::string urdf = kUrdf;
  const std::string mesh = std::string(ACYCLIC_TEST_DATA_DIR) + "/meshes/cube.obj";
  urdf.replace(urdf.find("MESH"), 4, mesh);
  return Leg(RobotModel::fromUrdfString(urdf, "leg.urdf"));
}

Scene floorAndWall() {
  Scene s;
  s.add(Obstacle::box("floor", Vec3(4, 4, 0.1), makeIso(Vec3(0, 0, -0.05))));
  s.add(Obstacle::box("wall", Vec3(0.1, 4, 2), makeIso(Vec3(1, 0, 1))));
  return s;
}
}  // namespace

TEST(RobotScene, StandingAboveTheFloorIsFreeAndLoweredCollidesWithTheFoot) {
  Leg leg = makeLeg();
  ASSERT_EQ(leg.collision.ngeometries(), 3);
  const Scene s = floorAndWall();
  SceneQueryData data;
  RobotSceneResult r;
  // Foot bottom is 0.6 m below the root (shank bottom 0.5 m): root at 0.7 leaves 10 cm.
  leg.place(Vec3(0, 0, 0.7), 0.0);
  EXPECT_FALSE(collideRobot(s, leg.collision, leg.data, RobotSceneRequest{}, r, data));
  RobotSceneDistanceResult d;
  EXPECT_NEAR(distanceRobot(s, leg.collision, leg.data, RobotSceneDistanceRequest{}, d, data), 0.1, 1e-6);
  EXPECT_EQ(d.obstacle, 0);
  const int foot = 2;  // third collision element: the mesh foot
  EXPECT_EQ(d.geometry, foot);
  EXPECT_EQ(d.frame, leg.model.frameId("shank"));
  EXPECT_GE(d.objectPrimitive, 0);  // the foot is a BVH: its triangle is reported

  // Lowered by 12 cm: the foot goes 2 cm into the floor, the shank stays 8 cm above it.
  leg.place(Vec3(0, 0, 0.58), 0.0);
  ASSERT_TRUE(collideRobot(s, leg.collision, leg.data, RobotSceneRequest{}, r, data));
  EXPECT_EQ(r.geometry, foot);
  EXPECT_EQ(r.object, foot);
  EXPECT_EQ(r.joint, leg.model.jointId("hip"));
  EXPECT_EQ(r.frame, leg.model.frameId("shank"));
  EXPECT_EQ(s.obstacle(r.obstacle).name(), "floor");
  EXPECT_NEAR(s.obstacle(r.obstacle).worldNormals()[r.triangle].z(), 1.0, 1e-9);

  // A subset without the foot is free; the trunk alone is free.
  const std::vector<int> trunkAndShank{0, 1};
  RobotSceneRequest subset;
  subset.geometries = &trunkAndShank;
  EXPECT_FALSE(collideRobot(s, leg.collision, leg.data, subset, r, data));
  const std::vector<int> none;
  subset.geometries = &none;
  EXPECT_FALSE(collideRobot(s, leg.collision, leg.data, subset, r, data));

  // Several hits, all of the foot (its side triangles cross the floor's top triangles).
  RobotSceneRequest many;
  many.collision.maxContacts = 50;
  ASSERT_TRUE(collideRobot(s, leg.collision, leg.data, many, r, data));
  EXPECT_GT(r.hits.size(), 1u);
  EXPECT_LE(r.hits.size(), 50u);
  for (const auto& h : r.hits) EXPECT_EQ(h.object, foot);
}

TEST(RobotScene, SwingingTheLegIntoTheWall) {
  Leg leg = makeLeg();
  const Scene s = floorAndWall();
  SceneQueryData data;
  RobotSceneResult r;
  // Root 0.55 m in front of the wall (its face at x = 0.95), well above the floor; the hip
  // swings the shank forward (-pitch about y moves the foot towards +x).
  leg.place(Vec3(0.5, 0, 1.0), 0.0);
  EXPECT_FALSE(collideRobot(s, leg.collision, leg.data, RobotSceneRequest{}, r, data));
  leg.place(Vec3(0.5, 0, 1.0), -1.4);
  ASSERT_TRUE(collideRobot(s, leg.collision, leg.data, RobotSceneRequest{}, r, data));
  EXPECT_EQ(s.obstacle(r.obstacle).name(), "wall");
  EXPECT_EQ(r.joint, leg.model.jointId("hip"));
  // The wall is not a contact surface when filtered out.
  RobotSceneRequest floorOnly;
  floorOnly.collision.filter.mask = {true, false};
  EXPECT_FALSE(collideRobot(s, leg.collision, leg.data, floorOnly, r, data));
}

TEST(RobotScene, Hrp2HalfSittingOnTheFlatScene) {
  const std::string path = std::string(ACYCLIC_DATA_DIR) + "/robots/hrp2/hrp2.yaml";
  const RobotDescription hrp2 = loadRobotDescription(path);
  const Scene flat = loadScene(std::string(ACYCLIC_DATA_DIR) + "/scenes/flat.yaml");
  RobotData kin(hrp2.model);
  RobotCollisionData placed(hrp2.collision);
  SceneQueryData data;
  RobotSceneResult r;
  VecX q = hrp2.defaultConfiguration();  // half-sitting, soles at z = 0
  const Iso3 X0 = rootPlacement(hrp2.model, q);
  auto placeAt = [&](double dz) {
    setRootPlacement(hrp2.model, q, makeIso(Vec3(0, 0, dz)) * X0);
    forwardKinematics(hrp2.model, kin, q);
    placed.update(hrp2.model, hrp2.collision, kin);
  };
  placeAt(0.01);
  EXPECT_FALSE(collideRobot(flat, hrp2.collision, placed, RobotSceneRequest{}, r, data));
  RobotSceneDistanceResult d;
  EXPECT_NEAR(distanceRobot(flat, hrp2.collision, placed, RobotSceneDistanceRequest{}, d, data), 0.01, 2e-3);
  placeAt(-0.01);
  RobotSceneRequest all;
  all.collision.maxContacts = 1000;
  ASSERT_TRUE(collideRobot(flat, hrp2.collision, placed, all, r, data));
  // Only the feet go into the floor.
  const int rfoot = hrp2.model.frame(hrp2.model.frameId("RLEG_LINK5")).joint;
  const int lfoot = hrp2.model.frame(hrp2.model.frameId("LLEG_LINK5")).joint;
  bool right = false, left = false;
  for (const SceneHit& h : r.hits) {
    const int joint = hrp2.collision.geometry(h.object).joint;
    EXPECT_TRUE(joint == rfoot || joint == lfoot) << hrp2.collision.geometry(h.object).name;
    right |= joint == rfoot;
    left |= joint == lfoot;
  }
  EXPECT_TRUE(right && left);
}
