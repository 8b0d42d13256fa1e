#include "acyclic/planner/replanning.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "acyclic/contact/contact_sequence_planner.hpp"
#include "acyclic/contact/limb_sample_database.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/core/log.hpp"
#include "acyclic/core/stopwatch.hpp"
#include "acyclic/guide/guide_planner.hpp"
#include "acyclic/planner/planner_setup.hpp"
#include "acyclic/reachability/reachability_checker.hpp"
#include "acyclic/scene/scene_query.hpp"
#include "planner/attempts.hpp"

namespace acyclic {

int editState(const ProblemEdit& edit, const Plan& current) {
  const int n = static_cast<int>(current.states.size());
  if (edit.atState >= 0) return edit.atState < n ? edit.atState : -1;
  for (int i = 0; i < n; ++i)
    if (current.states[static_cast<std::size_t>(i)].root.position.x() >= edit.atX) return i;
  return -1;
}

struct Replanner::Data {
  std::shared_ptr<const PlannerSetup> setup;
};

namespace {

// The path sampled every 1e-3 of weighted arc length, to find the arc of the point nearest to
// a root configuration.
struct SampledPath {
  std::vector<double> arc;
  std::vector<RootConfiguration> at;
  explicit SampledPath(const RootPath& path) {
    const double length = path.length();
    const int n = std::max(1, static_cast<int>(std::ceil(length / 1e-3)));
    for (int i = 0; i <= n; ++i) {
      arc.push_back(length * i / n);
      at.push_back(path.at(arc.back()));
    }
  }
  double nearestArc(const RootConfiguration& r) const {
    double best = std::numeric_limits<double>::infinity(), where = 0;
    for (std::size_t i = 0; i < at.size(); ++i) {
      const double d = rootDistance(at[i], r);
      if (d < best) {
        best = d;
        where = arc[i];
      }
    }
    return where;
  }
};

int limbOf(const RobotDescription& d, const std::string& name) {
  for (std::size_t k = 0; k < d.limbs.size(); ++k)
    if (d.limbs[k].name == name) return static_cast<int>(k);
  return -1;
}

void drop(std::deque<int>& q, int l) { q.erase(std::remove(q.begin(), q.end(), l), q.end()); }

// The FIFO queues of state k, replayed as State::breakContact / makeContact would have changed
// them: the initial state's contacts in limb order, then every broke / made of the prefix.
void replayQueues(const Problem& problem, const Plan& plan, int k, std::deque<int>& freeQ, std::deque<int>& contactQ) {
  const RobotDescription& d = *problem.robot;
  for (int l : problem.limbs) {
    bool inContact = false;
    for (const PlanContact& c : plan.states.front().contacts) inContact |= limbOf(d, c.limb) == l;
    (inContact ? contactQ : freeQ).push_back(l);
  }
  for (int i = 1; i <= k; ++i) {
    const PlanState& s = plan.states[static_cast<std::size_t>(i)];
    if (const int l = s.broke.empty() ? -1 : limbOf(d, s.broke); l >= 0) {
      drop(contactQ, l);
      drop(freeQ, l);
      freeQ.push_back(l);
    }
    if (const int l = s.made.empty() ? -1 : limbOf(d, s.made); l >= 0) {
      drop(contactQ, l);
      drop(freeQ, l);
      contactQ.push_back(l);
    }
  }
}

// A contact of state k as a P2 contact, on its obstacle as the scene is now. @return "" or why
// it cannot be.
std::string rebuildContact(const RobotDescription& d, const Scene& scene, const PlanContact& pc, int k,
                           LimbContact& c) {
  const int l = limbOf(d, pc.limb);
  if (l < 0) return "state " + std::to_string(k) + ": unknown limb '" + pc.limb + "'";
  const Limb& limb = d.limbs[static_cast<std::size_t>(l)];
  c.limb = l;
  c.type = limb.contactType;
  c.X_WC = pc.placement;
  c.halfSize =
      limb.contactType == ContactType::Surface ? Eigen::Vector2d(0.5 * limb.soleSize) : Eigen::Vector2d::Zero();
  c.mu = pc.friction;
  c.obstacle = scene.find(pc.obstacle);
  if (c.obstacle < 0)
    return "state " + std::to_string(k) + ": the " + pc.limb + " contact is on obstacle '" + pc.obstacle +
           "', which the scene no longer has";
  NearestPointRequest req;
  req.maxDistance = 2e-3;
  req.filter.mask.assign(scene.size(), false);
  req.filter.mask[static_cast<std::size_t>(c.obstacle)] = true;
  NearestPointResult res;
  SceneQueryData sq;
  if (!nearestSurfacePoint(scene, c.position(), req, res, sq))
    return "state " + std::to_string(k) + ": the " + pc.limb + " contact is no longer on obstacle '" + pc.obstacle +
           "' (moved)";
  c.triangle = res.triangle;
  return "";
}

// Queues consistent with the state's contacts (a plan edited by hand may disagree).
void reconcileQueues(const std::vector<LimbContact>& contacts, std::deque<int>& freeQ, std::deque<int>& contactQ) {
  for (const LimbContact& c : contacts)
    if (std::find(contactQ.begin(), contactQ.end(), c.limb) == contactQ.end()) {
      drop(freeQ, c.limb);
      contactQ.push_back(c.limb);
    }
  for (int l : std::deque<int>(contactQ)) {
    bool has = false;
    for (const LimbContact& c : contacts) has |= c.limb == l;
    if (!has) {
      drop(contactQ, l);
      freeQ.push_back(l);
    }
  }
}

// State k of the plan as a P2 state in the scene as it is now. @return "" or why it cannot be.
std::string rebuildState(const Problem& problem, const Plan& plan, int k, State& st) {
  const RobotDescription& d = *problem.robot;
  const Scene& scene = *problem.scene;
  const PlanState& ps = plan.states[static_cast<std::size_t>(k)];
  std::deque<int> freeQ, contactQ;
  replayQueues(problem, plan, k, freeQ, contactQ);
  st = State();
  st.root = ps.root;
  st.q = ps.q;
  st.com = ps.com;
  st.b0 = ps.b0;
  st.robustness = ps.robustness;
  std::vector<LimbContact> contacts;
  for (const PlanContact& pc : ps.contacts) {
    LimbContact c;
    if (std::string why = rebuildContact(d, scene, pc, k, c); !why.empty()) return why;
    contacts.push_back(c);
  }
  reconcileQueues(contacts, freeQ, contactQ);
  st.freeLimbs = freeQ;
  for (int l : contactQ)
    for (const LimbContact& c : contacts)
      if (c.limb == l) st.makeContact(c);  // contacts sorted by limb, queue order kept
  st.broke = st.made = -1;
  return "";
}

// The old guide up to state k's root (rootK), and its key configurations before it.
void guidePrefix(const Plan& current, const RootConfiguration& rootK, RootPath& prefix,
                 std::vector<RootConfiguration>& prefixKeys) {
  if (current.guide.empty()) return;
  const SampledPath sampled(current.guide);
  const double arcK = sampled.nearestArc(rootK);
  const auto& w = current.guide.waypoints;
  prefix.waypoints.push_back(w.front());
  double acc = 0;
  for (std::size_t i = 1; i < w.size(); ++i) {
    acc += rootDistance(w[i - 1], w[i]);
    if (acc >= arcK - 1e-9) break;
    prefix.waypoints.push_back(w[i]);
  }
  for (const RootConfiguration& key : current.keyConfigurations)
    if (sampled.nearestArc(key) < arcK - 1e-9) prefixKeys.push_back(key);
}

// The outcome of a replan from state k into the result and its plan: status, message,
// diagnostics, timings and counters.
void recordReplan(PlanResult& result, const detail::AttemptTotals& totals, const Stopwatch& total, int k,
                  PlanStatus status, std::string message) {
  Plan& plan = result.plan;
  result.status = status;
  result.message = std::move(message);
  plan.status = status;
  detail::recordDiagnostics(plan, result);
  result.diagnostics.outcomes = totals.p2.outcomes;
  plan.timings["setup"] = 0;  // done once by the Replanner (setupSeconds())
  plan.timings["guide"] = totals.guideSeconds;
  plan.timings["contacts"] = totals.contactSeconds;
  plan.timings["total"] = total.seconds();
  int changes = 0;
  for (std::size_t i = static_cast<std::size_t>(k) + 1; i < plan.states.size(); ++i)
    changes += !plan.states[i].broke.empty() + !plan.states[i].made.empty();
  plan.counters["replanned_from_state"] = k;
  plan.counters["guides"] = result.diagnostics.guides;
  plan.counters["states"] = static_cast<double>(plan.states.size());
  plan.counters["contact_changes"] = changes;  // of the new part
  plan.counters["key_configurations"] = static_cast<double>(plan.keyConfigurations.size());
  detail::recordP2(plan, totals.p2);
}

void checkReplan(const Plan& current, int k, const RobotDescription& robot) {
  if (!current.robot.empty() && current.robot != robot.model.name())
    throw InputError(current.problemFile, "robot",
                     "plan is for robot '" + current.robot + "', not " + robot.model.name());
  if (k < 0 || k >= static_cast<int>(current.states.size()))
    throw InputError("", "state",
                     "state " + std::to_string(k) + " is not a state of the plan (it has " +
                         std::to_string(current.states.size()) + ")");
}

}  // namespace

Replanner::Replanner(const Problem& problem, PlannerOptions options)
    : Replanner(problem, Planner(options).prepare(problem), options) {}

Replanner::Replanner(const Problem& problem, std::shared_ptr<const PlannerSetup> setup, PlannerOptions options)
    : problem_(problem), options_(std::move(options)), d_(std::make_unique<Data>()) {
  validate(problem);
  if (!setup || !setup->fits(problem))
    throw InputError(problem.file, "setup", "the planner set-up does not fit the problem (robot, limbs, samples)");
  d_->setup = std::move(setup);
}

Replanner::~Replanner() = default;

double Replanner::setupSeconds() const { return d_->setup->seconds; }

const PlannerSetup& Replanner::setup() const { return *d_->setup; }

PlanResult Replanner::replan(const Plan& current, int k) const {
  Stopwatch total;
  const Problem& problem = problem_;
  const RobotDescription& robot = *problem.robot;
  const Scene& scene = *problem.scene;
  checkReplan(current, k, robot);
  PlanResult result;
  Plan& plan = result.plan;
  detail::setPlanHeader(problem, plan);
  plan.states.assign(current.states.begin(), current.states.begin() + k + 1);
  // The old guide up to state k, and its key configurations before it.
  RootPath prefix;
  std::vector<RootConfiguration> prefixKeys;
  guidePrefix(current, current.states[static_cast<std::size_t>(k)].root, prefix, prefixKeys);
  plan.guide = prefix;
  plan.keyConfigurations = prefixKeys;
  detail::AttemptTotals totals;
  auto finish = [&](PlanStatus status, std::string message) {
    recordReplan(result, totals, total, k, status, std::move(message));
    return result;
  };

  State initial;
  if (std::string why = rebuildState(problem, current, k, initial); !why.empty())
    return finish(PlanStatus::InvalidStart, "invalid start: " + why);
  {
    ContactSequencePlanner check(robot, scene, d_->setup->databases, problem.sequenceParameters());
    State s = initial;
    if (!check.validState(s))
      return finish(PlanStatus::InvalidStart, "invalid start: state " + std::to_string(k) +
                                                  " is not valid in the edited scene: " + check.diagnostics().reason);
  }

  // The attempt loop of Planner::solve, from state k: P2 interpolates from its state along the
  // new guide's keys (the first one state k's root exactly), and the new part follows the
  // kept one in the plan.
  detail::AttemptSpec spec;
  spec.start = initial.root;
  spec.runP2 = [&initial](ContactSequencePlanner& p2, std::vector<RootConfiguration>& keys) {
    keys.front() = initial.root;  // the guide starts there; keep state k's root exactly
    return p2.interpolate(initial, keys);
  };
  spec.store = [&, k](Plan& out, const GuideResult& g, const std::vector<RootConfiguration>& keys,
                      const SequenceResult& s) {
    out.states.resize(static_cast<std::size_t>(k) + 1);
    for (std::size_t i = 1; i < s.states.size(); ++i)
      out.states.push_back(detail::toPlanState(robot, scene, s.states[i]));
    out.guide = prefix;
    for (const RootConfiguration& w : spliceRepairedKeys(g.path, keys, s.keys, s.repairedKeys).waypoints)
      out.guide.waypoints.push_back(w);
    out.keyConfigurations = prefixKeys;
    for (const RootConfiguration& key : s.keys.empty() ? keys : s.keys) out.keyConfigurations.push_back(key);
  };
  spec.invalidStartContext = "state " + std::to_string(k) + ": ";
  spec.logContext = "replan from state " + std::to_string(k) + ", ";
  spec.failureContext = " of the replan from state " + std::to_string(k);
  spec.p2InvalidStart = false;  // state k was checked above
  spec.elapsed = [&total]() { return total.seconds(); };
  auto [status, message] = detail::runAttempts(problem, *d_->setup, options_.stop, spec, result, totals);
  return finish(status, std::move(message));
}

}  // namespace acyclic
