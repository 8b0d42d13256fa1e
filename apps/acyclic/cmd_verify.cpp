// `acyclic verify PROBLEM.yaml PLAN.json`: re-checks a plan independently of the planner
// (planner/verify.hpp). Exit 0 when every check passes and the plan reaches the goal (status
// "solved"), 1 when any check fails (each printed with its state index; the motion's, at most
// the first 20, with their sample) or when a valid plan is incomplete (another status;
// --allow-partial accepts it), 2 on bad input (unreadable files, a plan for another robot).
#include <cstdio>

#include "acyclic/core/error.hpp"
#include "acyclic/io/plan_io.hpp"
#include "acyclic/io/problem_io.hpp"
#include "acyclic/planner/verify.hpp"
#include "commands.hpp"

namespace acyclic::cli {

void registerVerify(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("verify", "Re-check a contact plan against its problem, independently of the planner");
  static std::string problemFile, planFile;
  static VerifyOptions options;
  static bool quiet = false;
  sub->add_option("PROBLEM", problemFile, "problem file (YAML) the plan was computed for")->required();
  sub->add_option("PLAN", planFile, "plan file (JSON) written by 'acyclic plan'")->required();
  sub->add_option("--contact-tolerance", options.contactTolerance,
                  "m: contact point to surface, effector to contact placement, sole corners")
      ->capture_default_str()
      ->check(FinitePositive(1.0));
  sub->add_option("--normal-tolerance", options.normalTolerance, "degrees: normals alignment")
      ->capture_default_str()
      ->check(FinitePositive(90.0));
  sub->add_option("--support-angle", options.supportAngle,
                  "degrees: a sole corner's supporting triangle vs the contact normal (the contact model's bound)")
      ->capture_default_str()
      ->check(FinitePositive(90.0));
  sub->add_option("--motion-step", options.motionStep,
                  "m: the most a point of the robot may move between two motion samples")
      ->capture_default_str()
      ->check(FinitePositive(1.0));
  sub->add_flag("-q,--quiet", quiet, "Print nothing; the exit code tells");
  static bool allowPartial = false;
  sub->add_flag("--allow-partial", allowPartial,
                "exit 0 for a valid plan that does not reach the goal (a status other than 'solved'); "
                "without it such a plan prints 'valid, incomplete (status: ...)' and exits 1");
  static int editCount = 0;
  auto* editsOpt = sub->add_option("--edits", editCount,
                                   "apply the problem's first N scene edits before checking (default: the plan's "
                                   "counters.scene_edits, 0 when absent)");
  sub->callback([&run, editsOpt]() {
    run = [editsOpt]() {
      Problem problem = loadProblem(problemFile);
      const Plan plan = readPlan(planFile, problem);
      // A plan of the edit story (acyclic plan of a problem with `edits`) is checked against
      // the scene with its edits applied: counters.scene_edits = N, or --edits N.
      int edits = editsOpt->count() ? editCount : 0;
      if (!editsOpt->count())
        if (const auto it = plan.counters.find("scene_edits"); it != plan.counters.end())
          edits = static_cast<int>(it->second);
      if (edits < 0 || edits > static_cast<int>(problem.edits.size()))
        throw InputError(planFile, "counters.scene_edits",
                         "the plan was made after " + std::to_string(edits) + " scene edits, the problem has " +
                             std::to_string(problem.edits.size()));
      for (int i = 0; i < edits; ++i)
        problem.scene = edited(*problem.scene, problem.edits[static_cast<std::size_t>(i)].operations);
      if (edits > 0 && !quiet) std::printf("scene with edits 1..%d of the problem applied\n", edits);
      const VerifyReport report = verifyPlan(problem, plan, options);
      // A valid plan of a failed run stops short of the goal: scripts counting exit codes must
      // not read it as a success.
      const bool complete = plan.status == PlanStatus::Solved;
      const std::string verdict = !report.ok() ? "INVALID"
                                  : complete   ? "valid"
                                             : "valid, incomplete (status: " + std::string(toString(plan.status)) + ")";
      if (!quiet) {
        for (const Violation& v : report.violations) {
          if (v.state >= 0)
            std::printf("state %d: %s: %s\n", v.state, v.check.c_str(), v.message.c_str());
          else
            std::printf("plan: %s: %s\n", v.check.c_str(), v.message.c_str());
        }
        if (report.motionSamples > 0 || !plan.motion.transitions.empty())
          std::printf("motion: %d samples, %.2f s, %d violations\n", report.motionSamples, report.motionDuration,
                      report.motionViolations);
        std::printf("%s: %d states, %zu violations: %s\n", planFile.c_str(), report.statesChecked, report.count(),
                    verdict.c_str());
      }
      return report.ok() && (complete || allowPartial) ? 0 : 1;
    };
  });
}

}  // namespace acyclic::cli
