#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <regex>

#include "acyclic/core/files.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/robot/self_collision.hpp"
#include "robot/robot_test_utils.hpp"

using namespace acyclic;
using acyclic::test::dataDir;
using acyclic::test::errorOf;
using ::testing::HasSubstr;

namespace {
// Writes a variant of a shipped description next to it (so relative paths still resolve),
// replacing `from` by `to`; returns its path.
std::string variant(const std::string& robot, const std::string& from, const std::string& to) {
  const std::string src = dataDir(robot + "/" + robot + ".yaml");
  std::string text = readFile(src);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  // One file per test: ctest runs the tests of this program in parallel processes.
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  static int counter = 0;
  const std::string out =
      ::testing::TempDir() + "/acyclic_" + info->name() + "_" + std::to_string(++counter) + "_" + robot + ".yaml";
  std::string urdf = dataDir(robot + "/" + robot + ".urdf");
  text = std::regex_replace(text, std::regex("urdf: " + robot + ".urdf"), "urdf: " + urdf);
  text = std::regex_replace(text, std::regex("srdf: " + robot + ".srdf"),
                            "srdf: " + dataDir(robot + "/" + robot + ".srdf"));
  std::ofstream(out) << text;
  return out;
}

// YamlReader adds " (line N)" after the field; compare without it.
std::string noLine(const std::string& msg) { return std::regex_replace(msg, std::regex(" \\(line [0-9]+\\)"), ""); }

std::vector<std::string> jointNames(const RobotModel& m, const Limb& l) {
  std::vector<std::string> out;
  for (int j : l.joints) out.push_back(m.joint(j).name);
  return out;
}
}  // namespace

TEST(RobotDescription, Hrp2LoadsWithLimbsPosturesAndTrunk) {
  const RobotDescription d = loadRobotDescription(dataDir("hrp2/hrp2.yaml"));
  EXPECT_EQ(d.name, "hrp2");
  ASSERT_EQ(d.limbs.size(), 4u);
  const Limb& rleg = d.limb("rleg");
  EXPECT_EQ(jointNames(d.model, rleg), (std::vector<std::string>{"RLEG_JOINT0", "RLEG_JOINT1", "RLEG_JOINT2",
                                                                 "RLEG_JOINT3", "RLEG_JOINT4", "RLEG_JOINT5"}));
  EXPECT_EQ(rleg.qIndices.front(), d.model.joint(d.model.jointId("RLEG_JOINT0")).idxQ);
  EXPECT_EQ(rleg.vIndices.back(), d.model.joint(d.model.jointId("RLEG_JOINT5")).idxV);
  EXPECT_EQ(rleg.contactType, ContactType::Surface);
  EXPECT_TRUE(rleg.soleSize.isApprox(Eigen::Vector2d(0.18, 0.10)));
  EXPECT_TRUE(rleg.effectorOffset.isApprox(Vec3(0, 0, -0.105)));
  const Limb& larm = d.limb("larm");
  EXPECT_EQ(jointNames(d.model, larm).size(), 6u);  // the gripper hangs below the wrist frame
  EXPECT_EQ(larm.heuristic, "efort");
  ASSERT_EQ(d.extraRootJoints.size(), 2u);
  EXPECT_EQ(d.model.joint(d.extraRootJoints[0]).name, "CHEST_JOINT0");
  EXPECT_EQ(d.trunkVolume.size(), 5u);
  EXPECT_EQ(d.trunkVolume[0].source, "link BODY");
  EXPECT_TRUE(d.trunkVolume[0].size.isApprox(Vec3(0.25, 0.30, 0.20), 1e-9));
  EXPECT_EQ(d.postures.size(), 1u);
  EXPECT_EQ(errorOf([&] { d.limb("tail"); }), d.file + ": limbs: unknown limb 'tail' (limbs: rleg, lleg, rarm, larm)");
}

