#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "acyclic/core/limits.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_model.hpp"
#include "robot/robot_test_utils.hpp"

using namespace acyclic;
using acyclic::test::errorOf;
using acyclic::test::robotData;
using ::testing::HasSubstr;

TEST(RobotModel, SimpleLayoutIsDepthFirstSortedByName) {
  const RobotModel m = RobotModel::fromUrdf(robotData("simple.urdf"));
  EXPECT_EQ(m.name(), "simple");
  ASSERT_EQ(m.njoints(), 5);
  EXPECT_EQ(m.joint(0).name, "root_joint");
  EXPECT_EQ(m.joint(0).type, JointType::Floating);
  EXPECT_EQ(m.joint(1).name, "a_joint");  // listed after b_joint in the file
  EXPECT_EQ(m.joint(2).name, "b_joint");
  EXPECT_EQ(m.joint(3).name, "c_joint");
  EXPECT_EQ(m.joint(4).name, "d_joint");
  EXPECT_EQ(m.joint(3).type, JointType::Prismatic);
  EXPECT_EQ(m.joint(4).type, JointType::Continuous);
  EXPECT_EQ(m.nq(), 11);
  EXPECT_EQ(m.nv(), 10);
  EXPECT_EQ(m.joint(1).idxQ, 7);
  EXPECT_EQ(m.joint(1).idxV, 6);
  EXPECT_EQ(m.joint(4).idxQ, 10);
  EXPECT_EQ(m.joint(3).parent, 2);                       // through the fixed joint b_tip_joint
  EXPECT_TRUE(m.joint(3).axis.isApprox(Vec3::UnitX()));  // normalised from (2, 0, 0)
  // Every link is a frame; b_tip is carried by b_joint's body.
  ASSERT_EQ(m.nframes(), 6);
  EXPECT_EQ(m.frame(m.frameId("b_tip")).joint, 2);
  EXPECT_EQ(m.frame(m.frameId("base")).joint, 0);
  EXPECT_EQ(m.qName(6), "root_qw");
  EXPECT_EQ(m.qName(8), "b_joint");
}

TEST(RobotModel, LimitsIncludeContinuousAsInfinite) {
  const RobotModel m = RobotModel::fromUrdf(robotData("simple.urdf"));
  EXPECT_DOUBLE_EQ(m.joint(1).lower, -1);
  EXPECT_DOUBLE_EQ(m.joint(1).upper, 1);
  EXPECT_DOUBLE_EQ(m.joint(2).velocityLimit, 3);
  EXPECT_TRUE(std::isinf(m.joint(4).lower) && m.joint(4).lower < 0);
  EXPECT_TRUE(std::isinf(m.joint(4).upper) && m.joint(4).upper > 0);
  ASSERT_EQ(m.lowerPositionLimit().size(), m.nq());
  EXPECT_DOUBLE_EQ(m.lowerPositionLimit()[9], 0.0);
  EXPECT_DOUBLE_EQ(m.upperPositionLimit()[9], 0.5);
}

TEST(RobotModel, FixedBaseHasNoRootPart) {
  UrdfOptions o;
  o.floatingBase = false;
  const RobotModel m = RobotModel::fromUrdf(robotData("simple.urdf"), o);
  EXPECT_EQ(m.nq(), 4);
  EXPECT_EQ(m.nv(), 4);
  EXPECT_EQ(m.joint(0).type, JointType::Fixed);
  EXPECT_EQ(m.joint(1).idxQ, 0);
}

