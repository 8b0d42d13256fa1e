// `acyclic bench PROBLEM.yaml --runs N [--seed S] [--verify] [-o RESULT.json]`: plans the problem N times
// with seeds S, S+1, ... and reports the success rate, min / avg / max of the paper's Table IV
// columns (guide, equilibrium, collision, IK = MaintainContact + GenerateContact, total =
// guide + P2, per step = total / states) and the Table III outcome shares, as a Markdown table
// on stdout and, with -o, as JSON. --verify re-checks every solved plan (planner/verify.hpp, after a
// round trip through the plan format) and counts the invalid ones. Exit 0 when every run solved
// (and, with --verify, every plan is valid), 1 otherwise, 2 bad input.
// The JSON also has per_run: seed, status, states and the plan's timings (ms) of every run, for the
// time distributions of docs/results.md (scripts/results-report.py).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <vector>

#include "acyclic/core/files.hpp"
#include "acyclic/io/plan_io.hpp"
#include "acyclic/io/problem_io.hpp"
#include "acyclic/planner/planner.hpp"
#include "acyclic/planner/verify.hpp"
#include "commands.hpp"

namespace acyclic::cli {

namespace {
struct Column {
  double min = std::numeric_limits<double>::infinity(), max = -std::numeric_limits<double>::infinity(), sum = 0;
  int n = 0;
  void add(double v) {
    min = std::min(min, v);
    max = std::max(max, v);
    sum += v;
    ++n;
  }
  double avg() const { return n ? sum / n : 0; }
};
}  // namespace

void registerBench(CLI::App& app, Runner& run) {
  auto* sub =
      app.add_subcommand("bench", "Plan a problem N times (seeds S, S+1, ...) and report Table III / IV figures");
  static std::string problemFile, output;
  static int runs = 10;
  static std::uint64_t seed = 0;
  sub->add_option("PROBLEM", problemFile, "problem file (YAML)")->required();
  sub->add_option("--runs", runs, "number of runs")->capture_default_str()->check(CLI::Range(1, 1000000));
  sub->add_option("--seed", seed, "seed of the first run")->capture_default_str()->check(SeedValidator());
  sub->add_option("-o,--output", output, "also write the results as JSON to this file");
  static bool verify = false;
  sub->add_flag("--verify", verify,
                "re-check every solved plan as 'acyclic verify' would (after a round trip through the plan file "
                "format) and count the invalid ones (exit 1 if any)");
  sub->callback([&run]() {
    run = []() {
      Problem problem = loadProblem(problemFile);
      if (!output.empty()) checkWritable(output, "-o");
      const char* names[] = {"guide", "equilibrium", "collision", "ik", "total", "per_step"};
      std::map<std::string, Column> cols;
      ContactOutcomeCounts outcomes;
      int solved = 0;
      std::map<std::string, int> statuses;
      const Planner planner;
      // One set-up (limb volumes, sample databases) for every run: it depends on the robot only.
      const std::shared_ptr<const PlannerSetup> setup = planner.prepare(problem);
      int verified = 0;
      std::vector<std::uint64_t> invalidSeeds;
      nlohmann::ordered_json perRun = nlohmann::ordered_json::array();  // one record per run (distributions)
      for (int i = 0; i < runs; ++i) {
        problem.parameters.seed = seed + static_cast<std::uint64_t>(i);
        const PlanResult r = planner.solve(problem, *setup);
        ++statuses[toString(r.status)];
        outcomes += r.diagnostics.outcomes;
        {
          nlohmann::ordered_json rec{
              {"seed", problem.parameters.seed}, {"status", toString(r.status)}, {"states", r.plan.states.size()}};
          for (const auto& [k, v] : r.plan.timings) rec["ms"][k] = 1e3 * v;
          perRun.push_back(std::move(rec));
        }
        if (!r.solved()) continue;
        ++solved;
        if (verify) {
          const Plan emitted = readPlanFromString(planToJson(r.plan, problem.robot->model),
                                                  "<plan of seed " + std::to_string(problem.parameters.seed) + ">",
                                                  problem.robot->model);
          const VerifyReport v = verifyPlan(problem, emitted);
          ++verified;
          if (!v.ok()) {
            invalidSeeds.push_back(problem.parameters.seed);
            const Violation& first = v.violations.front();
            std::printf("seed %llu: INVALID plan, %zu violations, first: state %d: %s: %s\n",
                        static_cast<unsigned long long>(problem.parameters.seed), v.violations.size(), first.state,
                        first.check.c_str(), first.message.c_str());
          }
        }
        auto t = [&r](const char* k) {
          const auto it = r.plan.timings.find(k);
          return it == r.plan.timings.end() ? 0.0 : 1e3 * it->second;
        };
        const double total = t("guide") + t("contacts");
        cols["guide"].add(t("guide"));
        cols["equilibrium"].add(t("equilibrium"));
        cols["collision"].add(t("collision"));
        cols["ik"].add(t("generate") + t("maintain"));
        cols["total"].add(total);
        cols["per_step"].add(total / static_cast<double>(std::max<std::size_t>(1, r.plan.states.size())));
      }
      const double rate = 100.0 * solved / runs;
      std::printf("%s: %d runs from seed %llu, %d solved (%.1f %%)\n\n", problem.name.c_str(), runs,
                  static_cast<unsigned long long>(seed), solved, rate);
      if (verify) std::printf("verify: %d plans checked, %zu invalid\n\n", verified, invalidSeeds.size());
      std::printf("| ms | min | avg | max |\n|---|---|---|---|\n");
      for (const char* n : names) {
        const Column& c = cols[n];
        if (c.n)
          std::printf("| %s | %.3f | %.3f | %.3f |\n", n, c.min, c.avg(), c.max);
        else
          std::printf("| %s | - | - | - |\n", n);
      }
      const double all = std::max<long>(1, outcomes.total());
      std::printf("\n| outcome (Table III) | share |\n|---|---|\n");
      const std::pair<const char*, long> shares[] = {
          {"success", outcomes.success},         {"kinematic", outcomes.kinematic},
          {"collision", outcomes.collision},     {"equilibrium", outcomes.equilibrium},
          {"unsupported", outcomes.unsupported}, {"no_candidates", outcomes.noCandidates}};
      for (const auto& [n, v] : shares) std::printf("| %s | %.1f %% |\n", n, 100.0 * v / all);
      std::printf(
          "\n(ik = GenerateContact + MaintainContact: retrieval, IK and the generator's tests; "
          "total = guide + P2, set-up excluded; per step = total / states)\n");
      if (!output.empty()) {
        nlohmann::ordered_json j;
        j["problem"] = problem.name;
        j["runs"] = runs;
        j["seed"] = seed;
        j["solved"] = solved;
        j["success_rate"] = rate / 100.0;
        j["statuses"] = statuses;
        if (verify) {
          j["verified"] = verified;
          j["invalid"] = invalidSeeds.size();
          j["invalid_seeds"] = invalidSeeds;
        }
        for (const char* n : names) {
          const Column& c = cols[n];
          j["ms"][n] = c.n ? nlohmann::ordered_json{{"min", c.min}, {"avg", c.avg()}, {"max", c.max}}
                           : nlohmann::ordered_json(nullptr);
        }
        for (const auto& [n, v] : shares) j["outcome_shares"][n] = v / all;
        j["per_run"] = std::move(perRun);
        writeFileAtomic(output, j.dump(1) + "\n");
      }
      return solved == runs && invalidSeeds.empty() ? 0 : 1;
    };
  });
}

}  // namespace acyclic::cli