TEST(RobotDescription, Hrp2HalfSittingHasFlatSolesOnTheGround) {
  const RobotDescription d = loadRobotDescription(dataDir("hrp2/hrp2.yaml"));
  const VecX& q = d.defaultConfiguration();
  EXPECT_TRUE(withinLimits(d.model, q));
  RobotData data(d.model);
  forwardKinematics(d.model, data, q);
  for (const char* leg : {"rleg", "lleg"}) {
    const Limb& l = d.limb(leg);
    const Vec3 p = framePoint(data, l.effectorFrame, l.effectorOffset);
    EXPECT_NEAR(p.z(), 0.0, 1e-5) << leg;      // 0.105 + 0.3 (cos 26 + cos 24) = 0.648702 (FACTS 2.8)
    EXPECT_NEAR(p.x(), 0.00949, 1e-4) << leg;  // ankle 0.3 (sin 26 - sin 24) ahead of the waist
    EXPECT_NEAR(std::abs(p.y()), 0.095, 1e-9) << leg;
    EXPECT_TRUE((data.X_WF[l.effectorFrame].linear() * l.contactNormal).isApprox(Vec3::UnitZ(), 1e-5));
  }
  // CoM above the support polygon, at a plausible height (JWG: 0.8077 for the real robot).
  const Vec3 com = centerOfMass(d.model, data);
  EXPECT_LT(std::abs(com.x()), 0.08);
  EXPECT_LT(std::abs(com.y()), 1e-3);  // only the head COMs are not symmetric
  EXPECT_GT(com.z(), 0.70);
  EXPECT_LT(com.z(), 0.90);
}

TEST(RobotDescription, HyqStandingHasFeetOnTheGround) {
  const RobotDescription d = loadRobotDescription(dataDir("hyq/hyq.yaml"));
  ASSERT_EQ(d.limbs.size(), 4u);
  EXPECT_EQ(jointNames(d.model, d.limb("rh")),
            (std::vector<std::string>{"rh_haa_joint", "rh_hfe_joint", "rh_kfe_joint"}));
  EXPECT_EQ(d.limb("lf").contactType, ContactType::Point);
  const VecX& q = d.defaultConfiguration();
  EXPECT_TRUE(withinLimits(d.model, q));
  RobotData data(d.model);
  forwardKinematics(d.model, data, q);
  for (const auto& l : d.limbs) {
    const Vec3 p = framePoint(data, l.effectorFrame, l.effectorOffset);
    // FACTS 1.6: standing (haa -0.2) puts the foot centres at (+-0.3708, +-0.3241, -0.5775) from the
    // trunk; the contact points 0.021 further along the shank axis (FACTS 1.7) are at
    // (+-0.3851, +-0.3271, -0.59257), hence the root height of the posture.
    const Vec3 centre = data.X_WF[l.effectorFrame].translation();
    EXPECT_NEAR(centre.z(), 0.01507, 2e-4) << l.name;
    EXPECT_NEAR(std::abs(centre.x()), 0.3708, 2e-4) << l.name;
    EXPECT_NEAR(std::abs(centre.y()), 0.3241, 2e-4) << l.name;
    EXPECT_NEAR(p.z(), 0.0, 2e-4) << l.name;
    EXPECT_NEAR(std::abs(p.x()), 0.3851, 2e-4) << l.name;
    EXPECT_NEAR(std::abs(p.y()), 0.3271, 2e-4) << l.name;
  }
  ASSERT_EQ(d.trunkVolume.size(), 1u);
  EXPECT_TRUE(d.trunkVolume[0].size.isApprox(Vec3(0.9, 0.3, 0.2), 1e-9));
}

TEST(RobotDescription, ReferencePosturesAreFreeOfSelfCollision) {
  for (const char* robot : {"hrp2/hrp2.yaml", "hyq/hyq.yaml"}) {
    const RobotDescription d = loadRobotDescription(dataDir(robot));
    RobotData data(d.model);
    RobotCollisionData cd(d.collision);
    ASSERT_GT(d.collision.selfCollisionPairs().size(), 10u) << robot;
    for (const auto& p : d.postures) {
      forwardKinematics(d.model, data, p.q);
      cd.update(d.model, d.collision, data);
      SelfCollisionResult r;
      selfCollision(d.model, d.collision, cd, {}, r);
      EXPECT_FALSE(r.collision) << robot << " " << p.name << ": "
                                << (r.collision ? d.collision.geometry(r.first).name + " / " +
                                                      d.collision.geometry(r.second).name
                                                : "");
      EXPECT_EQ(r.pairsTested, static_cast<int>(d.collision.selfCollisionPairs().size()));
    }
  }
}