TEST(RobotModel, MassAndLumpedBodyInertiaMatchHandSums) {
  const RobotModel m = RobotModel::fromUrdf(robotData("simple.urdf"));
  EXPECT_NEAR(m.totalMass(), 2 + 1 + 1 + 0.5 + 0.5 + 0.25, 1e-12);
  // b_joint's body = b_link (1 kg, COM x 0.1) + b_tip (0.5 kg at x 0.2): COM x = 0.2 / 1.5.
  const Joint& b = m.joint(2);
  EXPECT_NEAR(b.mass, 1.5, 1e-12);
  EXPECT_TRUE(b.com.isApprox(Vec3(0.2 / 1.5, 0, 0), 1e-12));
  // Parallel axis: Izz = 0.01 + 0.001 + 1 * (0.1 - c)^2 + 0.5 * (0.2 - c)^2.
  const double c = 0.2 / 1.5;
  EXPECT_NEAR(b.inertia(2, 2), 0.011 + 1 * (0.1 - c) * (0.1 - c) + 0.5 * (0.2 - c) * (0.2 - c), 1e-12);
  EXPECT_NEAR(b.inertia(0, 0), 0.011, 1e-12);
  // Per-link inertials are kept on the frames.
  EXPECT_NEAR(m.frame(m.frameId("a_link")).mass, 1.0, 1e-12);
  EXPECT_TRUE(m.frame(m.frameId("a_link")).com.isApprox(Vec3(0, 0, -0.2)));
}

TEST(RobotModel, VendorLikeUrdfLoads) {
  UrdfOptions o;
  o.packageDirs = {robotData("vendor")};  // a folder holding vendor_description/
  const RobotModel m = RobotModel::fromUrdf(robotData("vendor/vendor_description/urdf/vendor.urdf"), o);
  EXPECT_EQ(m.njoints(), 3);  // root + arm + hand (four fixed joints merged)
  EXPECT_EQ(m.nframes(), 7);
  EXPECT_EQ(m.frame(m.frameId("camera_link")).joint, 0);
  EXPECT_TRUE(m.frame(m.frameId("camera_link")).X_JF.translation().isApprox(Vec3(0.1, 0, 0.3)));
  EXPECT_EQ(m.frame(m.frameId("tool_link")).joint, 2);
  EXPECT_NEAR(m.totalMass(), 11.0, 1e-12);
  ASSERT_EQ(m.collisionElements().size(), 6u);
  EXPECT_EQ(m.collisionElements()[0].name, "base_dae");
  EXPECT_EQ(m.collisionElements()[1].name, "base_link/1");
  EXPECT_THAT(m.collisionElements()[0].meshPath, HasSubstr("vendor_description/meshes/part.dae"));
  EXPECT_TRUE(m.collisionElements()[0].scale.isApprox(Vec3(10, 10, 10)));
  // Relative mesh path resolved against the URDF's folder.
  EXPECT_THAT(m.collisionElements()[3].meshPath, HasSubstr("vendor_description/meshes/part_ascii.stl"));
}

TEST(RobotModel, PackageDirNamedLikeThePackageAndRosPackagePath) {
  UrdfOptions o;
  o.packageDirs = {robotData("vendor/vendor_description/")};  // the package folder itself
  EXPECT_NO_THROW(RobotModel::fromUrdf(robotData("vendor/vendor_description/urdf/vendor.urdf"), o));
  const char* old = std::getenv("ROS_PACKAGE_PATH");
  const std::string saved = old ? old : "";
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + robotData("vendor")).c_str(), 1);
  EXPECT_NO_THROW(RobotModel::fromUrdf(robotData("vendor/vendor_description/urdf/vendor.urdf")));
  if (old)
    ::setenv("ROS_PACKAGE_PATH", saved.c_str(), 1);
  else
    ::unsetenv("ROS_PACKAGE_PATH");
}

TEST(RobotModel, MissingUrdfNamesTheFile) {
  const std::string msg = errorOf([] { RobotModel::fromUrdf("/nonexistent/robot.urdf"); });
  EXPECT_EQ(msg, "/nonexistent/robot.urdf: file not found");
}

TEST(RobotModel, MalformedXmlNamesFileAndParserMessage) {
  const std::string path = robotData("bad/malformed.urdf");
  const std::string msg = errorOf([&] { RobotModel::fromUrdf(path); });
  EXPECT_THAT(msg, HasSubstr(path + ": malformed URDF: "));
  EXPECT_THAT(msg, HasSubstr("end tag"));  // the XML parser's own diagnostic is carried over
}

