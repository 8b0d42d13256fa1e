// verifyPlan's checks of a plan's motion (docs/plan-format.md, "acyclic verify"): a valid
// motion made by the planner's own motion code passes, and each corruption of it is caught by
// the check "motion" with a message naming the sample.
#include <gtest/gtest.h>

#include <string>

#include "acyclic/planner/verify.hpp"
#include "planner/motion_plan_fixture.hpp"
#include "planner/report_dump.hpp"

using namespace acyclic;

namespace verify_motion_test {

using acyclic::test::dump;

// True when the report holds a motion violation at `state` whose message contains every text.
bool hasMotion(const VerifyReport& r, int state, std::initializer_list<std::string> texts) {
  for (const Violation& v : r.violations) {
    if (v.state != state || v.check != "motion") continue;
    bool all = true;
    for (const std::string& t : texts) all &= v.message.find(t) != std::string::npos;
    if (all) return true;
  }
  return false;
}

// An interior sample of transition t (the middle one), and the "sample K (" its messages
// start with.
int middleOf(const Plan& plan, std::size_t t) {
  const TransitionMotion& tm = plan.motion.transitions[t];
  return (tm.begin + tm.end) / 2;
}
std::string sampleText(int k) { return "sample " + std::to_string(k) + " ("; }

int qIndex(const RobotModel& m, const std::string& joint) { return m.joint(m.jointId(joint)).idxQ; }

}  // namespace verify_motion_test

using namespace verify_motion_test;

TEST(VerifyMotion, PlannedMotionPasses) {
  const test::HyqMotionFixture f;
  ASSERT_EQ(f.plan.motion.transitions.size(), 2u);
  ASSERT_GT(f.plan.motion.q.size(), 6u);
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(r.ok()) << dump(r);
  EXPECT_EQ(r.motionViolations, 0);
  EXPECT_EQ(r.motionSamples, static_cast<int>(f.plan.motion.q.size()));
  EXPECT_DOUBLE_EQ(r.motionDuration, f.plan.motion.duration());
  EXPECT_EQ(r.count(), 0u);
}

// A plan without motion has no motion figures.
TEST(VerifyMotion, NoMotionNothingChecked) {
  test::HyqMotionFixture f;
  f.plan.motion = Motion();
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(r.ok()) << dump(r);
  EXPECT_EQ(r.motionSamples, 0);
}

TEST(VerifyMotion, HeldFootOffItsPatch) {
  test::HyqMotionFixture f;
  const int k = middleOf(f.plan, 0);
  VecX& q = f.plan.motion.q[static_cast<std::size_t>(k)];
  const Vec3 patch = f.plan.states[0].contacts[0].placement.translation();
  ASSERT_EQ(f.plan.states[0].contacts[0].limb, "lf");
  f.placeFoot("lf", patch + Vec3(0, 0, 0.005), q);
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(hasMotion(r, 1, {sampleText(k), "transition 0 -> 1, shift", "contact: lf: effector is 5 mm"})) << dump(r);
  EXPECT_EQ(r.motionViolations, 1) << dump(r);  // the foot only: 5 mm is within the point step
}

TEST(VerifyMotion, JointBeyondItsLimit) {
  test::HyqMotionFixture f;
  const RobotModel& m = f.problem.robot->model;
  const int k = middleOf(f.plan, 1);
  const Joint& knee = m.joint(m.jointId("rh_kfe_joint"));  // the lifted leg's: no contact moves
  const double limit = knee.upper;
  f.plan.motion.q[static_cast<std::size_t>(k)][knee.idxQ] = limit + 0.01;
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(hasMotion(r, 2, {sampleText(k), "transition 1 -> 2", "limits: joint rh_kfe_joint"})) << dump(r);
}