TEST(RobotDescription, SelfCollisionIsDetectedOnHrp2) {
  // Both hip rolls at their inward limits (20 deg), legs straight: the shanks and feet cross.
  const RobotDescription d = loadRobotDescription(dataDir("hrp2/hrp2.yaml"));
  VecX q = d.defaultConfiguration();
  for (const char* j : {"RLEG_JOINT2", "RLEG_JOINT3", "RLEG_JOINT4", "LLEG_JOINT2", "LLEG_JOINT3", "LLEG_JOINT4"})
    q[d.model.joint(d.model.jointId(j)).idxQ] = 0.0;
  q[d.model.joint(d.model.jointId("RLEG_JOINT1")).idxQ] = 0.349066;
  q[d.model.joint(d.model.jointId("LLEG_JOINT1")).idxQ] = -0.349066;
  RobotData data(d.model);
  forwardKinematics(d.model, data, q);
  RobotCollisionData cd(d.collision);
  cd.update(d.model, d.collision, data);
  SelfCollisionResult r;
  selfCollision(d.model, d.collision, cd, {}, r);
  ASSERT_TRUE(r.collision);
  const std::string a = d.model.frame(d.collision.geometry(r.first).frame).name;
  const std::string b = d.model.frame(d.collision.geometry(r.second).frame).name;
  EXPECT_TRUE(a.substr(0, 4) == "LLEG" && b.substr(0, 4) == "RLEG") << a << " / " << b;
  // Restricted to the arm's geometry, nothing collides.
  const std::vector<int> arm = d.collision.geometriesOfJoints(d.limb("rarm").joints);
  ASSERT_FALSE(arm.empty());
  SelfCollisionRequest req;
  req.geometries = &arm;
  selfCollision(d.model, d.collision, cd, req, r);
  EXPECT_FALSE(r.collision);
  EXPECT_GT(r.pairsTested, 0);
}

TEST(RobotDescription, UnknownJointInALimbNamesFileFieldAndJoint) {
  const std::string path = variant("hrp2", "root_joint: RLEG_JOINT0", "root_joint: RLEG_JOINT9");
  EXPECT_EQ(noLine(errorOf([&] { loadRobotDescription(path); })),
            path + ": limbs[0].root_joint: unknown joint 'RLEG_JOINT9' in robot 'hrp2'");
}

TEST(RobotDescription, EffectorNotBelowRootJoint) {
  const std::string path = variant("hrp2", "effector_frame: RLEG_LINK5", "effector_frame: LLEG_LINK5");
  EXPECT_EQ(noLine(errorOf([&] { loadRobotDescription(path); })),
            path + ": limbs[0].effector_frame: limb 'rleg': frame 'LLEG_LINK5' is not below joint 'RLEG_JOINT0'");
}

TEST(RobotDescription, BadQuaternionInAPosture) {
  const std::string path = variant("hyq", "quaternion: [0, 0, 0, 1]", "quaternion: [0, 0, 0, 3]");
  const std::string msg = errorOf([&] { loadRobotDescription(path); });
  EXPECT_THAT(msg, HasSubstr("(line "));
  EXPECT_THAT(noLine(msg), HasSubstr(path + ": reference_postures.standing.root.quaternion: quaternion norm is 3"));
  EXPECT_THAT(msg, HasSubstr("expected a unit quaternion"));
}

