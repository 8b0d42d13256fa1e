// `acyclic verify PROBLEM.yaml PLAN.json`: re-checks a plan independently of the planner
// (planner/verify.hpp). Exit 0 when every check passes, 1 when any fails (each printed with
// its state index), 2 on bad input (unreadable files, a plan for another robot).
#include <cstdio>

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
      ->check(CLI::PositiveNumber);
  sub->add_option("--normal-tolerance", options.normalTolerance, "degrees: normals alignment")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_flag("-q,--quiet", quiet, "Print nothing; the exit code tells");
  sub->callback([&run]() {
    run = []() {
      const Problem problem = loadProblem(problemFile);
      const Plan plan = readPlan(planFile, problem.robot->model);
      const VerifyReport report = verifyPlan(problem, plan, options);
      if (!quiet) {
        for (const Violation& v : report.violations) {
          if (v.state >= 0)
            std::printf("state %d: %s: %s\n", v.state, v.check.c_str(), v.message.c_str());
          else
            std::printf("plan: %s: %s\n", v.check.c_str(), v.message.c_str());
        }
        std::printf("%s: %d states, %zu violations: %s\n", planFile.c_str(), report.statesChecked,
                    report.violations.size(), report.ok() ? "valid" : "INVALID");
      }
      return report.ok() ? 0 : 1;
    };
  });
}

}  // namespace acyclic::cli