TEST(VerifyMotion, PointStepAndJointVelocity) {
  test::HyqMotionFixture f;
  const int k = middleOf(f.plan, 0);
  f.plan.motion.q[static_cast<std::size_t>(k)].y() += 0.03;  // the whole robot 3 cm aside
  VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(hasMotion(r, 1, {sampleText(k), "step: a point of link", "from sample " + std::to_string(k - 1)}))
      << dump(r);
  EXPECT_TRUE(hasMotion(r, 1, {sampleText(k + 1), "step: a point of link", "from sample " + std::to_string(k)}))
      << dump(r);
  EXPECT_FALSE(hasMotion(r, 1, {"velocity"})) << dump(r);

  // The same samples ten thousand times faster: every leg joint beyond its 12 rad/s.
  test::HyqMotionFixture g;
  g.plan.motion.dt = 4e-6;
  r = verifyPlan(g.problem, g.plan);
  EXPECT_TRUE(hasMotion(r, 1, {sampleText(1), "velocity: joint", "from sample 0, above its limit 12 rad/s"}))
      << dump(r);
  EXPECT_FALSE(hasMotion(r, 1, {"step"})) << dump(r);
}

TEST(VerifyMotion, HeldLimbThatIsNotAContact) {
  test::HyqMotionFixture f;
  f.plan.motion.transitions[1].phases[0].held.push_back("rh");  // rh is lifted in every state
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(hasMotion(r, 2, {"transition 1 -> 2, shift: held limb rh is not a contact of state 1"})) << dump(r);

  test::HyqMotionFixture g;
  g.plan.motion.transitions[0].phases[0].held.push_back("tail");
  EXPECT_TRUE(hasMotion(verifyPlan(g.problem, g.plan), 1, {"held limb 'tail' is not a limb of the robot"}));
  g.plan.motion.transitions[0].phases[0].held.pop_back();
  g.plan.motion.transitions[0].phases[0].contactsOf = 2;
  EXPECT_TRUE(hasMotion(verifyPlan(g.problem, g.plan), 1, {"contacts_of 2 is neither the transition's from nor"}));
}

TEST(VerifyMotion, LastSampleIsNotTheNextState) {
  test::HyqMotionFixture f;
  const RobotModel& m = f.problem.robot->model;
  const int end = f.plan.motion.transitions[0].end;
  f.plan.motion.q[static_cast<std::size_t>(end)][qIndex(m, "rh_haa_joint")] += 0.01;  // the free leg
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(hasMotion(r, 1,
                        {"transition 0 -> 1: its last sample " + std::to_string(end) +
                         " is not state 1's configuration (rh_haa_joint differs by 0.01)"}))
      << dump(r);
  // The next transition begins at that sample.
  EXPECT_TRUE(hasMotion(r, 2, {"transition 1 -> 2: its first sample " + std::to_string(end)})) << dump(r);
}

TEST(VerifyMotion, RootLoweredIntoTheGround) {
  test::HyqMotionFixture f;
  const int k = middleOf(f.plan, 1);
  f.plan.motion.q[static_cast<std::size_t>(k)].z() -= 0.3;
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(hasMotion(r, 2, {sampleText(k), "collision: ", "collides with obstacle 'floor'"})) << dump(r);
}

TEST(VerifyMotion, MissingTransition) {
  test::HyqMotionFixture f;
  const int end = f.plan.motion.transitions[0].end;
  const int last = static_cast<int>(f.plan.motion.q.size()) - 1;
  f.plan.motion.transitions.pop_back();
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(hasMotion(r, -1, {"the motion has 1 transitions for 3 states, expected 2"})) << dump(r);
  EXPECT_TRUE(hasMotion(r, 1, {"transition 0 -> 1, the last, ends at sample " + std::to_string(end)})) << dump(r);
  EXPECT_TRUE(
      hasMotion(r, -1, {"samples " + std::to_string(end) + ".." + std::to_string(last) + " are owned by no phase"}))
      << dump(r);

  test::HyqMotionFixture g;  // the first one missing: the second is in its place
  g.plan.motion.transitions.erase(g.plan.motion.transitions.begin());
  const VerifyReport r2 = verifyPlan(g.problem, g.plan);
  EXPECT_TRUE(hasMotion(r2, -1, {"transition 0 is 1 -> 2, expected 0 -> 1"})) << dump(r2);
  EXPECT_TRUE(hasMotion(r2, -1, {"samples 0.." + std::to_string(end - 1) + " are owned by no phase"})) << dump(r2);
}