TEST(RobotDescription, PostureOutsideLimitsOrUnknownJoint) {
  const std::string p1 = variant("hyq", "lf_kfe_joint: -1.5", "lf_kfe_joint: 1.5");
  EXPECT_THAT(noLine(errorOf([&] { loadRobotDescription(p1); })),
              HasSubstr(p1 + ": reference_postures.standing.joints.lf_kfe_joint: value 1.5 outside the limits"));
  const std::string p2 = variant("hyq", "lf_kfe_joint: -1.5", "lf_knee: -1.5");
  EXPECT_EQ(noLine(errorOf([&] { loadRobotDescription(p2); })),
            p2 + ": reference_postures.standing.joints.lf_knee: unknown joint 'lf_knee' in robot 'hyq'");
}

TEST(RobotDescription, UnknownYamlKey) {
  const std::string path = variant("hyq", "floating_base: true", "floating_bsae: true");
  EXPECT_THAT(noLine(errorOf([&] { loadRobotDescription(path); })), HasSubstr(path + ": floating_bsae: unknown key"));
  const std::string p2 = variant("hyq", "contact_type: point\n    heuristic", "contact_type: point\n    heuristics");
  EXPECT_THAT(noLine(errorOf([&] { loadRobotDescription(p2); })), HasSubstr(p2 + ": limbs[0].heuristics: unknown key"));
}

TEST(RobotDescription, BadEnumsAndMissingFiles) {
  const std::string p1 = variant("hyq", "heuristic: manipulability", "heuristic: fastest");
  // The heuristic is a name of the contact layer, which checks it (loadProblem, validate:
  // tests/io/test_problem_io.cpp, tests/planner/test_planner.cpp); the description keeps it.
  EXPECT_EQ(loadRobotDescription(p1).limbs[0].heuristic, "fastest");
  const std::string p2 = variant("hyq", "contact_type: point", "contact_type: line");
  EXPECT_EQ(noLine(errorOf([&] { loadRobotDescription(p2); })),
            p2 + ": limbs[0].contact_type: expected 'point' or 'surface', got 'line'");
  const std::string p3 = variant("hyq", "default_posture: standing", "default_posture: sitting");
  EXPECT_EQ(noLine(errorOf([&] { loadRobotDescription(p3); })), p3 + ": default_posture: unknown posture 'sitting'");
  EXPECT_THAT(errorOf([] { loadRobotDescription("/nonexistent/robot.yaml"); }), HasSubstr("/nonexistent/robot.yaml"));
}

TEST(RobotDescription, RomAndTrunkBoxesResolve) {
  const std::string p1 =
      variant("hyq", "heuristic: manipulability", "heuristic: manipulability\n    rom: roms/none.obj");
  EXPECT_THAT(noLine(errorOf([&] { loadRobotDescription(p1); })), HasSubstr(p1 + ": limbs[0].rom: file not found: "));
  const std::string p2 =
      variant("hyq", "links: [trunk]",
              "links: [trunk]\n  boxes: [{frame: lf_foot, center: [0, 0, 0.1], size: [0.1, 0.2, 0.3]}]");
  const RobotDescription d = loadRobotDescription(p2);
  ASSERT_EQ(d.trunkVolume.size(), 2u);
  EXPECT_EQ(d.trunkVolume[1].source, "box lf_foot");
  // In the root frame at the standing posture with the root at identity: the lf foot is at
  // (0.3708, 0.3241, -0.5775) and its frame axes are not the trunk's, so compare through FK.
  VecX q = d.defaultConfiguration();
  setRootPlacement(d.model, q, Iso3::Identity());
  RobotData data(d.model);
  forwardKinematics(d.model, data, q);
  const int foot = d.model.frameId("lf_foot");
  EXPECT_TRUE(d.trunkVolume[1].X_RB.translation().isApprox(data.X_WF[foot] * Vec3(0, 0, 0.1), 1e-12));
  EXPECT_TRUE(d.trunkVolume[1].size.isApprox(Vec3(0.1, 0.2, 0.3)));
  const std::string p3 = variant("hyq", "links: [trunk]", "links: [lf_hipassembly]");
  EXPECT_EQ(noLine(errorOf([&] { loadRobotDescription(p3); })),
            p3 + ": trunk_volume.links[0]: link 'lf_hipassembly' has no collision geometry");
}
