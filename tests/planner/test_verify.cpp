#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "acyclic/planner/verify.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/scene.hpp"
#include "planner/plan_fixture.hpp"
#include "planner/report_dump.hpp"

using namespace acyclic;

namespace {
// True when the report holds a violation of `check` at `state` whose message contains `text`.
bool has(const VerifyReport& r, int state, const std::string& check, const std::string& text) {
  for (const auto& v : r.violations)
    if (v.state == state && v.check == check && v.message.find(text) != std::string::npos) return true;
  return false;
}
using acyclic::test::dump;
}  // namespace

TEST(Verify, HandBuiltPlanPasses) {
  const test::HyqPlanFixture f;
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(r.ok()) << dump(r);
  EXPECT_EQ(r.statesChecked, 2);
}

TEST(Verify, ContactMovedOffItsSurface) {
  test::HyqPlanFixture f;
  f.plan.states[0].contacts[0].placement.translation().z() += 0.05;
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(has(r, 0, "contact", "lf: effector is 50 mm from its contact placement")) << dump(r);
  EXPECT_TRUE(has(r, 0, "contact", "lf: contact point is not on a usable scene surface")) << dump(r);
}

TEST(Verify, JointBeyondItsLimit) {
  test::HyqPlanFixture f;
  const RobotModel& m = f.problem.robot->model;
  const Joint& knee = m.joint(m.jointId("rh_kfe_joint"));
  f.plan.states[1].q[knee.idxQ] = knee.upper + 0.1;
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(has(r, 1, "limits", "joint rh_kfe_joint")) << dump(r);
}

TEST(Verify, TwoContactsBrokenAtOnce) {
  test::HyqPlanFixture f;
  f.plan.states[1].contacts.erase(f.plan.states[1].contacts.begin());  // lf as well as rh
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(has(r, 1, "transition", "2 contacts broken and 0 created")) << dump(r);
}

TEST(Verify, ComOutsideTheSupport) {
  test::HyqPlanFixture f;
  // Only the two left feet: the COM is not above the line between them.
  auto& c = f.plan.states[1].contacts;
  c = {c[0], c[2]};
  ASSERT_EQ(c[0].limb, "lf");
  ASSERT_EQ(c[1].limb, "lh");
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(has(r, 1, "equilibrium", "not in static equilibrium")) << dump(r);
}

TEST(Verify, RobustnessThresholdIsApplied) {
  test::HyqPlanFixture f;
  f.problem.parameters.robustness = 1e6;  // no stance holds a million newtons of margin
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(has(r, 0, "equilibrium", "below the threshold")) << dump(r);
}

TEST(Verify, WrongBrokeMadeFieldsAndRootOffTheGuide) {
  test::HyqPlanFixture f;
  f.plan.states[1].broke = "lf";
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(has(r, 1, "transition", "disagree with the contacts")) << dump(r);

  test::HyqPlanFixture g;
  g.plan.guide.waypoints[1].position.x() += 1.0;  // the guide goes elsewhere; roots stay at start
  g.plan.states[1].q[0] += 0.3;                   // and state 1's root moves off the path
  const VerifyReport r2 = verifyPlan(g.problem, g.plan);
  EXPECT_TRUE(has(r2, 1, "root", "does not match the root of its configuration")) << dump(r2);
}

// A guide may pass the same roots twice (a replan that steps back, then on): each state is
// matched forward along the guide from the previous one, not to the guide's nearest point.
TEST(Verify, RootsFollowAGuideThatDoublesBack) {
  auto roots = [](test::HyqPlanFixture& f, std::initializer_list<double> dx) {
    const PlanState s0 = f.plan.states[0];
    f.plan.states.clear();
    for (double x : dx) {
      PlanState s = s0;
      s.q[0] += x;  // free-flyer x
      s.root.position.x() += x;
      f.plan.states.push_back(s);
    }
  };
  auto rootViolations = [](const VerifyReport& r) {
    std::string out;
    for (const auto& v : r.violations)
      if (v.check == "root") out += std::to_string(v.state) + ": " + v.message + "\n";
    return out;
  };
  test::HyqPlanFixture f;
  f.plan.status = PlanStatus::ContactPlanningFailed;  // the goal is not reached: only the path is checked here
  RootConfiguration a = f.problem.start, b = a;
  b.position.x() += 0.1;
  f.plan.guide.waypoints = {a, b, a, b};
  roots(f, {0, 0.05, 0.1, 0.05, 0, 0.05, 0.1});
  EXPECT_EQ(rootViolations(verifyPlan(f.problem, f.plan)), "");

  f.plan.guide.waypoints = {a, b};  // the same states on a guide that only goes forward
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(has(r, 3, "root", "root moves backwards along the guide")) << dump(r);
  EXPECT_TRUE(has(r, 4, "root", "root moves backwards along the guide")) << dump(r);
  EXPECT_FALSE(has(r, 2, "root", "")) << dump(r);
}

TEST(Verify, EmptyPlanIsAViolation) {
  test::HyqPlanFixture f;
  f.plan.states.clear();
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(has(r, -1, "plan", "no state"));
}