TEST(VerifyMotion, SamplesAndPhasesOutOfShape) {
  test::HyqMotionFixture f;
  f.plan.motion.q[3].resize(5);
  f.plan.motion.transitions[1].phases[0].begin += 1;
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(hasMotion(r, -1, {"sample 3 has 5 values, expected 19"})) << dump(r);
  EXPECT_TRUE(hasMotion(r, 2, {"transition 1 -> 2: phase 0 (shift) owns samples"})) << dump(r);
}

// A corruption of every sample: the first 20 violations listed, then one line with the rest.
TEST(VerifyMotion, AtMostTwentyMotionViolationsListed) {
  test::HyqMotionFixture f;
  for (VecX& q : f.plan.motion.q) q.z() += 0.005;  // the three held feet 5 mm up everywhere
  const VerifyReport r = verifyPlan(f.problem, f.plan);
  const int samples = static_cast<int>(f.plan.motion.q.size());
  // Three feet per sample, and the first and last sample of both transitions.
  const int all = 3 * samples + 4;
  EXPECT_EQ(r.motionViolations, all) << dump(r);
  int listed = 0;
  for (const Violation& v : r.violations) listed += v.check == "motion";
  EXPECT_EQ(listed, VerifyReport::kMaxMotionListed + 1);
  EXPECT_TRUE(hasMotion(r, -1, {std::to_string(all - 20) + " more motion violations (the first 20 are listed)"}))
      << dump(r);
  EXPECT_EQ(r.count(), static_cast<std::size_t>(all));
}

// Lifting a foot: during the lift the moving limb may touch its own patch inside its contact
// zone (it carries no force: the equilibrium is on the held contacts), in a swing it may not.
TEST(VerifyMotion, LiftOffWithItsContactZone) {
  test::HyqPlanFixture f;  // four feet, then rh lifted
  const RobotDescription& robot = *f.problem.robot;
  TransitionPlanner planner(robot, *f.problem.scene, MotionParameters{}, AcceptanceParameters{});
  TransitionSamples samples;
  ASSERT_TRUE(planner.plan(test::toState(robot, f.plan.states[0]), test::toState(robot, f.plan.states[1]), samples))
      << planner.reason();
  f.plan.motion.dt = planner.parameters().dt;
  appendTransition(f.plan.motion, samples, 0);
  MotionPhase* lift = nullptr;
  for (MotionPhase& ph : f.plan.motion.transitions[0].phases)
    if (ph.kind == MotionPhaseKind::Lift) lift = &ph;
  ASSERT_NE(lift, nullptr);
  ASSERT_EQ(lift->limb, "rh");
  VerifyReport r = verifyPlan(f.problem, f.plan);
  EXPECT_TRUE(r.ok()) << dump(r);

  // rh's foot back on its patch at the lift's first sample: inside its zone, still valid (the
  // next step, twice as long, is allowed here).
  VerifyOptions twice;
  twice.motionStep = 0.02;
  const int k = lift->begin;
  const PlanContact& patch = f.plan.states[0].contacts.back();
  ASSERT_EQ(patch.limb, "rh");
  test::placeFoot(robot, "rh", patch.placement.translation(), f.plan.motion.q[static_cast<std::size_t>(k)]);
  r = verifyPlan(f.problem, f.plan, twice);
  EXPECT_TRUE(r.ok()) << dump(r);

  // The same sample in a swing: rh's foot against the floor.
  lift->kind = MotionPhaseKind::Swing;
  r = verifyPlan(f.problem, f.plan, twice);
  EXPECT_TRUE(hasMotion(r, 1, {sampleText(k), "swing of rh): collision: ", "rh_foot", "obstacle 'floor'"})) << dump(r);
}
