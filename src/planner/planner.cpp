#include "acyclic/planner/planner.hpp"

#include <algorithm>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "acyclic/contact/contact_sequence_planner.hpp"
#include "acyclic/contact/limb_sample_database.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/core/log.hpp"
#include "acyclic/core/parallel.hpp"
#include "acyclic/core/stopwatch.hpp"
#include "acyclic/core/termination.hpp"
#include "acyclic/guide/guide_planner.hpp"
#include "acyclic/planner/planner_setup.hpp"
#include "acyclic/reachability/limb_self_collision.hpp"
#include "acyclic/reachability/reachability_checker.hpp"
#include "acyclic/reachability/rom_builder.hpp"
#include "planner/attempts.hpp"

namespace acyclic {

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Solved:
      return "solved";
    case PlanStatus::GuideFailed:
      return "guide_failed";
    case PlanStatus::ContactPlanningFailed:
      return "contact_planning_failed";
    case PlanStatus::TimeLimit:
      return "time_limit";
    case PlanStatus::InvalidStart:
      return "invalid_start";
    case PlanStatus::InvalidGoal:
      return "invalid_goal";
    case PlanStatus::Stopped:
      return "stopped";
  }
  return "?";
}

bool parse(std::string_view text, PlanStatus& status) {
  for (const PlanStatus s :
       {PlanStatus::Solved, PlanStatus::GuideFailed, PlanStatus::ContactPlanningFailed, PlanStatus::TimeLimit,
        PlanStatus::InvalidStart, PlanStatus::InvalidGoal, PlanStatus::Stopped})
    if (text == toString(s)) {
      status = s;
      return true;
    }
  return false;
}

std::string planStatusNames() {
  std::string names;
  for (const PlanStatus s :
       {PlanStatus::Solved, PlanStatus::GuideFailed, PlanStatus::ContactPlanningFailed, PlanStatus::TimeLimit,
        PlanStatus::InvalidStart, PlanStatus::InvalidGoal, PlanStatus::Stopped})
    names += std::string(names.empty() ? "" : ", ") + toString(s);
  return names;
}

const char* toString(PlanProgress::Phase phase) {
  switch (phase) {
    case PlanProgress::Phase::SetUp:
      return "set_up";
    case PlanProgress::Phase::Guide:
      return "guide";
    case PlanProgress::Phase::Contacts:
      return "contacts";
    case PlanProgress::Phase::Done:
      return "done";
  }
  return "?";
}

