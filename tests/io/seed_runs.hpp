#pragma once
// Plans a problem for seeds 0..n-1 with one planner set-up and checks every solved plan: it
// reaches the goal and passes verifyPlan. The scenario tests (shipped and real-robot problems)
// share it.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "acyclic/planner/planner.hpp"
#include "acyclic/planner/problem.hpp"
#include "acyclic/planner/verify.hpp"

namespace acyclic::test {

struct SeedRuns {
  int solved = 0;
  std::string failures;  ///< "seed S: message;" per unsolved seed
};

inline SeedRuns solveAndVerifySeeds(Problem& problem, std::uint64_t seeds, const std::string& name) {
  const Planner planner;
  const auto setup = planner.prepare(problem);
  SeedRuns runs;
  for (std::uint64_t seed = 0; seed < seeds; ++seed) {
    problem.parameters.seed = seed;
    const PlanResult r = planner.solve(problem, *setup);
    if (!r.solved()) {
      runs.failures += " seed " + std::to_string(seed) + ": " + r.message + ";";
      continue;
    }
    ++runs.solved;
    EXPECT_NEAR((r.plan.states.back().root.position - problem.goal.position).norm(), 0, 1e-9) << "seed " << seed;
    const VerifyReport v = verifyPlan(problem, r.plan);
    EXPECT_TRUE(v.ok()) << name << " seed " << seed << ": " << v.violations.size() << " violations, first: "
                        << (v.violations.empty() ? std::string() : v.violations.front().message);
  }
  return runs;
}

}  // namespace acyclic::test