TEST(RobotModel, UnknownPackageMeshNamesUriLinkAndFile) {
  const std::string path = robotData("bad/unknown_mesh.urdf");
  const std::string msg = errorOf([&] { RobotModel::fromUrdf(path); });
  EXPECT_THAT(msg, HasSubstr(path));
  EXPECT_THAT(msg, HasSubstr("link 'base' collision mesh"));
  EXPECT_THAT(msg, HasSubstr("cannot resolve mesh URI 'package://nowhere_pkg/meshes/missing.stl'"));
  EXPECT_THAT(msg, HasSubstr("package 'nowhere_pkg'"));
}

TEST(RobotModel, MissingRelativeMeshNamesUri) {
  const std::string path = robotData("bad/missing_relative_mesh.urdf");
  const std::string msg = errorOf([&] { RobotModel::fromUrdf(path); });
  EXPECT_THAT(msg, HasSubstr("cannot resolve mesh URI 'meshes/missing.stl'"));
  EXPECT_THAT(msg, HasSubstr("link 'base'"));
}

TEST(RobotModel, UnknownNamesAreReported) {
  const RobotModel m = RobotModel::fromUrdf(robotData("simple.urdf"));
  EXPECT_EQ(errorOf([&] { m.jointId("elbow"); }), "unknown joint 'elbow' in robot 'simple'");
  EXPECT_EQ(errorOf([&] { m.jointId("b_tip_joint"); }),
            "joint 'b_tip_joint' of robot 'simple' is a fixed joint (merged into its parent body)");
  EXPECT_EQ(errorOf([&] { m.frameId("hand"); }), "unknown frame (link) 'hand' in robot 'simple'");
  EXPECT_EQ(m.jointId("c_joint"), 3);
  EXPECT_TRUE(m.isAncestor(2, 4));
  EXPECT_FALSE(m.isAncestor(1, 4));
}

TEST(RobotModel, UnsupportedJointTypeIsAnInputError) {
  const std::string xml = R"(<robot name="p"><link name="a"/><link name="b"/>
    <joint name="pl" type="planar"><parent link="a"/><child link="b"/></joint></robot>)";
  EXPECT_EQ(errorOf([&] { RobotModel::fromUrdfString(xml, "p.urdf"); }),
            "p.urdf: joint 'pl': planar joints are not supported");
}

TEST(RobotModel, HrpAndHyqHaveTheDocumentedSizes) {
  const RobotModel hrp2 = RobotModel::fromUrdf(acyclic::test::dataDir("hrp2/hrp2.urdf"));
  EXPECT_EQ(hrp2.nq(), 37);
  EXPECT_EQ(hrp2.nv(), 36);
  EXPECT_NEAR(hrp2.totalMass(), 56.87, 0.01);  // FACTS 2.7
  // Depth-first, children sorted by name: CHEST < LLEG < RLEG under BODY; HEAD < LARM < RARM under the torso.
  EXPECT_EQ(hrp2.joint(1).name, "CHEST_JOINT0");
  EXPECT_EQ(hrp2.joint(3).name, "HEAD_JOINT0");
  EXPECT_EQ(hrp2.joint(5).name, "LARM_JOINT0");
  EXPECT_EQ(hrp2.joint(12).name, "RARM_JOINT0");
  EXPECT_EQ(hrp2.joint(19).name, "LLEG_JOINT0");
  EXPECT_EQ(hrp2.joint(25).name, "RLEG_JOINT0");
  const RobotModel hyq = RobotModel::fromUrdf(acyclic::test::dataDir("hyq/hyq.urdf"));
  EXPECT_EQ(hyq.nq(), 19);
  EXPECT_EQ(hyq.nv(), 18);
  EXPECT_NEAR(hyq.totalMass(), 86.77, 0.01);  // FACTS 1.3
  // LF, LH, RF, RH as pinocchio/hpp order the ERD model (FACTS 1.2).
  EXPECT_EQ(hyq.joint(1).name, "lf_haa_joint");
  EXPECT_EQ(hyq.joint(4).name, "lh_haa_joint");
  EXPECT_EQ(hyq.joint(7).name, "rf_haa_joint");
  EXPECT_EQ(hyq.joint(10).name, "rh_haa_joint");
}

