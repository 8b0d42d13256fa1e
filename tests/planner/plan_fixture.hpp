#pragma once
// A hand-built, valid HyQ plan on flat ground (no planner involved): the standing posture with
// four feet on the floor, then the right hind foot lifted off. Tests
// corrupt it to check that verify catches each kind of error.
#include <memory>

#include "acyclic/core/se3.hpp"
#include "acyclic/planner/plan.hpp"
#include "acyclic/planner/problem.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/scene.hpp"

namespace acyclic::test {

struct HyqPlanFixture {
  Problem problem;
  Plan plan;

  HyqPlanFixture() {
    auto robot = std::make_shared<RobotDescription>(
        loadRobotDescription(std::string(ACYCLIC_DATA_DIR) + "/robots/hyq/hyq.yaml"));
    const RobotModel& m = robot->model;
    const VecX q = robot->defaultConfiguration();
    RobotData data(m);
    forwardKinematics(m, data, q);
    const Vec3 com = centerOfMass(m, data);
    // Floor top at the feet's contact points (all at the same height in the standing posture).
    double z = 0;
    for (const Limb& l : robot->limbs) z += (data.X_WF[l.effectorFrame] * l.effectorOffset).z() / 4.0;
    auto scene = std::make_shared<Scene>();
    scene->add(Obstacle::box("floor", Vec3(4, 4, 0.1), makeIso(Vec3(0, 0, z - 0.05))));

    problem.name = "hyq_fixture";
    problem.robot = robot;
    problem.scene = scene;
    for (int k = 0; k < 4; ++k) problem.limbs.push_back(k);
    const Iso3 X = rootPlacement(m, q);
    problem.start = RootConfiguration(X.translation(), Quat(X.linear()));
    problem.goal = problem.start;
    problem.positionBounds = Eigen::AlignedBox3d(Vec3(-2, -2, 0), Vec3(2, 2, 1.5));
    problem.rpyLower = Vec3::Constant(-3.2);
    problem.rpyUpper = Vec3::Constant(3.2);

    plan.problem = problem.name;
    plan.robot = m.name();
    plan.seed = 1;
    plan.status = PlanStatus::Solved;
    plan.guide.waypoints = {problem.start, problem.goal};
    plan.keyConfigurations = {problem.start};
    PlanState s0;
    s0.root = problem.start;
    s0.q = q;
    s0.com = com;
    for (const Limb& l : robot->limbs) {
      PlanContact c;
      c.limb = l.name;
      c.placement = makeIso(data.X_WF[l.effectorFrame] * l.effectorOffset);
      c.normal = Vec3::UnitZ();
      c.friction = 0.5;
      c.obstacle = "floor";
      s0.contacts.push_back(c);
    }
    PlanState s1 = s0;
    s1.contacts.pop_back();  // rh lifts off: more knee flexion raises the foot
    s1.q[m.joint(m.jointId("rh_kfe_joint")).idxQ] += 0.4;
    forwardKinematics(m, data, s1.q);
    s1.com = centerOfMass(m, data);
    s1.broke = robot->limbs.back().name;
    plan.states = {s0, s1};
    plan.timings["total"] = 0.5;
    plan.counters["states"] = 2;
  }
};

}  // namespace acyclic::test
