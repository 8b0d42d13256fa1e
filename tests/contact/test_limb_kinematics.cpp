// LimbChain against the robot module's whole-body kinematics, and the IK projection (issue 5:
// converges to reachable targets for HRP-2 and HyQ legs, never leaves the joint limits).
#include <gtest/gtest.h>

#include "acyclic/contact/limb_kinematics.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "contact/contact_test_utils.hpp"

using namespace acyclic;

namespace {

LimbVector randomLimbJoints(const LimbChain& chain, Rng& rng) {
  LimbVector q(chain.size());
  for (int i = 0; i < chain.size(); ++i) q[i] = rng.uniform(chain.lower()[i], chain.upper()[i]);
  return q;
}

void checkChainMatchesRobot(const RobotDescription& d, const std::string& limbName) {
  const Limb& limb = d.limb(limbName);
  LimbChain chain(d.model, limb);
  RobotData data(d.model);
  Rng rng(3);
  Mat6X J;
  LimbJacobian Jl;
  for (int k = 0; k < 20; ++k) {
    VecX q = randomConfiguration(d.model, rng);
    forwardKinematics(d.model, data, q);
    LimbVector ql;
    chain.get(q, ql);
    chain.setBase(data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
    chain.update(ql);
    const Iso3 X_WE = data.X_WF[static_cast<std::size_t>(limb.effectorFrame)];
    EXPECT_LT((chain.X_WE().matrix() - X_WE.matrix()).norm(), 1e-9) << limbName;
    EXPECT_LT((chain.X_WC().translation() - X_WE * limb.effectorOffset).norm(), 1e-9);
    EXPECT_LT((chain.X_WC().linear().col(2) - X_WE.linear() * limb.contactNormal.normalized()).norm(), 1e-9);
    frameJacobian(d.model, data, limb.effectorFrame, J, limb.effectorOffset);
    chain.jacobian(Jl);
    for (int i = 0; i < chain.size(); ++i)
      EXPECT_LT((Jl.col(i) - J.col(limb.vIndices[static_cast<std::size_t>(i)])).norm(), 1e-9) << limbName << " " << i;
  }
}

// IK towards the contact frame of random in-limit limb configurations (inside the limb's
// reachable hull by definition), warm-started from the database sample nearest to the target
// in position and orientation, as the contact generator warm-starts from a nearby candidate.
double ikSuccessRate(const RobotDescription& d, const std::string& limbName, int trials) {
  const Limb& limb = d.limb(limbName);
  const LimbSampleDatabase& db = test::database(d, limbName);
  LimbChain chain(d.model, limb);
  RobotData data(d.model);
  const VecX q0 = d.defaultConfiguration();
  forwardKinematics(d.model, data, q0);
  chain.setBase(data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
  const Iso3 X_WL = chain.X_WL();
  Rng rng(42);
  int ok = 0;
  const bool pose = limb.contactType == ContactType::Surface;
  for (int k = 0; k < trials; ++k) {
    const LimbVector qt = randomLimbJoints(chain, rng);
    chain.update(qt);
    IkTarget target;
    target.position = chain.X_WC().translation();
    if (pose) {
      target.kind = IkTarget::Kind::Pose;
      target.rotation = chain.X_WC().linear();
    }
    const Iso3 X_LT = X_WL.inverse() * chain.X_WC();
    int best = 0;
    double bestCost = 1e300;
    for (int i = 0; i < db.size(); ++i) {
      double c = (db.position(i) - X_LT.translation()).norm();
      if (pose) c += 0.2 * db.orientation(i).angularDistance(Quat(X_LT.linear()));
      if (c < bestCost) {
        bestCost = c;
        best = i;
      }
    }
    LimbVector q;
    db.joints(best, q);
    IkResult r;
    const bool converged = solveIk(chain, target, IkParameters(), q, r);
    EXPECT_TRUE(chain.withinLimits(q, 0.0)) << limbName << " trial " << k;
    if (converged) {
      chain.update(q);
      EXPECT_LE((chain.X_WC().translation() - target.position).norm(), 1e-4);
      if (pose) EXPECT_LE(logSO3(target.rotation * chain.X_WC().linear().transpose()).norm(), 1e-3);
      ++ok;
    }
  }
  return static_cast<double>(ok) / trials;
}

}  // namespace

TEST(LimbChain, MatchesWholeBodyKinematicsHrp2) {
  for (const char* l : {"rleg", "lleg", "rarm", "larm"}) checkChainMatchesRobot(test::hrp2(), l);
}

TEST(LimbChain, MatchesWholeBodyKinematicsHyq) {
  for (const char* l : {"lf", "rf", "lh", "rh"}) checkChainMatchesRobot(test::hyq(), l);
}

TEST(LimbChain, RejectsLimbsItCannotHandle) {
  Limb limb = test::hyq().limb("lf");
  limb.joints.assign(kMaxLimbJoints + 1, limb.joints[0]);
  try {
    LimbChain chain(test::hyq().model, limb);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("limb 'lf': 13 joints, expected 1 to 12"), std::string::npos) << e.what();
  }
}

TEST(InverseKinematics, ConvergesForHrp2Legs) {
  for (const char* l : {"rleg", "lleg"}) {
    const double rate = ikSuccessRate(test::hrp2(), l, 200);
    RecordProperty(std::string("success_") + l, std::to_string(rate));
    EXPECT_GE(rate, 0.95) << l;
  }
}

TEST(InverseKinematics, ConvergesForHyqLegs) {
  for (const char* l : {"lf", "rf", "lh", "rh"}) {
    const double rate = ikSuccessRate(test::hyq(), l, 200);
    RecordProperty(std::string("success_") + l, std::to_string(rate));
    EXPECT_GE(rate, 0.95) << l;
  }
}

TEST(InverseKinematics, UnreachableTargetStaysWithinLimits) {
  const RobotDescription& d = test::hrp2();
  LimbChain chain(d.model, d.limb("rleg"));
  RobotData data(d.model);
  forwardKinematics(d.model, data, d.defaultConfiguration());
  chain.setBase(data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
  LimbVector q;
  chain.get(d.defaultConfiguration(), q);
  IkTarget target;
  target.position = Vec3(3, 0, -2);  // far out of reach
  IkResult r;
  IkParameters p;
  EXPECT_FALSE(solveIk(chain, target, p, q, r));
  EXPECT_LE(r.iterations, p.maxIterations);
  EXPECT_TRUE(chain.withinLimits(q, 0.0));
  EXPECT_GT(r.positionError, 1.0);
}

TEST(InverseKinematics, AlignContactRotationKeepsYaw) {
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3::UnitZ()).toRotationMatrix() *
                 Eigen::AngleAxisd(0.3, Vec3::UnitX()).toRotationMatrix();
  const Mat3 A = alignContactRotation(R, Vec3::UnitZ());
  EXPECT_LT((A.col(2) - Vec3::UnitZ()).norm(), 1e-12);
  // The x axis keeps its heading (yaw 0.7) once projected on the horizontal plane.
  EXPECT_NEAR(std::atan2(A(1, 0), A(0, 0)), 0.7, 1e-9);
}