TEST(RobotModel, FileUriAndAbsolutePaths) {
  const std::string mesh = robotData("vendor/vendor_description/meshes/part.obj");
  const std::string xml = "<robot name=\"f\"><link name=\"a\"><collision><geometry><mesh filename=\"file://" + mesh +
                          "\"/></geometry></collision></link></robot>";
  const RobotModel m = RobotModel::fromUrdfString(xml, "/somewhere/f.urdf");
  ASSERT_EQ(m.collisionElements().size(), 1u);
  EXPECT_EQ(m.collisionElements()[0].meshPath, mesh);
  EXPECT_EQ(m.collisionElements()[0].meshUri, "file://" + mesh);
}

namespace {
// A serial chain of `links` links (links - 1 revolute joints, some fixed), each with a mass.
std::string chainUrdf(int links) {
  std::string s = "<robot name='chain'>\n";
  for (int i = 0; i < links; ++i)
    s += "<link name='l" + std::to_string(i) +
         "'><inertial><mass value='1'/><inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link>\n";
  for (int i = 1; i < links; ++i)
    s +=
        "<joint name='j" + std::to_string(i) + "' type='" + (i % 5 == 0 ? "fixed" : "revolute") + "'><parent link='l" +
        std::to_string(i - 1) + "'/><child link='l" + std::to_string(i) +
        "'/><origin xyz='0 0 0.01'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint>\n";
  return s + "</robot>\n";
}
}  // namespace

TEST(RobotModel, LongChainsBuildWithoutRecursion) {
  // 7000 links overflowed the stack (one recursive call per link); the limit is 10000.
  const RobotModel m = RobotModel::fromUrdfString(chainUrdf(limits::kMaxLinks), "chain.urdf");
  EXPECT_EQ(m.nframes(), limits::kMaxLinks);
  EXPECT_EQ(m.njoints(), 1 + (limits::kMaxLinks - 1) - (limits::kMaxLinks - 1) / 5);
  EXPECT_DOUBLE_EQ(m.totalMass(), limits::kMaxLinks);
  // Depth-first order: joint k is the k-th movable joint down the chain.
  EXPECT_EQ(m.joint(1).name, "j1");
  EXPECT_EQ(m.joint(5).name, "j6");
  EXPECT_EQ(m.frame(m.frameId("l5")).joint, m.jointId("j4"));
  EXPECT_EQ(errorOf([] { RobotModel::fromUrdfString(chainUrdf(limits::kMaxLinks + 1), "chain.urdf"); }),
            "chain.urdf: link: 10001 links, above the limit of 10000 (resource policy, docs/reliability.md)");
}

TEST(RobotModel, NonFiniteAndDegenerateValuesNameTheirElement) {
  auto urdf = [](const std::string& limit, const std::string& scale) {
    return "<robot name='r'><link name='a'><collision><geometry><mesh filename='" + robotData("") +
           "../meshes/cube.obj' scale='" + scale +
           "'/></geometry></collision></link><link name='b'/><joint name='j1' type='revolute'><parent link='a'/>"
           "<child link='b'/><axis xyz='0 0 1'/><limit " +
           limit + " effort='1' velocity='1'/></joint></robot>";
  };
  EXPECT_THAT(errorOf([&] { RobotModel::fromUrdfString(urdf("lower='nan' upper='1'", "1 1 1"), "r.urdf"); }),
              HasSubstr("r.urdf: malformed URDF: lower value (nan) is not a valid float (Could not parse limit element "
                        "for joint [j1])"));
  EXPECT_THAT(
      errorOf([&] { RobotModel::fromUrdfString(urdf("lower='-1' upper='1'", "0 0 0"), "r.urdf"); }),
      HasSubstr("r.urdf: link 'a' collision 0 scale: expected 3 finite factors with 0 < |factor| <= 1000, got 0 0 0"));
  EXPECT_THAT(errorOf([&] { RobotModel::fromUrdfString(urdf("lower='-1' upper='1'", "1e300 1 1"), "r.urdf"); }),
              HasSubstr("got 1e+300 1 1"));
  EXPECT_THAT(errorOf([&] { RobotModel::fromUrdfString(urdf("lower='2' upper='1'", "1 1 1"), "r.urdf"); }),
              HasSubstr("r.urdf: joint 'j1' limit: lower limit 2 exceeds upper 1"));
}
