// The scene-edit story of `acyclic plan` (problems with `edits:`): after the first plan, each
// edit is applied to the scene at the state of the current plan it names, and a new plan is
// computed from that state (planner/replanning.hpp), written as plan.editN.json.
#include <cstdio>

#include "acyclic/io/html_viewer.hpp"
#include "acyclic/io/plan_io.hpp"
#include "acyclic/planner/planner.hpp"
#include "acyclic/planner/problem.hpp"
#include "acyclic/planner/replanning.hpp"
#include "commands.hpp"

namespace acyclic::cli {

std::string editPlanPath(const std::string& planPath, int n) {
  const std::string suffix = ".json";
  const bool json =
      planPath.size() >= suffix.size() && planPath.compare(planPath.size() - suffix.size(), suffix.size(), suffix) == 0;
  const std::string stem = json ? planPath.substr(0, planPath.size() - suffix.size()) : planPath;
  return stem + ".edit" + std::to_string(n) + ".json";
}

void printOutcomes(const PlanResult& r, const char* guide) {
  const ContactOutcomeCounts& o = r.diagnostics.outcomes;
  std::printf(
      "  contact outcomes: %ld success, %ld kinematic, %ld collision, %ld equilibrium, %ld unsupported, %ld no "
      "candidates\n",
      o.success, o.kinematic, o.collision, o.equilibrium, o.unsupported, o.noCandidates);
  if (r.solved()) return;
  std::printf("  %s\n", r.message.c_str());
  if (r.diagnostics.keyConfiguration >= 0)
    std::printf("  failed at key configuration %d%s%s%s\n", r.diagnostics.keyConfiguration, guide,
                r.diagnostics.limb.empty() ? "" : ", limb ", r.diagnostics.limb.c_str());
}

int runEdits(Problem& problem, const PlanResult& first, const std::string& planPath, const std::string& html,
             std::shared_ptr<const PlannerSetup> setup) {
  const Replanner replanner(problem, std::move(setup));
  Plan current = first.plan;
  bool allSolved = first.solved();
  for (std::size_t i = 0; i < problem.edits.size(); ++i) {
    const ProblemEdit& edit = problem.edits[i];
    const int n = static_cast<int>(i) + 1;
    const int k = editState(edit, current);
    if (k < 0) {
      if (edit.atState >= 0)
        std::printf("edit %d (%s): the current plan has no state %d (%zu states): not applied, stopping\n", n,
                    edit.name.c_str(), edit.atState, current.states.size());
      else
        std::printf("edit %d (%s): no state of the current plan has root x >= %g: not applied, stopping\n", n,
                    edit.name.c_str(), edit.atX);
      return 1;
    }
    problem.scene = edited(*problem.scene, edit.operations);  // the replanner plans on problem.scene
    std::string what;
    for (const SceneEdit& op : edit.operations)
      what += std::string(what.empty() ? "" : ", ") + toString(op.kind) + " " + op.name;
    PlanResult r = replanner.replan(current, k);
    r.plan.counters["scene_edits"] = n;
    const Plan& plan = r.plan;
    std::printf("edit %d (%s) at state %d (root x %.3f): %s\n", n, edit.name.c_str(), k,
                current.states[static_cast<std::size_t>(k)].root.position.x(), what.c_str());
    std::printf("  replan: %s, states %zu (%d kept + %zu new), guides %d\n", toString(r.status), plan.states.size(),
                k + 1, plan.states.size() - static_cast<std::size_t>(k) - 1, r.diagnostics.guides);
    auto t = [&plan](const char* key) {
      const auto it = plan.timings.find(key);
      return it == plan.timings.end() ? 0.0 : 1e3 * it->second;
    };
    std::printf("  time [ms]: total %.1f = guide %.1f + contacts %.1f (the first plan's set-up reused)\n", t("total"),
                t("guide"), t("contacts"));
    printOutcomes(r, " of the new guide");
    const std::string out = editPlanPath(planPath, n);
    writePlan(plan, problem.robot->model, out);
    std::printf("  plan written to %s\n", out.c_str());
    if (!html.empty()) {
      const std::string page = editPlanPath(html.size() > 5 && html.substr(html.size() - 5) == ".html"
                                                ? html.substr(0, html.size() - 5) + ".json"
                                                : html + ".json",
                                            n);
      const std::string pageHtml = page.substr(0, page.size() - 5) + ".html";
      writePlanHtml(problem, plan, pageHtml);
      std::printf("  viewer written to %s\n", pageHtml.c_str());
    }
    allSolved = allSolved && r.solved();
    if (!r.solved()) return 1;
    current = r.plan;
  }
  return allSolved ? 0 : 1;
}

}  // namespace acyclic::cli
