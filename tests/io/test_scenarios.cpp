// End-to-end over the shipped scenario files (data/problems): each solved for at least 18 of 20
// fixed seeds, every plan passing verifyPlan (issue 6). One planner set-up per scenario.
#include <gtest/gtest.h>

#include <string>

#include "acyclic/io/problem_io.hpp"
#include "acyclic/planner/planner.hpp"
#include "acyclic/planner/verify.hpp"

using namespace acyclic;

namespace {

void expectScenarioSolved(const std::string& name) {
  Problem problem = loadProblem(std::string(ACYCLIC_DATA_DIR) + "/problems/" + name + ".yaml");
  const Planner planner;
  const auto setup = planner.prepare(problem);
  int solved = 0;
  std::string failures;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    problem.parameters.seed = seed;
    const PlanResult r = planner.solve(problem, *setup);
    if (!r.solved()) {
      failures += " seed " + std::to_string(seed) + ": " + r.message + ";";
      continue;
    }
    ++solved;
    EXPECT_NEAR((r.plan.states.back().root.position - problem.goal.position).norm(), 0, 1e-9) << "seed " << seed;
    const VerifyReport v = verifyPlan(problem, r.plan);
    EXPECT_TRUE(v.ok()) << name << " seed " << seed << ": " << v.violations.size() << " violations, first: "
                        << (v.violations.empty() ? std::string() : v.violations.front().message);
  }
  EXPECT_GE(solved, 18) << name << ":" << failures;
}

}  // namespace

TEST(Scenarios, Hrp2StairsSolvedForEighteenOfTwentySeeds) { expectScenarioSolved("hrp2_stairs"); }

TEST(Scenarios, HyqRubbleSolvedForEighteenOfTwentySeeds) { expectScenarioSolved("hyq_rubble"); }
