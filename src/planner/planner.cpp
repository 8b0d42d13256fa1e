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
#include "acyclic/reachability/limb_self_collision.hpp"
#include "acyclic/reachability/reachability_checker.hpp"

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

void setKeyRepairBounds(KeyRepairParameters& repair, const GuideParameters& guide, RootValidityFn rootValid) {
  repair.seed = guide.seed;
  repair.positionBounds = guide.positionBounds;
  repair.rpyLower = guide.rpyLower;
  repair.rpyUpper = guide.rpyUpper;
  repair.rootValid = std::move(rootValid);
}

void recordDiagnostics(Plan& plan, const PlanResult& result) {
  plan.diagnostics.clear();
  if (result.status == PlanStatus::Solved) return;
  plan.diagnostics["message"] = result.message;
  if (!result.diagnostics.reason.empty()) plan.diagnostics["reason"] = result.diagnostics.reason;
  if (!result.diagnostics.limb.empty()) plan.diagnostics["limb"] = result.diagnostics.limb;
  if (result.diagnostics.keyConfiguration >= 0)
    plan.diagnostics["key_configuration"] = std::to_string(result.diagnostics.keyConfiguration);
}

void recordP2(Plan& plan, const SequenceDiagnostics& p2) {
  plan.timings["generate"] = p2.generateSeconds;
  plan.timings["maintain"] = p2.maintainSeconds;
  plan.timings["collision"] = p2.collisionSeconds;
  plan.timings["equilibrium"] = p2.equilibriumSeconds;
  plan.counters["intermediate_states"] = p2.intermediateStates;
  plan.counters["key_repair_attempts"] = p2.keyRepair.attempts;
  plan.counters["key_repair_candidates"] = p2.keyRepair.candidates;
  plan.counters["key_repairs"] = p2.keyRepair.repaired;
  const ContactOutcomeCounts& o = p2.outcomes;
  plan.counters["outcome_success"] = static_cast<double>(o.success);
  plan.counters["outcome_no_candidates"] = static_cast<double>(o.noCandidates);
  plan.counters["outcome_kinematic"] = static_cast<double>(o.kinematic);
  plan.counters["outcome_unsupported"] = static_cast<double>(o.unsupported);
  plan.counters["outcome_collision"] = static_cast<double>(o.collision);
  plan.counters["outcome_equilibrium"] = static_cast<double>(o.equilibrium);
}

PlanState toPlanState(const RobotDescription& d, const Scene& scene, const State& s) {
  PlanState p;
  p.root = s.root;
  p.q = s.q;
  p.com = s.com;
  p.b0 = s.b0;
  p.robustness = s.robustness;
  for (const LimbContact& c : s.contacts) {
    PlanContact pc;
    pc.limb = d.limbs[static_cast<std::size_t>(c.limb)].name;
    pc.placement = c.X_WC;
    pc.normal = c.normal();
    pc.friction = c.mu;
    pc.obstacle = c.obstacle >= 0 ? scene.obstacle(static_cast<std::size_t>(c.obstacle)).name() : std::string();
    p.contacts.push_back(pc);
  }
  if (s.broke >= 0) p.broke = d.limbs[static_cast<std::size_t>(s.broke)].name;
  if (s.made >= 0) p.made = d.limbs[static_cast<std::size_t>(s.made)].name;
  return p;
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
  plan.problem = problem.name;
  plan.problemFile = problem.file;
  if (problem.robot) plan.robot = problem.robot->model.name();
  plan.seed = problem.parameters.seed;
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
    pr.seconds = load + clock.seconds();
    options_.onProgress(pr);
  }
  return solve(problem, *setup, setup->seconds, load);
}

