// The shipped descriptions of the unmodified example-robot-data URDFs
// (data/robots/example-robot-data/*.yaml) and their problems, with the package search path
// pointed at example-robot-data and hpp-environments (ACYCLIC_EXTERNAL_DATA,
// support/external_data.hpp). Skipped, saying why, where that data is absent.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "acyclic/core/error.hpp"
#include "acyclic/io/problem_io.hpp"
#include "acyclic/planner/planner.hpp"
#include "acyclic/planner/verify.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "io/seed_runs.hpp"
#include "support/external_data.hpp"

using namespace acyclic;

namespace {

RobotDescription loadErd(const std::string& robot) {
  return loadRobotDescription(std::string(ACYCLIC_DATA_DIR) + "/robots/example-robot-data/" + robot + ".yaml");
}

// The lowest contact point of the default posture lies on z = 0 within `tol` after shifting the
// root by `rootZ` - (the posture's root height).
double lowestContactZ(const RobotDescription& d) {
  RobotData data(d.model);
  forwardKinematics(d.model, data, d.defaultConfiguration());
  double z = 1e9;
  for (const Limb& l : d.limbs) z = std::min(z, (data.X_WF[l.effectorFrame] * l.effectorOffset).z());
  return z;
}

}  // namespace

TEST(RealRobots, FourDescriptionsLoadFromThePackageSearchPath) {
  ACYCLIC_REQUIRE_EXTERNAL_PACKAGES();
  const RobotDescription hyq = loadErd("hyq");
  EXPECT_EQ(hyq.limbs.size(), 4u);
  EXPECT_NEAR(hyq.model.totalMass(), 86.77, 0.05);
  // The SRDF's "standing" group_state: root at 0.5775, knees at -1.5 / 1.5.
  EXPECT_NEAR(rootPlacement(hyq.model, hyq.defaultConfiguration()).translation().z(), 0.5775, 1e-12);
  EXPECT_DOUBLE_EQ(hyq.defaultConfiguration()[hyq.model.joint(hyq.model.jointId("lf_kfe_joint")).idxQ], -1.5);
  const RobotDescription solo = loadErd("solo12");
  EXPECT_EQ(solo.limbs.size(), 4u);
  // joint_limits narrowed the URDF's +-10 rad.
  const Joint& kfe = solo.model.joint(solo.model.jointId("FL_KFE"));
  EXPECT_DOUBLE_EQ(kfe.lower, -2.8);
  EXPECT_DOUBLE_EQ(kfe.upper, 0.0);
  const RobotDescription anymal = loadErd("anymal_c");
  EXPECT_EQ(anymal.limbs.size(), 4u);
  const RobotDescription talos = loadErd("talos");
  ASSERT_EQ(talos.limbs.size(), 3u);
  // Talos' soles are fixed child frames without geometry; the foot mesh is on the effector body.
  const Limb& rleg = talos.limb("rleg");
  EXPECT_TRUE(talos.collision.geometriesOfFrame(rleg.effectorFrame).empty());
  EXPECT_EQ(rleg.effectorBody, talos.model.frame(talos.model.frameId("leg_right_6_link")).joint);
  EXPECT_FALSE(talos.collision.geometriesOfJoints({rleg.effectorBody}).empty());
  // half_sitting puts the soles on z = 0.
  EXPECT_NEAR(lowestContactZ(talos), 0.0, 1e-3);
}

TEST(RealRobots, AnUnresolvedPackageNamesTheUriAndTheSearchPath) {
  unsetenv("ROS_PACKAGE_PATH");
  unsetenv("AMENT_PREFIX_PATH");
  unsetenv("CMAKE_PREFIX_PATH");
  try {
    loadErd("hyq");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("hyq.yaml: urdf"), std::string::npos) << what;
    EXPECT_NE(what.find("cannot resolve 'package://example-robot-data/robots/hyq_description/robots/"
                        "hyq_no_sensors.urdf'"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("ROS_PACKAGE_PATH"), std::string::npos) << what;
  }
}

TEST(RealRobots, HyqOnFlatGroundAndOnDarpareducedPlansAndVerifies) {
  ACYCLIC_REQUIRE_EXTERNAL_PACKAGES();
  for (const char* name : {"hyq_erd_flat", "hyq_erd_darpareduced"}) {
    Problem problem = loadProblem(std::string(ACYCLIC_DATA_DIR) + "/problems/" + name + ".yaml");
    // fraction_of_weight: 0.005 of HyQ's weight.
    EXPECT_NEAR(problem.parameters.robustness, 0.005 * problem.robot->model.totalMass() * 9.81, 1e-9);
    const test::SeedRuns runs = test::solveAndVerifySeeds(problem, 3, name);
    EXPECT_GE(runs.solved, 2) << name << ":" << runs.failures;
  }
}
