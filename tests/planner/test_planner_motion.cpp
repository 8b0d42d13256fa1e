// P3 through the planner (docs/motion.md): with parameters.motion on, a solved plan carries a
// motion through every transition, and each of its samples is checked here from scratch (FK,
// the contacts each phase holds, the step between samples), not with the planner's own tests.
#include <gtest/gtest.h>

#include <cmath>

#include "acyclic/planner/planner.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "planner/scenario_problems.hpp"

using namespace acyclic;

namespace {

const PlanContact* patchOf(const PlanState& s, const std::string& limb) {
  for (const PlanContact& c : s.contacts)
    if (c.limb == limb) return &c;
  return nullptr;
}

// The phase owning sample k of transition t (the motion's last sample: the last phase).
const MotionPhase* owner(const Motion& m, const TransitionMotion& t, int k) {
  for (const MotionPhase& ph : t.phases)
    if (ph.begin <= k && k < ph.end) return &ph;
  return &t == &m.transitions.back() && k == t.end ? &t.phases.back() : nullptr;
}

}  // namespace

TEST(PlannerMotion, HyqWalksOnFlatGroundWithAMotionThroughEveryTransition) {
  Problem problem = test::hyqFlatProblem(0.45, 0);
  problem.parameters.motion = true;
  const PlanResult r = Planner().solve(problem);
  ASSERT_TRUE(r.solved()) << r.message;
  const Plan& plan = r.plan;
  const Motion& m = plan.motion;
  const RobotDescription& robot = *problem.robot;
  const RobotModel& model = robot.model;
  ASSERT_EQ(m.transitions.size(), plan.states.size() - 1);
  EXPECT_DOUBLE_EQ(m.dt, MotionParameters().dt);
  EXPECT_EQ(plan.counters.at("motion_samples"), static_cast<double>(m.q.size()));
  RobotData data(model), previous(model);
  int lifts = 0;
  for (std::size_t t = 0; t < m.transitions.size(); ++t) {
    const TransitionMotion& tm = m.transitions[t];
    ASSERT_EQ(tm.from, static_cast<int>(t));
    ASSERT_EQ(tm.to, static_cast<int>(t) + 1);
    if (t > 0) {
      EXPECT_EQ(tm.begin, m.transitions[t - 1].end);
    }
    EXPECT_TRUE(m.q[static_cast<std::size_t>(tm.begin)].isApprox(plan.states[t].q, 1e-12));
    EXPECT_TRUE(m.q[static_cast<std::size_t>(tm.end)].isApprox(plan.states[t + 1].q, 1e-12));
    for (int k = tm.begin; k <= tm.end; ++k) {
      const MotionPhase* ph = owner(m, tm, k);
      if (k == tm.end && t + 1 < m.transitions.size()) continue;  // owned by the next transition
      ASSERT_NE(ph, nullptr) << "sample " << k << " of transition " << t << " has no phase";
      lifts += ph->kind == MotionPhaseKind::Lift && k == ph->begin;
      const VecX& q = m.q[static_cast<std::size_t>(k)];
      EXPECT_TRUE(withinLimits(model, q, 1e-9)) << "sample " << k;
      forwardKinematics(model, data, q);
      for (const std::string& limb : ph->held) {
        const PlanContact* c = patchOf(plan.states[static_cast<std::size_t>(ph->contactsOf)], limb);
        ASSERT_NE(c, nullptr) << limb << " is held at sample " << k << " but not in contact";
        const Limb& l = robot.limbs[static_cast<std::size_t>(robot.limbIndex(limb))];
        const Vec3 p = data.X_WF[static_cast<std::size_t>(l.effectorFrame)] * l.effectorOffset;
        EXPECT_LT((p - c->placement.translation()).norm(), 1e-3) << limb << " slips at sample " << k;
      }
      if (k > 0) {
        // Every joint within its velocity limit over one step; the root within its speed.
        const VecX& qp = m.q[static_cast<std::size_t>(k - 1)];
        for (int j = 1; j < model.njoints(); ++j) {
          const Joint& jt = model.joint(j);
          if (jt.nq == 1 && std::isfinite(jt.velocityLimit)) {
            EXPECT_LE(std::abs(q[jt.idxQ] - qp[jt.idxQ]) / m.dt, jt.velocityLimit) << jt.name << " at sample " << k;
          }
        }
        EXPECT_LE((q.head<3>() - qp.head<3>()).norm(), MotionParameters().rootSpeed * m.dt + 1e-9) << "sample " << k;
      }
    }
  }
  EXPECT_GT(lifts, 0);  // the feet step
}

TEST(PlannerMotion, MotionOffLeavesThePlanWithoutMotion) {
  const Problem problem = test::hyqFlatProblem(0.3, 1);
  const PlanResult r = Planner().solve(problem);
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_TRUE(r.plan.motion.empty());
  EXPECT_EQ(r.plan.counters.count("motion_samples"), 0u);
  EXPECT_EQ(r.plan.timings.count("motion"), 0u);
}