TEST(Verify, TouchOutsideTheContactZoneIsACollisionNamingTheGeometry) {
  test::HyqPlanFixture f;
  // The lf contact claimed 9 cm to the side of the foot: the foot sphere still touches the
  // floor, now outside that contact's zone (radius 0.05 + margin 0.02); verify's own check.
  f.plan.states[0].contacts[0].placement.translation().y() += 0.09;
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(has(r, 0, "collision", "touches obstacle 'floor'")) << dump(r);
  EXPECT_TRUE(has(r, 0, "collision", "outside the contact zone of lf")) << dump(r);
  EXPECT_TRUE(has(r, 0, "collision", "(link lf_")) << dump(r);
  // Without any contact claimed for lf, its foot on the floor is a plain collision.
  test::HyqPlanFixture g;
  g.plan.states[1].contacts.erase(g.plan.states[1].contacts.begin());
  const VerifyReport r2 = verifyPlan(g.problem, g.plan);
  EXPECT_TRUE(has(r2, 1, "collision", "collides with obstacle 'floor'")) << dump(r2);
}

// HRP-2 standing with both soles on a floor mesh that bends down by `angle` beyond a crease
// 2 cm behind the front of the soles: the front corners are then 0.02 tan(angle) above the
// tilted facet (no penetration). The contact points stay on the flat part (1 deg rule);
// the corners are checked against the contact model's support angle (5 deg by default).
namespace {
struct CreasedFloorPlan {
  Problem problem;
  Plan plan;
  explicit CreasedFloorPlan(double angleDeg) {
    auto robot = std::make_shared<RobotDescription>(
        loadRobotDescription(std::string(ACYCLIC_DATA_DIR) + "/robots/hrp2/hrp2.yaml"));
    const RobotModel& m = robot->model;
    const VecX q = robot->defaultConfiguration();
    RobotData data(m);
    forwardKinematics(m, data, q);
    PlanState s;
    s.q = q;
    s.com = centerOfMass(m, data);
    double front = 0;
    for (const char* name : {"rleg", "lleg"}) {
      const Limb& l =
          *std::find_if(robot->limbs.begin(), robot->limbs.end(), [&](const Limb& x) { return x.name == name; });
      PlanContact c;
      c.limb = l.name;
      const Iso3 X = data.X_WF[l.effectorFrame];
      c.placement = makeIso(X * l.effectorOffset);
      c.placement.linear() = X.linear();
      c.normal = Vec3::UnitZ();
      c.friction = 0.5;
      c.obstacle = "floor";
      s.contacts.push_back(c);
      front = c.placement.translation().x() + 0.5 * l.soleSize.x();
    }
    const double xc = front - 0.02, t = std::tan(angleDeg * 3.14159265358979323846 / 180.0);
    TriangleMesh mesh;
    mesh.vertices = {{-2, -2, 0}, {xc, -2, 0}, {xc, 2, 0}, {-2, 2, 0}, {xc + 1, -2, -t}, {xc + 1, 2, -t}};
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
    auto scene = std::make_shared<Scene>();
    scene->add(Obstacle("floor", std::move(mesh)));
    problem.name = "hrp2_crease";
    problem.robot = robot;
    problem.scene = scene;
    problem.limbs = {0, 1};
    const Iso3 X = rootPlacement(m, q);
    problem.start = RootConfiguration(X.translation(), Quat(X.linear()));
    problem.start.extraJoints = ExtraRootJoints::Zero(static_cast<Eigen::Index>(robot->extraRootJoints.size()));
    problem.goal = problem.start;
    problem.positionBounds = Eigen::AlignedBox3d(Vec3(-2, -2, 0), Vec3(2, 2, 1.5));
    problem.rpyLower = Vec3::Constant(-3.2);
    problem.rpyUpper = Vec3::Constant(3.2);
    s.root = problem.start;
    plan.problem = problem.name;
    plan.robot = m.name();
    plan.status = PlanStatus::Solved;
    plan.guide.waypoints = {problem.start, problem.goal};
    plan.keyConfigurations = {problem.start};
    plan.states = {s};
  }
};
}  // namespace

TEST(Verify, SoleCornersAcrossAShallowCreaseUseTheSupportAngle) {
  const CreasedFloorPlan flat(0.0);
  VerifyReport r = verifyPlan(flat.problem, flat.plan);
  ASSERT_TRUE(r.ok()) << dump(r);

  // 2.5 deg: the corners are 0.9 mm from the floor plane, on the tilted facet.
  const CreasedFloorPlan crease(2.5);
  r = verifyPlan(crease.problem, crease.plan);
  EXPECT_TRUE(r.ok()) << dump(r);
  VerifyOptions strict;
  strict.supportAngle = 2.0;
  r = verifyPlan(crease.problem, crease.plan, strict);
  EXPECT_TRUE(has(r, 0, "contact", "rleg: sole corner")) << dump(r);
  EXPECT_TRUE(has(r, 0, "contact", "is not on a usable scene surface aligned with the normal (within 1 mm, 2 deg)"))
      << dump(r);
  // The contact point itself is on the flat part: never reported.
  EXPECT_FALSE(has(r, 0, "contact", "contact point")) << dump(r);
}
