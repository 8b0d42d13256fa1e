// `acyclic bench PROBLEM.yaml --runs N [--seed S] [--verify] [--shard I/K] [-o RESULT.json]`: plans the
// problem N times with seeds S, S+1, ... and reports the success rate, min / avg / max of the paper's
// Table IV columns (guide, equilibrium, collision, IK = MaintainContact + GenerateContact, total =
// guide + P2, per step = total / states) and the Table III outcome shares, as a Markdown table
// on stdout and, with -o, as JSON. --verify re-checks every solved plan (planner/verify.hpp, after a
// round trip through the plan format) and counts the invalid ones. Exit 0 when every run solved
// (and, with --verify, every plan is valid), 1 otherwise, 2 bad input.
// The JSON also has per_run: seed, status, states, the plan's timings (ms) and outcome counts of every
// run, for the time distributions of docs/results.md (scripts/results-report.py).
//
// Campaigns that shard: `--shard I/K` runs only the runs k (seed S + k) with k mod K == I and writes
// one JSON line per run (a run record, with the campaign's problem, runs, first seed and shard);
// `acyclic bench --merge PARTS... [-o RESULT.json]` reads the lines of every shard and gives the
// summary (stdout and JSON) of the unsharded campaign. Both go through summarize() below, from the
// run records sorted by seed, so merged shards and one run agree on everything but the timings.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/core/progress.hpp"
#include "acyclic/io/plan_io.hpp"
#include "acyclic/io/problem_io.hpp"
#include "acyclic/planner/planner.hpp"
#include "acyclic/planner/verify.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "commands.hpp"

