// Replanning from a state of a plan after scene edits (planner/replanning.hpp).
#include "acyclic/planner/replanning.hpp"

#include <gtest/gtest.h>

#include "acyclic/core/error.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/planner/verify.hpp"
#include "planner/report_dump.hpp"
#include "planner/scenario_problems.hpp"

using namespace acyclic;

namespace {
using acyclic::test::dump;

void expectSameState(const PlanState& a, const PlanState& b) {
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.root.position, b.root.position);
  EXPECT_EQ(a.root.orientation.coeffs(), b.root.orientation.coeffs());
  EXPECT_EQ(a.com, b.com);
  EXPECT_EQ(a.b0, b.b0);
  EXPECT_EQ(a.broke, b.broke);
  EXPECT_EQ(a.made, b.made);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    EXPECT_EQ(a.contacts[i].limb, b.contacts[i].limb);
    EXPECT_EQ(a.contacts[i].placement.matrix(), b.contacts[i].placement.matrix());
    EXPECT_EQ(a.contacts[i].obstacle, b.contacts[i].obstacle);
  }
}

struct Story {
  Problem problem = test::stairsProblem(0);
  PlanResult first;
  int k = -1;
  Story() {
    first = Planner().solve(problem);
    for (std::size_t i = 0; i < first.plan.states.size() && k < 0; ++i)
      if (first.plan.states[i].root.position.x() >= 0.3) k = static_cast<int>(i);
  }
};
}  // namespace

TEST(Replanning, EditedSceneInvalidatesTheOldPlanAndTheReplanVerifies) {
  Story s;
  ASSERT_TRUE(s.first.solved()) << s.first.message;
  ASSERT_GT(s.k, 0);
  const Plan& old = s.first.plan;
  // A 3 cm plate appears under a foot contact the old plan makes after state k (on the floor).
  Vec3 spot = Vec3::Zero();
  bool found = false;
  for (std::size_t i = static_cast<std::size_t>(s.k) + 2; i < old.states.size() && !found; ++i)
    for (const PlanContact& c : old.states[i].contacts)
      if (!found && c.obstacle == "floor" && c.limb != "rarm" && c.placement.translation().x() > 0.45) {
        spot = c.placement.translation();
        found = true;
      }
  ASSERT_TRUE(found);
  s.problem.scene =
      edited(*s.problem.scene,
             {SceneEdit::add(Obstacle::box("plate", Vec3(0.3, 0.3, 0.03), makeIso(spot + Vec3(0, 0, 0.015))))});
  const VerifyReport stale = verifyPlan(s.problem, old);
  EXPECT_FALSE(stale.ok()) << "the old plan should not fit the edited scene";

  const Replanner replanner(s.problem);
  const PlanResult r = replanner.replan(old, s.k);
  ASSERT_TRUE(r.solved()) << r.message;
  ASSERT_GT(r.plan.states.size(), static_cast<std::size_t>(s.k) + 1);
  // The executed prefix is kept as it was.
  for (int i = 0; i <= s.k; ++i) {
    SCOPED_TRACE("state " + std::to_string(i));
    expectSameState(r.plan.states[static_cast<std::size_t>(i)], old.states[static_cast<std::size_t>(i)]);
  }
  EXPECT_EQ(r.plan.counters.at("replanned_from_state"), s.k);
  const VerifyReport v = verifyPlan(s.problem, r.plan);
  EXPECT_TRUE(v.ok()) << dump(v);
  EXPECT_NEAR(r.plan.states.back().root.position.x(), 2.1, 1e-9);

  // Deterministic: the same replan gives the same states, and so does one with two threads
  // (the planner's attempt loop: attempts in parallel rounds, results taken in attempt order).
  const PlanResult again = replanner.replan(old, s.k);
  ASSERT_EQ(again.plan.states.size(), r.plan.states.size());
  for (std::size_t i = 0; i < r.plan.states.size(); ++i) expectSameState(again.plan.states[i], r.plan.states[i]);
  Problem threaded = s.problem;
  threaded.parameters.threads = 2;
  const PlanResult two = Replanner(threaded).replan(old, s.k);
  EXPECT_EQ(two.status, r.status);
  EXPECT_EQ(two.plan.counters.at("guides"), r.plan.counters.at("guides"));
  ASSERT_EQ(two.plan.states.size(), r.plan.states.size());
  for (std::size_t i = 0; i < r.plan.states.size(); ++i) expectSameState(two.plan.states[i], r.plan.states[i]);
}

TEST(Replanning, LostSupportAndBadStateIndex) {
  Story s;
  ASSERT_TRUE(s.first.solved()) << s.first.message;
  const Replanner replanner(s.problem);
  EXPECT_THROW(replanner.replan(s.first.plan, static_cast<int>(s.first.plan.states.size())), InputError);
  EXPECT_THROW(replanner.replan(s.first.plan, -1), InputError);
  // The floor under state k's feet is removed (and replaced by one 1 m lower): invalid start.
  s.problem.scene = edited(*s.problem.scene, {SceneEdit::move("floor", makeIso(Vec3(1, 0, -1.05)))});
  PlanResult r = replanner.replan(s.first.plan, s.k);
  EXPECT_EQ(r.status, PlanStatus::InvalidStart);
  EXPECT_NE(r.message.find("no longer on obstacle 'floor' (moved)"), std::string::npos) << r.message;
  EXPECT_EQ(r.plan.states.size(), static_cast<std::size_t>(s.k) + 1);  // the prefix is still there
  s.problem.scene = edited(*s.problem.scene, {SceneEdit::remove("floor")});
  r = replanner.replan(s.first.plan, s.k);
  EXPECT_EQ(r.status, PlanStatus::InvalidStart);
  EXPECT_NE(r.message.find("which the scene no longer has"), std::string::npos) << r.message;
}

TEST(Replanning, EditStateOfAPlan) {
  Plan p;
  for (double x : {0.0, 0.2, 0.5, 0.5, 0.9}) {
    PlanState s;
    s.root.position = Vec3(x, 0, 0.6);
    p.states.push_back(s);
  }
  ProblemEdit e;
  e.atX = 0.5;
  EXPECT_EQ(editState(e, p), 2);
  e.atX = 1.0;
  EXPECT_EQ(editState(e, p), -1);
  e.atState = 4;
  EXPECT_EQ(editState(e, p), 4);
  e.atState = 5;
  EXPECT_EQ(editState(e, p), -1);
}
