// LimbChain against the robot module's whole-body kinematics, and the IK projection (issue 5:
// converges to reachable targets for HRP-2 and HyQ legs, never leaves the joint limits).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "acyclic/contact/limb_kinematics.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/reachability/rom_builder.hpp"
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
  const VecX q0 = d.defaultConfiguration();
  test::placeBase(chain, d, q0);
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
      if (pose) {
        EXPECT_LE(logSO3(target.rotation * chain.X_WC().linear().transpose()).norm(), 1e-3);
      }
      ++ok;
    }
  }
  return static_cast<double>(ok) / trials;
}

// Position-only IK towards random points inside the limb's shipped ROM (the convex hull of its
// reachable contact points, data/robots/<robot>/roms/<limb>.obj, limb-root frame), drawn
// uniformly by rejection in the hull's bounding box (fixed seed). The hull of a leg's workspace
// also holds unreachable points (the workspace is not convex: e.g. near the hip, inside the
// knee's minimum reach), so a target counts as reachable when a database sample's contact point
// lies within kReachEvidence of it. Warm starts: the joints of the sample nearest to the target
// (as the planner starts the IK from a candidate sample) and, for comparison, the default posture.
// Every returned configuration must be within the joint limits, reachable target or not.
struct RomIkRates {
  int targets = 0, hullPoints = 0;
  double fromSample = 0;   // over the reachable targets
  double fromDefault = 0;  // over the reachable targets
  double allHull = 0;      // from the nearest sample, over every hull point drawn
};

constexpr double kReachEvidence = 0.01;  // m

RomIkRates romTargetRates(const RobotDescription& d, const std::string& robot, const std::string& limbName,
                          int targets) {
  const Limb& limb = d.limb(limbName);
  const ConvexPolytope rom =
      loadRomMesh(std::string(ACYCLIC_DATA_DIR) + "/robots/" + robot + "/roms/" + limbName + ".obj");
  EXPECT_GE(rom.faceCount(), 4);
  const LimbSampleDatabase& db = test::database(d, limbName);
  LimbChain chain(d.model, limb);
  const VecX q0 = d.defaultConfiguration();
  test::placeBase(chain, d, q0);
  const Iso3 X_WL = chain.X_WL();
  LimbVector qDefault;
  chain.get(q0, qDefault);
  Vec3 lo = rom.mesh.vertices[0], hi = lo;
  for (const Vec3& v : rom.mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  // One IK solve; checks the limits and, when converged, the reached position.
  auto solve = [&](const IkTarget& target, LimbVector q, int k) {
    IkResult r;
    const bool converged = solveIk(chain, target, IkParameters(), q, r);
    EXPECT_TRUE(chain.withinLimits(q, 0.0)) << limbName << " target " << k;
    if (converged) {
      chain.update(q);
      EXPECT_LE((chain.X_WC().translation() - target.position).norm(), 1e-4) << limbName << " target " << k;
    }
    return converged;
  };
  Rng rng(7);
  RomIkRates rates;
  int okSample = 0, okDefault = 0, okHull = 0;
  while (rates.targets < targets && rates.hullPoints < 50 * targets) {
    Vec3 pL;
    do {
      for (int a = 0; a < 3; ++a) pL[a] = rng.uniform(lo[a], hi[a]);
    } while (!rom.contains(pL, 0.0));
    ++rates.hullPoints;
    int nearest = 0;
    double d2 = 1e300;
    for (int i = 0; i < db.size(); ++i) {
      const double e2 = (db.position(i) - pL).squaredNorm();
      if (e2 < d2) {
        d2 = e2;
        nearest = i;
      }
    }
    IkTarget target;  // Kind::Position
    target.position = X_WL * pL;
    LimbVector q;
    db.joints(nearest, q);
    const bool fromSample = solve(target, q, rates.hullPoints);
    okHull += fromSample ? 1 : 0;
    if (std::sqrt(d2) > kReachEvidence) continue;
    ++rates.targets;
    okSample += fromSample ? 1 : 0;
    okDefault += solve(target, qDefault, rates.hullPoints) ? 1 : 0;
  }
  rates.fromSample = static_cast<double>(okSample) / std::max(1, rates.targets);
  rates.fromDefault = static_cast<double>(okDefault) / std::max(1, rates.targets);
  rates.allHull = static_cast<double>(okHull) / std::max(1, rates.hullPoints);
  return rates;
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

// The variant: random position targets inside the ROM hull (fixed seed), >= 95 %
// success for HRP-2 and HyQ legs on the reachable ones, never a configuration outside the
// limits. The other two rates are recorded, not asserted: pure IK from the default posture
// (one warm start cannot cross a leg's workspace) and every hull point (the unreachable
// ones included).
TEST(InverseKinematics, ConvergesToRandomRomTargetsForHrp2AndHyqLegs) {
  struct Case {
    const RobotDescription* d;
    const char* robot;
    const char* limb;
  };
  const Case cases[] = {{&test::hrp2(), "hrp2", "rleg"}, {&test::hrp2(), "hrp2", "lleg"}, {&test::hyq(), "hyq", "lf"},
                        {&test::hyq(), "hyq", "rf"},     {&test::hyq(), "hyq", "lh"},     {&test::hyq(), "hyq", "rh"}};
  for (const Case& c : cases) {
    const RomIkRates r = romTargetRates(*c.d, c.robot, c.limb, 200);
    const std::string name = std::string(c.robot) + "_" + c.limb;
    RecordProperty("sample_start_" + name, std::to_string(r.fromSample));
    RecordProperty("default_start_" + name, std::to_string(r.fromDefault));
    RecordProperty("all_hull_points_" + name, std::to_string(r.allHull));
    std::printf(
        "ROM targets %s %s: %d reachable of %d hull points; converged %.3f from the nearest sample, %.3f "
        "from the default posture; %.3f of all hull points\n",
        c.robot, c.limb, r.targets, r.hullPoints, r.fromSample, r.fromDefault, r.allHull);
    EXPECT_EQ(r.targets, 200) << name;
    EXPECT_GE(r.fromSample, 0.95) << name;
  }
}

TEST(InverseKinematics, UnreachableTargetStaysWithinLimits) {
  const RobotDescription& d = test::hrp2();
  LimbChain chain(d.model, d.limb("rleg"));
  test::placeBase(chain, d, d.defaultConfiguration());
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