namespace acyclic::cli {

namespace {
using Json = nlohmann::ordered_json;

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

/// Table III outcome names, in the order of the printed table and of a record's "outcomes".
constexpr const char* kOutcomes[] = {"success",     "kinematic",   "collision",
                                     "equilibrium", "unsupported", "no_candidates"};
constexpr const char* kColumns[] = {"guide",     "contacts", "motion", "equilibrium",
                                    "collision", "ik",       "total",  "per_step"};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// The record of one run: seed, status, states, timings (ms), Table III outcome counts and, when
/// the campaign verifies, whether the solved plan passed (violations, first violation).
Json runRecord(const PlanResult& r, std::uint64_t seed, const VerifyReport* verified) {
  Json rec{{"seed", seed}, {"status", toString(r.status)}, {"states", r.plan.states.size()}};
  rec["ms"] = Json::object();
  for (const auto& [k, v] : r.plan.timings) rec["ms"][k] = 1e3 * v;
  const ContactOutcomeCounts& o = r.diagnostics.outcomes;
  const long counts[] = {o.success, o.kinematic, o.collision, o.equilibrium, o.unsupported, o.noCandidates};
  for (std::size_t i = 0; i < std::size(kOutcomes); ++i) rec["outcomes"][kOutcomes[i]] = counts[i];
  if (verified) {
    rec["valid"] = verified->ok();
    if (!verified->ok()) {
      const Violation& first = verified->violations.front();
      rec["violations"] = verified->count();
      rec["first_violation"] = "state " + std::to_string(first.state) + ": " + first.check + ": " + first.message;
    }
  }
  return rec;
}

/// Prints the campaign's Markdown summary and returns its JSON (with per_run = `records`, which
/// must be sorted by seed) and exit code in `code`.
Json summarize(const std::string& problem, std::uint64_t firstSeed, bool verify, const std::vector<Json>& records,
               int& code) {
  std::map<std::string, Column> cols;
  std::map<std::string, long> outcomes;
  for (const char* n : kOutcomes) outcomes[n] = 0;
  std::map<std::string, int> statuses;
  int solved = 0, verified = 0;
  std::vector<std::uint64_t> invalidSeeds;
  std::vector<double> contactTimes, motionTimes;
  for (const Json& rec : records) {
    ++statuses[rec["status"].get<std::string>()];
    for (const char* n : kOutcomes) outcomes[n] += rec["outcomes"][n].get<long>();
    if (rec["status"] != "solved") continue;
    ++solved;
    if (verify && rec.contains("valid")) {
      ++verified;
      if (!rec["valid"].get<bool>()) {
        invalidSeeds.push_back(rec["seed"].get<std::uint64_t>());
        std::printf("seed %llu: INVALID plan, %llu violations, first: %s\n",
                    static_cast<unsigned long long>(invalidSeeds.back()),
                    static_cast<unsigned long long>(rec["violations"].get<std::uint64_t>()),
                    rec["first_violation"].get<std::string>().c_str());
      }
    }
    const Json& ms = rec["ms"];
    auto t = [&ms](const char* k) { return ms.contains(k) ? ms[k].get<double>() : 0.0; };
    const double total = t("guide") + t("contacts") + t("motion");
    cols["guide"].add(t("guide"));
    cols["contacts"].add(t("contacts"));
    contactTimes.push_back(t("contacts"));
    if (ms.contains("motion")) {
      cols["motion"].add(t("motion"));
      motionTimes.push_back(t("motion"));
    }
    cols["equilibrium"].add(t("equilibrium"));
    cols["collision"].add(t("collision"));
    cols["ik"].add(t("generate") + t("maintain"));
    cols["total"].add(total);
    cols["per_step"].add(total / static_cast<double>(std::max<std::size_t>(1, rec["states"].get<std::size_t>())));
  }
  const int runs = static_cast<int>(records.size());
  const double rate = runs ? 100.0 * solved / runs : 0.0;
  std::printf("%s: %d runs from seed %llu, %d solved (%.1f %%)\n\n", problem.c_str(), runs,
              static_cast<unsigned long long>(firstSeed), solved, rate);
  if (verify) std::printf("verify: %d plans checked, %zu invalid\n\n", verified, invalidSeeds.size());
  if (!motionTimes.empty())
    std::printf("motion: median %.3f ms against contacts median %.3f ms (solved runs)\n\n", median(motionTimes),
                median(contactTimes));
  std::printf("| ms | min | avg | max |\n|---|---|---|---|\n");
  for (const char* n : kColumns) {
    const Column& c = cols[n];
    if (!c.n && std::string(n) == "motion") continue;  // a campaign without --motion
    if (c.n)
      std::printf("| %s | %.3f | %.3f | %.3f |\n", n, c.min, c.avg(), c.max);
    else
      std::printf("| %s | - | - | - |\n", n);
  }
  long sum = 0;
  for (const auto& [n, v] : outcomes) sum += v;
  const double all = static_cast<double>(std::max<long>(1, sum));
  std::printf("\n| outcome (Table III) | share |\n|---|---|\n");
  for (const char* n : kOutcomes) std::printf("| %s | %.1f %% |\n", n, 100.0 * static_cast<double>(outcomes[n]) / all);
  std::printf(
      "\n(ik = GenerateContact + MaintainContact: retrieval, IK and the generator's tests; "
      "contacts = P2 without its motion; motion = P3 (with --motion); total = guide + contacts + motion, set-up "
      "excluded; per step = total / states)\n");

  Json j;
  j["problem"] = problem;
  j["runs"] = runs;
  j["seed"] = firstSeed;
  j["solved"] = solved;
  j["success_rate"] = rate / 100.0;
  j["statuses"] = statuses;
  if (verify) {
    j["verified"] = verified;
    j["invalid"] = invalidSeeds.size();
    j["invalid_seeds"] = invalidSeeds;
  }
  for (const char* n : kColumns) {
    const Column& c = cols[n];
    j["ms"][n] = c.n ? Json{{"min", c.min}, {"avg", c.avg()}, {"max", c.max}} : Json(nullptr);
  }
  for (const char* n : kOutcomes) j["outcome_shares"][n] = static_cast<double>(outcomes[n]) / all;
  if (!motionTimes.empty()) j["median_ms"] = {{"contacts", median(contactTimes)}, {"motion", median(motionTimes)}};
  j["per_run"] = records;
  code = solved == runs && invalidSeeds.empty() ? 0 : 1;
  return j;
}

/// "I/K" with 0 <= I < K.
bool parseShard(const std::string& s, int& index, int& count) {
  const auto slash = s.find('/');
  if (slash == std::string::npos) return false;
  try {
    std::size_t a = 0, b = 0;
    index = std::stoi(s.substr(0, slash), &a);
    count = std::stoi(s.substr(slash + 1), &b);
    if (a != slash || b != s.size() - slash - 1) return false;
  } catch (const std::exception&) {
    return false;
  }
  return count >= 1 && index >= 0 && index < count;
}

/// Keys of a shard line that describe the campaign, not the run (removed in per_run).
constexpr const char* kCampaignKeys[] = {"problem", "runs", "first_seed", "shard", "verify"};

/// `acyclic bench --merge PARTS...`: the unsharded summary from the shards' JSON lines.
int merge(const std::vector<std::string>& parts, const std::string& output) {
  std::string problem;
  long runs = -1;
  std::uint64_t firstSeed = 0;
  bool verify = false;
  std::map<std::uint64_t, Json> bySeed;
  std::map<std::uint64_t, std::string> where;  // seed -> "file:line" of its record
  for (const std::string& file : parts) {
    std::istringstream in(readFile(file));
    std::string text;
    for (int lineNo = 1; std::getline(in, text); ++lineNo) {
      if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
      const std::string field = "line " + std::to_string(lineNo);
      Json rec;
      try {
        rec = Json::parse(text);
      } catch (const std::exception& e) {
        throw InputError(file, field, std::string("malformed JSON: ") + e.what());
      }
      for (const char* k : {"problem", "runs", "first_seed", "verify", "seed", "status", "states", "ms", "outcomes"})
        if (!rec.is_object() || !rec.contains(k))
          throw InputError(file, field, std::string("missing '") + k + "' (not a line of 'acyclic bench --shard')");
      try {
        const std::string p = rec["problem"].get<std::string>();
        const long n = rec["runs"].get<long>();
        const std::uint64_t s0 = rec["first_seed"].get<std::uint64_t>();
        const bool v = rec["verify"].get<bool>();
        if (runs < 0) {
          problem = p, runs = n, firstSeed = s0, verify = v;
        } else if (p != problem || n != runs || s0 != firstSeed || v != verify) {
          throw InputError(file, field,
                           "another campaign: problem '" + p + "', " + std::to_string(n) + " runs from seed " +
                               std::to_string(s0) + (v ? ", verified" : "") + "; expected problem '" + problem + "', " +
                               std::to_string(runs) + " runs from seed " + std::to_string(firstSeed) +
                               (verify ? ", verified" : ""));
        }
        const std::uint64_t seed = rec["seed"].get<std::uint64_t>();
        if (seed < firstSeed || seed >= firstSeed + static_cast<std::uint64_t>(runs))
          throw InputError(file, field + ".seed",
                           "seed " + std::to_string(seed) + " is outside the campaign's seeds " +
                               std::to_string(firstSeed) + ".." + std::to_string(firstSeed + runs - 1));
        const std::string here = file + ":" + std::to_string(lineNo);
        if (const auto it = where.find(seed); it != where.end())
          throw InputError(file, field + ".seed", "seed " + std::to_string(seed) + " also at " + it->second);
        where[seed] = here;
        for (const char* k : kCampaignKeys) rec.erase(k);
        bySeed[seed] = std::move(rec);
      } catch (const nlohmann::json::exception& e) {
        throw InputError(file, field, std::string("wrong type: ") + e.what());
      }
    }
  }
  if (runs < 0) throw InputError(parts.empty() ? std::string() : parts.front(), "", "no run records to merge");
  if (static_cast<long>(bySeed.size()) != runs) {
    for (std::uint64_t s = firstSeed;; ++s)
      if (!bySeed.count(s))
        throw InputError("", "",
                         "the shards hold " + std::to_string(bySeed.size()) + " of the campaign's " +
                             std::to_string(runs) + " runs: seed " + std::to_string(s) + " (run " +
                             std::to_string(s - firstSeed) + ") is missing, is a shard missing?");
  }
  std::vector<Json> records;
  records.reserve(bySeed.size());
  for (auto& [seed, rec] : bySeed) records.push_back(std::move(rec));
  int code = 0;
  const Json j = summarize(problem, firstSeed, verify, records, code);
  if (!output.empty()) writeFileAtomic(output, j.dump(1) + "\n");
  return code;
}
}  // namespace

void registerBench(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand(
      "bench",
      "Plan a problem N times (seeds S, S+1, ...) and report Table III / IV figures; --shard I/K runs a share of "
      "the seeds, --merge combines the shards");
  static std::string problemFile, output, shard;
  static int runs = 10;
  static std::uint64_t seed = 0;
  static std::vector<std::string> mergeParts;
  sub->add_option("PROBLEM", problemFile, "problem file (YAML); not with --merge");
  sub->add_option("--runs", runs, "number of runs")->capture_default_str()->check(CLI::Range(1, 1000000));
  sub->add_option("--seed", seed, "seed of the first run")->capture_default_str()->check(SeedValidator());
  sub->add_option("-o,--output", output,
                  "also write the results as JSON to this file (with --shard: the shard's JSON lines, one per run)");
  static bool verify = false;
  static bool benchMotion = false;
  sub->add_flag("--verify", verify,
                "re-check every solved plan as 'acyclic verify' would (after a round trip through the plan file "
                "format) and count the invalid ones (exit 1 if any)");
  sub->add_flag("--motion", benchMotion,
                "plan the whole-body motion of every transition too (P3, docs/motion.md); --verify then checks it");
  sub->add_option("--shard", shard,
                  "I/K: run only the runs k (seed S + k, k = 0..N-1) with k mod K == I (0 <= I < K) and write one "
                  "JSON line per run, to -o FILE or else to stdout; 'acyclic bench --merge' combines the K shards")
      ->check([](const std::string& s) {
        int i = 0, k = 0;
        return parseShard(s, i, k) ? std::string() : "expected I/K with 0 <= I < K, got '" + s + "'";
      });
  auto* mergeOpt = sub->add_option("--merge", mergeParts,
                                   "PARTS...: merge the JSON lines of the shards of one campaign (every seed once) "
                                   "into the summary of the unsharded campaign (stdout, and JSON with -o)");
  sub->callback([&run, sub, mergeOpt]() {
    if (mergeOpt->count()) {
      for (const char* o : {"PROBLEM", "--runs", "--seed", "--verify", "--shard"})
        if (sub->count(o)) throw CLI::ValidationError(std::string("--merge: ") + o + " comes from the shards' records");
      run = []() { return merge(mergeParts, output); };
      return;
    }
    if (problemFile.empty()) throw CLI::RequiredError("PROBLEM");
    run = []() {
      Problem problem = loadProblem(problemFile);
      if (benchMotion) problem.parameters.motion = true;
      if (!output.empty()) checkWritable(output, "-o");
      int shardIndex = 0, shardCount = 1;
      const bool sharded = !shard.empty() && parseShard(shard, shardIndex, shardCount);
      PlannerOptions po;
      po.progress = true;  // core/progress.hpp: a line on a terminal, start/end with -v when piped
      const Planner planner(po);
      // One set-up (limb volumes, sample databases) for every run: it depends on the robot only.
      const std::shared_ptr<const PlannerSetup> setup = planner.prepare(problem);
      ProgressStage runProgress("bench " + problem.name + " runs",
                                std::max(1, (runs - shardIndex + shardCount - 1) / shardCount));
      std::vector<Json> records;
      std::string lines;  // --shard -o: the shard's JSON lines, written at the end (atomically)
      for (int k = shardIndex; k < runs; k += shardCount) {
        problem.parameters.seed = seed + static_cast<std::uint64_t>(k);
        const PlanResult r = planner.solve(problem, *setup);
        runProgress.update(static_cast<long>(records.size()) + 1);
        VerifyReport report;
        if (verify && r.solved()) {
          const Plan emitted = readPlanFromString(planToJson(r.plan, problem.robot->model),
                                                  "<plan of seed " + std::to_string(problem.parameters.seed) + ">",
                                                  problem.robot->model);
          report = verifyPlan(problem, emitted);
        }
        records.push_back(runRecord(r, problem.parameters.seed, verify && r.solved() ? &report : nullptr));
        if (sharded) {
          Json line{
              {"problem", problem.name}, {"runs", runs}, {"first_seed", seed}, {"shard", shard}, {"verify", verify}};
          line.update(records.back());
          if (output.empty()) {
            std::printf("%s\n", line.dump().c_str());
            std::fflush(stdout);
          } else {
            lines += line.dump() + "\n";
          }
        }
      }
      runProgress.finish();
      if (sharded && output.empty()) {  // stdout holds the JSON lines only; the exit code tells
        int code = 0;
        for (const Json& rec : records)
          if (rec["status"] != "solved" || (rec.contains("valid") && !rec["valid"].get<bool>())) code = 1;
        return code;
      }
      if (sharded) {
        writeFileAtomic(output, lines);
        std::printf("shard %s of the campaign (%d runs from seed %llu): %zu runs written to %s\n", shard.c_str(), runs,
                    static_cast<unsigned long long>(seed), records.size(), output.c_str());
      }
      int code = 0;
      const Json j = summarize(problem.name, sharded ? seed + static_cast<std::uint64_t>(shardIndex) : seed, verify,
                               records, code);
      if (!output.empty() && !sharded) writeFileAtomic(output, j.dump(1) + "\n");
      return code;
    };
  });
}

}  // namespace acyclic::cli
