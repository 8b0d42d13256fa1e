// `acyclic plan [PROBLEM.yaml] [-o PLAN.json] [--force] [--seed N] [--time-limit S] [--threads N]`: plans a
// problem (planner/planner.hpp) and writes the plan (io/plan_io.hpp). Without a problem it plans
// the shipped default, data/problems/hrp2_stairs.yaml. Output: `-o FILE` (written even if it
// exists), else `<problem name>.plan.json` in the current folder, which is never overwritten
// silently (an existing file is an error unless --force). Exit 0 solved, 1 not solved
// (diagnostics printed), 2 bad input.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/core/limits.hpp"
#include "acyclic/core/termination.hpp"
#include "acyclic/io/html_viewer.hpp"
#include "acyclic/io/plan_io.hpp"
#include "acyclic/io/problem_io.hpp"
#include "acyclic/planner/planner.hpp"
#include "acyclic/planner/planner_setup.hpp"
#include "commands.hpp"

namespace acyclic::cli {

void registerPlan(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("plan", "Plan a contact sequence (P1 guide, then P2 contacts) and write it as JSON");
  sub->footer(
      "A problem with scene edits (`edits:`, docs/problem-format.md) runs the whole story: the first plan, then for "
      "each edit in order the edit applied at the state it names and a new plan from that state, written beside the "
      "first: plan.json, plan.edit1.json, plan.edit2.json, ... (the name of -o or <problem name>.plan.json with "
      ".editN before .json). 'acyclic verify PROBLEM plan.editN.json' checks each against the scene with edits 1..N.");
  static std::string problemFile, output;
  static bool force = false;
  static std::uint64_t seed = 0;
  static double timeLimit = 0;
  static int threads = 0;
  static bool motion = false;
  sub->add_option("PROBLEM", problemFile, "problem file (YAML); default: the shipped hrp2_stairs.yaml");
  sub->add_option("-o,--output", output, "plan file to write (default: <problem name>.plan.json, not overwritten)");
  sub->add_flag("--force", force, "overwrite the default output file when it exists");
  static std::string html;
  sub->add_option("--html", html, "also write the plan as a self-contained HTML viewer page (see 'acyclic view')");
  auto* seedOpt = sub->add_option("--seed", seed, "seed in [0, 2^64 - 1] (overrides the problem's parameters.seed)")
                      ->check(SeedValidator());
  auto* timeOpt = sub->add_option("--time-limit", timeLimit,
                                  "whole planning time limit in s, in (0, 604800] (overrides parameters.time_limit)")
                      ->check(FinitePositive(limits::kMaxTimeLimit));
  auto* threadsOpt = sub->add_option("--threads", threads,
                                     "independently seeded attempts run in parallel, the first success in attempt "
                                     "order kept, 1 to 256 (overrides parameters.threads)")
                         ->check(CLI::Range(1, limits::kMaxThreads));
  sub->add_flag("--motion", motion,
                "also plan the whole-body motion of every transition (P3, docs/motion.md; the problem's "
                "parameters.motion)");
  sub->callback([&run, seedOpt, timeOpt, threadsOpt]() {
    const bool hasSeed = seedOpt->count() > 0, hasTime = timeOpt->count() > 0, hasThreads = threadsOpt->count() > 0;
    run = [hasSeed, hasTime, hasThreads]() {
      // The run's clock starts before loading: the time limit and `total` include it.
      const auto start = std::chrono::steady_clock::now();
      const std::string file = problemFile.empty() ? dataDir() + "/problems/hrp2_stairs.yaml" : problemFile;
      Problem problem = loadProblem(file);
      if (hasSeed) problem.parameters.seed = seed;
      if (hasTime) problem.parameters.timeLimit = timeLimit;
      if (hasThreads) problem.parameters.threads = threads;
      if (motion) problem.parameters.motion = true;
      std::string out = output;
      if (out.empty()) {
        out = problem.name + ".plan.json";
        std::error_code ec;
        if (std::filesystem::exists(out, ec) && !force)
          throw InputError(out, "output",
                           "exists; pass --force to overwrite it or -o to choose another file (nothing planned)");
        for (std::size_t i = 1; i <= problem.edits.size(); ++i)
          if (std::filesystem::exists(editPlanPath(out, static_cast<int>(i)), ec) && !force)
            throw InputError(editPlanPath(out, static_cast<int>(i)), "output",
                             "exists; pass --force to overwrite it or -o to choose another file (nothing planned)");
      }
      // Every output is checked writable before any planning (a missing folder, a directory,
      // /proc/version): bad input, reported at once rather than after minutes of planning.
      checkWritable(out, "-o");
      for (std::size_t i = 1; i <= problem.edits.size(); ++i)
        checkWritable(editPlanPath(out, static_cast<int>(i)), "-o");
      if (!html.empty()) checkWritable(html, "--html");
      PlannerOptions po;
      po.start = start;
      po.progress = true;  // core/progress.hpp: a line on a terminal, start/end with -v when piped
      const Planner planner(po);
      // With scene edits, one set-up (ROMs, sample databases) serves the first plan and every replan.
      std::shared_ptr<const PlannerSetup> setup;
      PlanResult r;
      try {
        if (!problem.edits.empty()) {
          auto since = [start]() {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          };
          const double load = since();
          try {
            if (load >= problem.parameters.timeLimit) throw Interrupted("while loading");
            setup = planner.prepare(problem, planner.timeLimitCondition(problem));
          } catch (const Interrupted& e) {
            r = timeLimitResult(problem, std::string("before planning (") + e.what() + ")", load, since() - load);
          }
          if (setup) {
            r = planner.solve(problem, *setup);  // its time limit and total count from start
            r.plan.timings["load"] = load;
            r.plan.timings["setup"] = setup->seconds;
          }
        } else {
          r = planner.solve(problem);
        }
      } catch (const InputError& e) {  // a derived count over its limit (parameters.step): name the problem file
        throw e.withFile(file);
      }
      const Plan& plan = r.plan;
      int changes = 0;
      for (const PlanState& s : plan.states) changes += !s.broke.empty() + !s.made.empty();
      std::printf("%s: %s (seed %llu)\n", problem.name.c_str(), toString(r.status),
                  static_cast<unsigned long long>(problem.parameters.seed));
      std::printf("  states %zu, contact changes %d, key configurations %zu, guides %d\n", plan.states.size(), changes,
                  plan.keyConfigurations.size(), r.diagnostics.guides);
      auto t = [&plan](const char* k) {
        const auto it = plan.timings.find(k);
        return it == plan.timings.end() ? 0.0 : 1e3 * it->second;
      };
      std::printf(
          "  time [ms]: total %.1f = load %.1f + setup %.1f + guide %.1f + contacts %.1f (generate %.1f, maintain "
          "%.1f, state collision %.1f, state equilibrium %.1f)\n",
          t("total"), t("load"), t("setup"), t("guide"), t("contacts"), t("generate"), t("maintain"), t("collision"),
          t("equilibrium"));
      printOutcomes(r, "");
      if (!plan.states.empty()) {
        writePlan(plan, problem.robot->model, out);
        std::printf("  plan written to %s\n", out.c_str());
        if (!html.empty()) {
          writePlanHtml(problem, plan, html);
          std::printf("  viewer written to %s (open it in a browser)\n", html.c_str());
        }
      }
      if (setup) return runEdits(problem, r, out, html, setup);
      return r.solved() ? 0 : 1;
    };
  });
}

}  // namespace acyclic::cli
