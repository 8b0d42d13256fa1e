#include "planner/attempts.hpp"

#include <algorithm>
#include <exception>
#include <optional>
#include <thread>

#include "acyclic/core/log.hpp"
#include "acyclic/core/stopwatch.hpp"
#include "acyclic/planner/planner_setup.hpp"
#include "acyclic/reachability/reachability_checker.hpp"

namespace acyclic::detail {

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

void setPlanHeader(const Problem& problem, Plan& plan) {
  plan.problem = problem.name;
  plan.problemFile = problem.file;
  if (problem.robot) plan.robot = problem.robot->model.name();  // none: a problem stopped before validation
  plan.seed = problem.parameters.seed;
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

namespace {

// One attempt's outcome: a guide with the attempt's seed, then P2 along it.
struct Attempt {
  GuideResult guide;
  SequenceResult p2;
  std::vector<RootConfiguration> keys;  // those P2 ran along
  bool ranP2 = false;
  double guideSeconds = 0, contactSeconds = 0, motionSeconds = 0;
  Motion motion;               // P3: assembled when P2 succeeded with motion on
  int transitionsPlanned = 0;  // P3: transitions planned (candidates included)
};

// What every attempt of one request shares (read only: attempts run on several threads).
struct AttemptContext {
  const Problem& problem;
  const PlannerSetup& setup;
  const TerminationCondition& stop;
  const AttemptSpec& spec;
  ReachabilityRequest reachability;
  GuideParameters guide;
  SequencePlannerParameters sequence;
};

void report(const AttemptContext& c, PlanProgress::Phase phase, int attempt, int key, int keys, int states) {
  if (c.spec.report) c.spec.report(phase, attempt, PlanStatus::Solved, key, keys, states);
}

// Plans the guide (P1), then the contacts along it (P2). Everything mutable is local
// (checker, guide planner, contact generator).
void runAttempt(const AttemptContext& c, int attempt, double remaining, Attempt& a) {
  const Problem& problem = c.problem;
  const RobotDescription& robot = *problem.robot;
  ReachabilityChecker checker(c.setup.volumes, *problem.scene);
  GuideParameters gp = c.guide;
  gp.seed = guideSeed(problem.parameters.seed, attempt);
  gp.timeLimit = std::min(problem.parameters.guideTimeLimit, remaining);
  gp.stop = c.stop;
  problem.setTerrainProjection(gp);
  report(c, PlanProgress::Phase::Guide, attempt, -1, 0, 0);
  Stopwatch gw;
  GuidePlanner guide(reachabilityValidity(checker, c.reachability), gp, static_cast<int>(robot.extraRootJoints.size()));
  a.guide = guide.plan(c.spec.start, problem.goal);
  a.guideSeconds = gw.seconds();
  if (!a.guide.solved() || c.stop()) return;
  SequencePlannerParameters local = c.sequence;
  local.timeLimit = std::max(0.0, remaining - a.guideSeconds);
  local.stop = c.stop;
  if (c.spec.report)
    local.onKey = [&c, attempt](int key, int keys, int states) {
      report(c, PlanProgress::Phase::Contacts, attempt, key, keys, states);
    };
  setKeyRepairBounds(local.repair, gp, reachabilityValidity(checker, c.reachability));
  std::unique_ptr<MotionPlanner> motion;
  if (problem.parameters.motion) {
    motion = std::make_unique<MotionPlanner>(robot, *problem.scene, MotionParameters(),
                                             acceptanceParameters(local.contacts), local.contacts.ik);
    local.transitionCheck = [m = motion.get()](const State& from, const State& to, std::string& why) {
      return m->check(from, to, why);
    };
  }
  Stopwatch cw;
  ContactSequencePlanner sequence(robot, *problem.scene, c.setup.databases, local);
  a.keys = a.guide.keyConfigurations;
  a.p2 = c.spec.runP2(sequence, a.keys);
  a.ranP2 = true;
  if (motion && a.p2.success()) {
    std::string why;
    if (!motion->assemble(a.p2.states, a.motion, why)) {  // every transition was checked: a broken invariant
      a.p2.status = SequenceStatus::Failed;
      a.p2.diagnostics.reason = "motion: " + why;
    }
  }
  a.contactSeconds = cw.seconds();
  if (motion) {
    a.motionSeconds = motion->seconds();
    a.transitionsPlanned = motion->transitionsPlanned();
  }
}

// Attempts first .. first + n - 1, in parallel when n > 1.
std::vector<Attempt> runRound(const AttemptContext& c, int first, int n, double remaining) {
  std::vector<Attempt> round(static_cast<std::size_t>(n));
  if (n == 1) {
    runAttempt(c, first, remaining, round[0]);
    return round;
  }
  std::vector<std::thread> workers;
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    workers.emplace_back([&, i]() {
      try {
        runAttempt(c, first + i, remaining, round[static_cast<std::size_t>(i)]);
      } catch (...) {
        errors[static_cast<std::size_t>(i)] = std::current_exception();
      }
    });
  for (std::thread& w : workers) w.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return round;
}

void addP2(SequenceDiagnostics& sum, const SequenceDiagnostics& d) {
  sum.outcomes += d.outcomes;
  sum.generateSeconds += d.generateSeconds;
  sum.maintainSeconds += d.maintainSeconds;
  sum.collisionSeconds += d.collisionSeconds;
  sum.equilibriumSeconds += d.equilibriumSeconds;
  sum.intermediateStates += d.intermediateStates;
  sum.motionRejections += d.motionRejections;
  sum.keyRepair += d.keyRepair;
}

using Decision = std::optional<std::pair<PlanStatus, std::string>>;

// Takes attempt `index` into the result: a decision ends planning, none means another guide.
Decision takeAttempt(const AttemptContext& c, int index, const Attempt& a, PlanResult& result, AttemptTotals& totals) {
  const ProblemParameters& pp = c.problem.parameters;
  const GuideResult& g = a.guide;
  totals.guideSeconds += a.guideSeconds;
  ++result.diagnostics.guides;
  const std::string stopped = "stopped during guide " + std::to_string(index);
  if (!g.solved() && c.stop()) return {{PlanStatus::Stopped, stopped}};
  if (g.status == GuideStatus::InvalidStart)
    return {{PlanStatus::InvalidStart, "invalid start: " + c.spec.invalidStartContext + g.message}};
  if (g.status == GuideStatus::InvalidGoal) return {{PlanStatus::InvalidGoal, "invalid goal: " + g.message}};
  if (!g.solved()) {
    if (c.spec.elapsed() >= pp.timeLimit) return {{PlanStatus::TimeLimit, "guide: " + g.message}};
    result.diagnostics.reason = g.message;
    if (g.status == GuideStatus::TimeLimit) return {{PlanStatus::GuideFailed, "guide failed: " + g.message}};
    return std::nullopt;  // an invalid key configuration: another guide
  }
  if (!a.ranP2) return {{PlanStatus::Stopped, stopped}};  // stopped between the guide and P2
  const SequenceResult& s = a.p2;
  totals.contactSeconds += a.contactSeconds;
  addP2(totals.p2, s.diagnostics);
  c.spec.store(result.plan, g, a.keys, s);
  totals.motionSeconds += a.motionSeconds;
  totals.transitionsPlanned += a.transitionsPlanned;
  result.plan.motion = a.motion;
  const RobotDescription& robot = *c.problem.robot;
  result.diagnostics.keyConfiguration = s.diagnostics.keyConfiguration;
  result.diagnostics.limb =
      s.diagnostics.limb >= 0 ? robot.limbs[static_cast<std::size_t>(s.diagnostics.limb)].name : std::string();
  result.diagnostics.reason = s.diagnostics.reason;
  if (s.success()) {
    result.diagnostics.reason.clear();
    return {{PlanStatus::Solved, "solved"}};
  }
  if (c.stop()) return {{PlanStatus::Stopped, stopped}};  // the plan as far as P2 got
  if (c.spec.p2InvalidStart && s.status == SequenceStatus::InvalidStart)
    return {{PlanStatus::InvalidStart, "invalid start: " + s.diagnostics.reason}};
  if (s.status == SequenceStatus::TimeLimit)
    return {{PlanStatus::TimeLimit,
             "time limit reached at key configuration " + std::to_string(s.diagnostics.keyConfiguration)}};
  ACYCLIC_INFO(c.spec.logContext << "guide " << index << ": contact planning failed at key configuration "
                                 << s.diagnostics.keyConfiguration << ": " << s.diagnostics.reason);
  return std::nullopt;
}

}  // namespace

std::pair<PlanStatus, std::string> runAttempts(const Problem& problem, const PlannerSetup& setup,
                                               const TerminationCondition& stop, const AttemptSpec& spec,
                                               PlanResult& result, AttemptTotals& totals) {
  AttemptContext c{problem,
                   setup,
                   stop,
                   spec,
                   problem.reachabilityRequest(),
                   problem.guideParameters(),
                   problem.sequenceParameters()};
  c.sequence.contacts.hulls = setup.hulls;
  const ProblemParameters& pp = problem.parameters;
  const int threads = std::max(1, pp.threads);
  const int attempts = std::max(0, pp.maxReplans) + 1;
  for (int first = 0; first < attempts;) {
    if (stop()) return {PlanStatus::Stopped, "stopped before guide " + std::to_string(first)};
    const double remaining = pp.timeLimit - spec.elapsed();
    if (remaining <= 0) return {PlanStatus::TimeLimit, "time limit of " + std::to_string(pp.timeLimit) + " s reached"};
    const int n = std::min(threads, attempts - first);
    const std::vector<Attempt> round = runRound(c, first, n, remaining);
    for (int i = 0; i < n; ++i)
      if (Decision d = takeAttempt(c, first + i, round[static_cast<std::size_t>(i)], result, totals)) return *d;
    first += n;
  }
  return {PlanStatus::ContactPlanningFailed,
          "contact planning failed at key configuration " + std::to_string(result.diagnostics.keyConfiguration) +
              " of guide " + std::to_string(result.diagnostics.guides) + spec.failureContext +
              (result.diagnostics.limb.empty() ? std::string() : " (limb " + result.diagnostics.limb + ")") + ": " +
              result.diagnostics.reason};
}

}  // namespace acyclic::detail
