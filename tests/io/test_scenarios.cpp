// End-to-end over the shipped scenario files (data/problems): each solved for at least 18 of 20
// fixed seeds, every plan passing verifyPlan (issue 6). One planner set-up per scenario.
#include <gtest/gtest.h>

#include <string>

#include "acyclic/io/problem_io.hpp"
#include "acyclic/planner/planner.hpp"
#include "acyclic/planner/verify.hpp"
#include "io/seed_runs.hpp"

using namespace acyclic;

namespace {

void expectScenarioSolved(const std::string& name) {
  Problem problem = loadProblem(std::string(ACYCLIC_DATA_DIR) + "/problems/" + name + ".yaml");
  const test::SeedRuns runs = test::solveAndVerifySeeds(problem, 20, name);
  EXPECT_GE(runs.solved, 18) << name << ":" << runs.failures;
}

}  // namespace

TEST(Scenarios, Hrp2StairsSolvedForEighteenOfTwentySeeds) { expectScenarioSolved("hrp2_stairs"); }

TEST(Scenarios, HyqRubbleSolvedForEighteenOfTwentySeeds) { expectScenarioSolved("hyq_rubble"); }
