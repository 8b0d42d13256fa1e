#pragma once
// A valid HyQ plan with a whole-body motion, made with the planner's own motion code: the
// three-legged stance of plan_fixture.hpp (rh lifted) whose root moves twice by 2 cm forward
// and 2 cm to the left, the three feet held (each leg's IK). Three states with the same
// contacts, joined by acyclic::TransitionPlanner (one shift per transition). Tests corrupt its
// motion to check that verify catches each kind of error.
#include <stdexcept>
#include <string>
#include <vector>

#include "acyclic/contact/limb_kinematics.hpp"
#include "acyclic/contact/state.hpp"
#include "acyclic/motion/transition_planner.hpp"
#include "planner/plan_fixture.hpp"

namespace acyclic::test {

inline int limbIndexOf(const RobotDescription& robot, const std::string& name) {
  for (std::size_t k = 0; k < robot.limbs.size(); ++k)
    if (robot.limbs[k].name == name) return static_cast<int>(k);
  throw std::runtime_error("no limb " + name);
}

// Limb `name`'s contact point onto `target` by its own IK (the rest of q fixed).
inline void placeFoot(const RobotDescription& robot, const std::string& name, const Vec3& target, VecX& q) {
  RobotData data(robot.model);
  forwardKinematics(robot.model, data, q);
  LimbChain chain(robot.model, robot.limbs[static_cast<std::size_t>(limbIndexOf(robot, name))]);
  chain.setBase(data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
  LimbVector ql;
  chain.get(q, ql);
  IkTarget t;
  t.position = target;
  IkParameters ik;
  ik.positionTolerance = 1e-8;
  ik.maxIterations = 200;
  IkResult r;
  if (!solveIk(chain, t, ik, ql, r)) throw std::runtime_error("IK failed for " + name);
  chain.set(ql, q);
}

// The contact planner's state of a plan state (the motion planner's input).
inline State toState(const RobotDescription& robot, const PlanState& s) {
  State out;
  out.root = s.root;
  out.q = s.q;
  out.com = s.com;
  for (const PlanContact& c : s.contacts) {
    LimbContact lc;
    lc.limb = limbIndexOf(robot, c.limb);
    lc.type = robot.limbs[static_cast<std::size_t>(lc.limb)].contactType;
    lc.X_WC = c.placement;
    lc.mu = c.friction;
    lc.obstacle = 0;
    out.contacts.push_back(lc);
    out.contactLimbs.push_back(lc.limb);
  }
  for (int k = 0; k < static_cast<int>(robot.limbs.size()); ++k)
    if (!out.inContact(k)) out.freeLimbs.push_back(k);
  if (!s.broke.empty()) out.broke = limbIndexOf(robot, s.broke);
  if (!s.made.empty()) out.made = limbIndexOf(robot, s.made);
  return out;
}

struct HyqMotionFixture {
  HyqPlanFixture base;
  Problem& problem = base.problem;
  Plan plan;

  explicit HyqMotionFixture(const Vec3& rootStep = Vec3(0.02, 0.02, 0), int transitions = 2) {
    const RobotDescription& robot = *problem.robot;
    const PlanState stance = base.plan.states[1];  // lf, rf, lh on the floor, rh lifted
    std::vector<State> states;
    plan = base.plan;
    plan.states.clear();
    for (int i = 0; i <= transitions; ++i) {
      PlanState s = stance;
      s.broke.clear();
      s.q.head<3>() += static_cast<double>(i) * rootStep;
      for (const PlanContact& c : s.contacts) test::placeFoot(robot, c.limb, c.placement.translation(), s.q);
      RobotData data(robot.model);
      forwardKinematics(robot.model, data, s.q);
      s.com = centerOfMass(robot.model, data);
      s.root.position = s.q.head<3>();
      plan.states.push_back(s);
      states.push_back(toState(robot, s));
    }
    problem.start = plan.states.front().root;
    problem.goal = plan.states.back().root;
    plan.guide.waypoints = {problem.start, problem.goal};
    plan.keyConfigurations = {problem.start, problem.goal};
    TransitionPlanner planner(robot, *problem.scene, MotionParameters{}, AcceptanceParameters{});
    plan.motion = Motion();
    plan.motion.dt = planner.parameters().dt;
    for (int i = 0; i < transitions; ++i) {
      TransitionSamples samples;
      if (!planner.plan(states[static_cast<std::size_t>(i)], states[static_cast<std::size_t>(i) + 1], samples))
        throw std::runtime_error("no motion for transition " + std::to_string(i) + ": " + planner.reason());
      appendTransition(plan.motion, samples, i);
    }
  }
  HyqMotionFixture(const HyqMotionFixture&) = delete;
  HyqMotionFixture& operator=(const HyqMotionFixture&) = delete;

  void placeFoot(const std::string& name, const Vec3& target, VecX& q) const {
    test::placeFoot(*problem.robot, name, target, q);
  }
};

}  // namespace acyclic::test