std::uint64_t guideSeed(std::uint64_t seed, int attempt) {
  if (attempt == 0) return seed;
  // splitmix64 of the seed and the attempt: independent streams per replan.
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(attempt);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

bool PlannerSetup::fits(const Problem& problem) const {
  if (problem.robot != robot || problem.parameters.samples != samples ||
      problem.parameters.octreeResolution != octreeResolution)
    return false;
  for (int k : problem.limbs)
    if (k < 0 || k >= static_cast<int>(databases.size()) || !databases[static_cast<std::size_t>(k)]) return false;
  return true;
}

TerminationCondition Planner::timeLimitCondition(const Problem& problem) const {
  return TerminationCondition::after(problem.parameters.timeLimit,
                                     options_.start ? *options_.start : std::chrono::steady_clock::now());
}

PlanResult timeLimitResult(const Problem& problem, const std::string& where, double loadSeconds, double setupSeconds) {
  return stoppedEarly(problem, PlanStatus::TimeLimit,
                      "time limit of " + std::to_string(problem.parameters.timeLimit) + " s reached " + where,
                      loadSeconds, setupSeconds);
}

PlanResult stoppedEarly(const Problem& problem, PlanStatus status, const std::string& message, double loadSeconds,
                        double setupSeconds) {
  PlanResult result;
  result.status = status;
  result.message = message;
  result.diagnostics.reason = result.message;
  Plan& plan = result.plan;
  detail::setPlanHeader(problem, plan);
  plan.status = status;
  plan.timings["load"] = loadSeconds;
  plan.timings["setup"] = setupSeconds;
  plan.timings["guide"] = 0;
  plan.timings["contacts"] = 0;
  plan.timings["total"] = loadSeconds + setupSeconds;
  plan.counters["guides"] = 0;
  plan.counters["states"] = 0;
  return result;
}

std::shared_ptr<const PlannerSetup> Planner::prepare(const Problem& problem, const TerminationCondition& stop) const {
  validate(problem);
  Stopwatch clock;
  const RobotDescription& robot = *problem.robot;
  auto setup = std::make_shared<PlannerSetup>();
  setup->robot = problem.robot;
  setup->limbs = problem.limbs;
  setup->samples = problem.parameters.samples;
  setup->octreeResolution = problem.parameters.octreeResolution;
  for (int k : problem.limbs)
    if (k < 0 || k >= static_cast<int>(robot.limbs.size()))
      throw InputError(problem.file, "limbs", "no limb " + std::to_string(k));
  RomParameters rp = options_.rom;
  rp.stop = stop;
  rp.progress = rp.progress || options_.progress;
  SampleDatabaseParameters dp;
  dp.samples = problem.parameters.samples;
  dp.seed = options_.databaseSeed;
  dp.resolution = problem.parameters.octreeResolution;
  dp.progress = options_.progress;
  dp.stop = stop;
  // The geometries' hulls, computed on first use by whichever build needs them, once.
  auto hulls = std::make_shared<const SamplingHullCache>(robot);
  if (!rp.hulls) rp.hulls = hulls;
  dp.hulls = hulls;
  setup->hulls = hulls;
  // One job per limb ROM and per planned limb's database, independent (own seeded streams),
  // run on setupThreads threads: the set-up does not depend on the thread count.
  const std::size_t L = robot.limbs.size();
  std::vector<ConvexPolytope> roms(L);
  setup->storage.resize(L);
  setup->databases.assign(L, nullptr);
  std::vector<int> dbLimbs;
  for (int k : problem.limbs)
    if (std::find(dbLimbs.begin(), dbLimbs.end(), k) == dbLimbs.end()) dbLimbs.push_back(k);
  const int jobs = static_cast<int>(L + dbLimbs.size());
  // The databases first: they are the longer jobs (a fixed 10^5 samples; a ROM stops once its
  // hull converges), so the last jobs to start are the shorter ones and the threads finish
  // closer together.
  const int D = static_cast<int>(dbLimbs.size());
  parallelFor(jobs, options_.setupThreads, [&](int j) {
    if (j >= D) {
      const int k = j - D;
      roms[static_cast<std::size_t>(k)] = loadOrBuildRom(robot, k, rp, options_.romCacheDir);
    } else {
      const int k = dbLimbs[static_cast<std::size_t>(j)];
      setup->storage[static_cast<std::size_t>(k)] = loadOrBuildSampleDatabase(robot, k, dp, options_.sampleCacheDir);
    }
  });
  setup->volumes = ReachabilityVolumes(robot, std::move(roms));
  for (int k : dbLimbs) setup->databases[static_cast<std::size_t>(k)] = &setup->storage[static_cast<std::size_t>(k)];
  setup->seconds = clock.seconds();
  return setup;
}

PlanResult Planner::solve(const Problem& problem) const {
  const double load =
      options_.start ? std::chrono::duration<double>(std::chrono::steady_clock::now() - *options_.start).count() : 0.0;
  if (load >= problem.parameters.timeLimit) return timeLimitResult(problem, "while loading", load, 0.0);
  Stopwatch clock;
  std::shared_ptr<const PlannerSetup> setup;
  const TerminationCondition limit = timeLimitCondition(problem);
  const TerminationCondition& user = options_.stop;
  try {
    setup =
        prepare(problem, user.active() ? TerminationCondition([&user]() { return user(); }, limit.deadline()) : limit);
  } catch (const Interrupted& e) {
    if (user())
      return stoppedEarly(problem, PlanStatus::Stopped, std::string("stopped during set-up (") + e.what() + ")", load,
                          clock.seconds());
    return timeLimitResult(problem, std::string("during set-up (") + e.what() + ")", load, clock.seconds());
  }
  if (options_.onProgress) {
    PlanProgress pr;
    pr.phase = PlanProgress::Phase::SetUp;
    pr.seconds = load + setup->seconds;  // the clock solve() continues from (its `total`)
    options_.onProgress(pr);
  }
  return solve(problem, *setup, setup->seconds, load);
}

PlanResult Planner::solve(const Problem& problem, const PlannerSetup& setup) const {
  validate(problem);  // (solve(problem) validates in prepare)
  const double load =
      options_.start ? std::chrono::duration<double>(std::chrono::steady_clock::now() - *options_.start).count() : 0.0;
  return solve(problem, setup, 0.0, load);
}

PlanResult Planner::solve(const Problem& problem, const PlannerSetup& setup, double setupSeconds,
                          double loadSeconds) const {
  // The time limit counts the loading (options.start) and the set-up when solve did it.
  Stopwatch clock;
  struct Elapsed {
    const Stopwatch& clock;
    double before;
    double seconds() const { return before + clock.seconds(); }
  } total{clock, loadSeconds + setupSeconds};
  if (!setup.fits(problem))
    throw InputError(problem.file, "setup",
                     "the planner set-up was prepared for another robot, limbs or sample parameters");
  const RobotDescription& robot = *problem.robot;
  const Scene& scene = *problem.scene;
  PlanResult result;
  Plan& plan = result.plan;
  detail::setPlanHeader(problem, plan);
  detail::AttemptTotals totals;  // accumulated over the attempts
  const VecX* start = problem.startConfiguration ? &problem.startConfiguration->q : nullptr;

  // Progress reports, one at a time (attempts may run on several threads).
  std::mutex progressMutex;
  auto report = [&](PlanProgress::Phase phase, int attempt, PlanStatus status, int key, int keys, int states) {
    if (!options_.onProgress) return;
    PlanProgress pr;
    pr.phase = phase;
    pr.attempt = attempt;
    pr.status = status;
    pr.keyConfiguration = key;
    pr.keyConfigurations = keys;
    pr.states = states;
    pr.seconds = total.seconds();
    const std::lock_guard<std::mutex> lock(progressMutex);
    options_.onProgress(pr);
  };
  auto finish = [&](PlanStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    plan.status = status;
    detail::recordDiagnostics(plan, result);
    result.diagnostics.outcomes = totals.p2.outcomes;
    plan.timings["load"] = loadSeconds;
    plan.timings["setup"] = setupSeconds;
    plan.timings["guide"] = totals.guideSeconds;
    plan.timings["contacts"] = totals.contactSeconds - totals.motionSeconds;
    plan.timings["total"] = total.seconds();
    if (problem.parameters.motion) {
      plan.timings["motion"] = totals.motionSeconds;
      plan.counters["motion_transitions_planned"] = totals.transitionsPlanned;
      plan.counters["motion_rejections"] = totals.p2.motionRejections;
      plan.counters["motion_samples"] = static_cast<double>(plan.motion.q.size());
    }
    int changes = 0;
    for (const PlanState& s : plan.states) changes += !s.broke.empty() + !s.made.empty();
    plan.counters["guides"] = result.diagnostics.guides;
    plan.counters["states"] = static_cast<double>(plan.states.size());
    plan.counters["contact_changes"] = changes;
    plan.counters["key_configurations"] = static_cast<double>(plan.keyConfigurations.size());
    detail::recordP2(plan, totals.p2);
    report(PlanProgress::Phase::Done, result.diagnostics.guides - 1, status, -1, 0, 0);
    return result;
  };

  detail::AttemptSpec spec;
  spec.start = problem.start;
  spec.runP2 = [start](ContactSequencePlanner& p2, std::vector<RootConfiguration>& keys) {
    return p2.plan(keys, start);
  };
  spec.store = [&robot, &scene](Plan& out, const GuideResult& g, const std::vector<RootConfiguration>& keys,
                                const SequenceResult& s) {
    out.guide = spliceRepairedKeys(g.path, keys, s.keys, s.repairedKeys);
    out.keyConfigurations = s.keys.empty() ? keys : s.keys;
    out.states.clear();
    for (const State& st : s.states) out.states.push_back(detail::toPlanState(robot, scene, st));
  };
  if (options_.onProgress) spec.report = report;
  spec.elapsed = [&total]() { return total.seconds(); };
  auto [status, message] = detail::runAttempts(problem, setup, options_.stop, spec, result, totals);
  return finish(status, std::move(message));
}

}  // namespace acyclic