PlanResult Planner::solve(const Problem& problem, const PlannerSetup& setup) const {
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
  validate(problem);
  if (!setup.fits(problem))
    throw InputError(problem.file, "setup",
                     "the planner set-up was prepared for another robot, limbs or sample parameters");
  const RobotDescription& robot = *problem.robot;
  const Scene& scene = *problem.scene;
  const ProblemParameters& pp = problem.parameters;
  PlanResult result;
  Plan& plan = result.plan;
  plan.problem = problem.name;
  plan.problemFile = problem.file;
  plan.robot = robot.model.name();
  plan.seed = pp.seed;
  double guideSeconds = 0, contactSeconds = 0;
  SequenceDiagnostics p2;  // accumulated over the attempts
  const ReachabilityVolumes& volumes = setup.volumes;
  const std::vector<const LimbSampleDatabase*>& databases = setup.databases;

  const ReachabilityRequest reachability = problem.reachabilityRequest();
  const GuideParameters baseGuide = problem.guideParameters();
  SequencePlannerParameters sp = problem.sequenceParameters();
  sp.contacts.hulls = setup.hulls;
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
  const TerminationCondition& user = options_.stop;
  auto finish = [&](PlanStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    plan.status = status;
    recordDiagnostics(plan, result);
    result.diagnostics.outcomes = p2.outcomes;
    plan.timings["load"] = loadSeconds;
    plan.timings["setup"] = setupSeconds;
    plan.timings["guide"] = guideSeconds;
    plan.timings["contacts"] = contactSeconds;
    plan.timings["total"] = total.seconds();
    int changes = 0;
    for (const PlanState& s : plan.states) changes += !s.broke.empty() + !s.made.empty();
    plan.counters["guides"] = result.diagnostics.guides;
    plan.counters["states"] = static_cast<double>(plan.states.size());
    plan.counters["contact_changes"] = changes;
    plan.counters["key_configurations"] = static_cast<double>(plan.keyConfigurations.size());
    recordP2(plan, p2);
    report(PlanProgress::Phase::Done, result.diagnostics.guides - 1, status, -1, 0, 0);
    return result;
  };

  // One attempt: a guide with the attempt's seed, then P2 along it. Everything mutable is
  // local (checker, guide planner, contact generator), so attempts run on several threads.
  struct Attempt {
    GuideResult guide;
    SequenceResult p2;
    bool ranP2 = false;
    double guideSeconds = 0, contactSeconds = 0;
  };
  auto runAttempt = [&](int attempt, double remaining, Attempt& a) {
    ReachabilityChecker checker(volumes, scene);
    GuideParameters gp = baseGuide;
    gp.seed = guideSeed(pp.seed, attempt);
    gp.timeLimit = std::min(pp.guideTimeLimit, remaining);
    gp.stop = user;
    problem.setTerrainProjection(gp);
    report(PlanProgress::Phase::Guide, attempt, PlanStatus::Solved, -1, 0, 0);
    Stopwatch gw;
    GuidePlanner guide(reachabilityValidity(checker, reachability), gp, static_cast<int>(robot.extraRootJoints.size()));
    a.guide = guide.plan(problem.start, problem.goal);
    a.guideSeconds = gw.seconds();
    if (!a.guide.solved() || user()) return;
    SequencePlannerParameters local = sp;
    local.timeLimit = std::max(0.0, remaining - a.guideSeconds);
    local.stop = user;
    if (options_.onProgress)
      local.onKey = [&, attempt](int key, int keys, int states) {
        report(PlanProgress::Phase::Contacts, attempt, PlanStatus::Solved, key, keys, states);
      };
    setKeyRepairBounds(local.repair, gp, reachabilityValidity(checker, reachability));
    Stopwatch cw;
    ContactSequencePlanner sequence(robot, scene, databases, local);
    a.p2 = sequence.plan(a.guide.keyConfigurations, start);
    a.ranP2 = true;
    a.contactSeconds = cw.seconds();
  };

  // Attempts 0, 1, ... in rounds of `threads` run in parallel; the results are taken in
  // attempt order and the first decisive one ends planning, exactly as a serial run would
  // (same plan and counters for any thread count; only the timings differ).
  const int threads = std::max(1, pp.threads);
  const int attempts = std::max(0, pp.maxReplans) + 1;
  for (int first = 0; first < attempts;) {
    if (user()) return finish(PlanStatus::Stopped, "stopped before guide " + std::to_string(first));
    const double remaining = pp.timeLimit - total.seconds();
    if (remaining <= 0)
      return finish(PlanStatus::TimeLimit, "time limit of " + std::to_string(pp.timeLimit) + " s reached");
    const int n = std::min(threads, attempts - first);
    std::vector<Attempt> round(static_cast<std::size_t>(n));
    if (n == 1) {
      runAttempt(first, remaining, round[0]);
    } else {
      std::vector<std::thread> workers;
      std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i)
        workers.emplace_back([&, i]() {
          try {
            runAttempt(first + i, remaining, round[static_cast<std::size_t>(i)]);
          } catch (...) {
            errors[static_cast<std::size_t>(i)] = std::current_exception();
          }
        });
      for (std::thread& w : workers) w.join();
      for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);
    }
    for (int i = 0; i < n; ++i) {
      const Attempt& a = round[static_cast<std::size_t>(i)];
      const GuideResult& g = a.guide;
      guideSeconds += a.guideSeconds;
      ++result.diagnostics.guides;
      const std::string stopped = "stopped during guide " + std::to_string(first + i);
      if (!g.solved() && user()) return finish(PlanStatus::Stopped, stopped);
      if (g.status == GuideStatus::InvalidStart) return finish(PlanStatus::InvalidStart, "invalid start: " + g.message);
      if (g.status == GuideStatus::InvalidGoal) return finish(PlanStatus::InvalidGoal, "invalid goal: " + g.message);
      if (!g.solved()) {
        if (total.seconds() >= pp.timeLimit) return finish(PlanStatus::TimeLimit, "guide: " + g.message);
        result.diagnostics.reason = g.message;
        if (g.status == GuideStatus::TimeLimit) return finish(PlanStatus::GuideFailed, "guide failed: " + g.message);
        continue;  // an invalid key configuration: another guide
      }
      if (!a.ranP2) return finish(PlanStatus::Stopped, stopped);  // stopped between the guide and P2
      const SequenceResult& s = a.p2;
      plan.guide = spliceRepairedKeys(g.path, g.keyConfigurations, s.keys, s.repairedKeys);
      plan.keyConfigurations = s.keys.empty() ? g.keyConfigurations : s.keys;
      contactSeconds += a.contactSeconds;
      p2.outcomes += s.diagnostics.outcomes;
      p2.generateSeconds += s.diagnostics.generateSeconds;
      p2.maintainSeconds += s.diagnostics.maintainSeconds;
      p2.collisionSeconds += s.diagnostics.collisionSeconds;
      p2.equilibriumSeconds += s.diagnostics.equilibriumSeconds;
      p2.intermediateStates += s.diagnostics.intermediateStates;
      p2.keyRepair += s.diagnostics.keyRepair;
      plan.states.clear();
      for (const State& st : s.states) plan.states.push_back(toPlanState(robot, scene, st));
      result.diagnostics.keyConfiguration = s.diagnostics.keyConfiguration;
      result.diagnostics.limb =
          s.diagnostics.limb >= 0 ? robot.limbs[static_cast<std::size_t>(s.diagnostics.limb)].name : std::string();
      result.diagnostics.reason = s.diagnostics.reason;
      if (s.success()) {
        result.diagnostics.reason.clear();
        return finish(PlanStatus::Solved, "solved");
      }
      if (user()) return finish(PlanStatus::Stopped, stopped);  // the plan as far as P2 got
      if (s.status == SequenceStatus::InvalidStart)
        return finish(PlanStatus::InvalidStart, "invalid start: " + s.diagnostics.reason);
      if (s.status == SequenceStatus::TimeLimit)
        return finish(PlanStatus::TimeLimit,
                      "time limit reached at key configuration " + std::to_string(s.diagnostics.keyConfiguration));
      ACYCLIC_INFO("guide " << first + i << ": contact planning failed at key configuration "
                            << s.diagnostics.keyConfiguration << ": " << s.diagnostics.reason);
    }
    first += n;
  }
  return finish(PlanStatus::ContactPlanningFailed,
                "contact planning failed at key configuration " + std::to_string(result.diagnostics.keyConfiguration) +
                    " of guide " + std::to_string(result.diagnostics.guides) +
                    (result.diagnostics.limb.empty() ? std::string() : " (limb " + result.diagnostics.limb + ")") +
                    ": " + result.diagnostics.reason);
}

}  // namespace acyclic
