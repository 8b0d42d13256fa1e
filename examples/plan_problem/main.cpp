// Loads a problem file, plans it (P1 guide, then P2 contacts), prints each state's contacts and
// writes the plan file: plan_problem PROBLEM.yaml [PLAN.json]. Exit 0 solved, 1 not, 2 bad input.
#include <acyclic/core/error.hpp>
#include <acyclic/io/plan_io.hpp>
#include <acyclic/io/problem_io.hpp>
#include <acyclic/planner/planner.hpp>
#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 2) return std::fprintf(stderr, "usage: plan_problem PROBLEM.yaml [PLAN.json]\n"), 2;
  try {
    const acyclic::Problem problem = acyclic::loadProblem(argv[1]);
    const acyclic::PlanResult result = acyclic::Planner().solve(problem);
    std::printf("%s: %s %s\n", problem.name.c_str(), acyclic::toString(result.status), result.message.c_str());
    for (std::size_t i = 0; i < result.plan.states.size(); ++i) {
      const acyclic::PlanState& s = result.plan.states[i];
      std::printf("state %zu: root z %.3f, contacts:", i, s.root.position.z());
      for (const acyclic::PlanContact& c : s.contacts) std::printf(" %s", c.limb.c_str());
      std::printf("\n");
    }
    if (argc > 2) acyclic::writePlan(result.plan, problem, argv[2]);
    return result.solved() ? 0 : 1;
  } catch (const acyclic::InputError& e) {
    return std::fprintf(stderr, "plan_problem: %s\n", e.what()), 2;
  }
}
