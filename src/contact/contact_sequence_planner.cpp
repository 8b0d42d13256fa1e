#include "acyclic/contact/contact_sequence_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_map>

#include "acyclic/core/error.hpp"
#include "acyclic/core/log.hpp"
#include "acyclic/core/stopwatch.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_collision.hpp"
#include "acyclic/scene/robot_scene.hpp"
#include "acyclic/scene/scene_query.hpp"

namespace acyclic {

const char* toString(SequenceStatus s) {
  switch (s) {
    case SequenceStatus::Success:
      return "success";
    case SequenceStatus::InvalidStart:
      return "invalid_start";
    case SequenceStatus::Failed:
      return "failed";
    case SequenceStatus::TimeLimit:
      return "time_limit";
  }
  return "?";
}

struct ContactSequencePlanner::Scratch {
  Scratch(const RobotDescription& d, const Scene& scene, const AcceptanceParameters& ap)
      : data(d.model), acceptance(d, scene, ap) {}
  RobotData data;
  SceneQueryData sq;
  ContactAcceptance acceptance;  // the one acceptance rule (contact_acceptance.hpp)
  EquilibriumResult eqr;
  std::vector<LimbChain> chains;
  std::vector<LimbVector> reference;        // per limb: reference posture's limb joints
  std::vector<std::vector<int>> freeOrder;  // per limb: samples closest to the reference first
  std::vector<LimbContact> none;            // no contact (a free limb's test)
  std::vector<char> planned;                // per limb
  Rejection why;                            // the last rejection of a state or contact test
  ContactResult cres;
  Stopwatch clock;
  // GenerateContact is a pure function of its request (no random choice, the scene and the
  // databases fixed for a P2 run). Algorithm 1's retries and the key repair ask the same
  // question again from the same state (HyQ on rubble: up to half of the calls), so the answers
  // of a run are kept, keyed by the request's bytes; a repeated call counts its outcome again.
  std::unordered_map<std::string, ContactResult> generated;
  std::string filterContext;      // with ContactRequest::alsoAccept: what the filter depends on (previous q, kind)
  std::string key;                // the request's bytes (reused buffer)
  ContactOutcomeCounts replayed;  // outcomes of the answers given again

  void findStance(const RobotDescription& d, const Scene& scene, const SequencePlannerParameters& parameters,
                  const VecX& q, std::vector<LimbContact>& stance, std::string& gaps);
  struct Transition;  // one genFullBody or intermediateContactState
};

ContactSequencePlanner::ContactSequencePlanner(const RobotDescription& d, const Scene& scene,
                                               std::vector<const LimbSampleDatabase*> databases,
                                               const SequencePlannerParameters& p)
    : description_(d), scene_(scene), databases_(std::move(databases)), parameters_(p) {
  generator_ = std::make_unique<ContactGenerator>(d, scene, databases_, p.contacts);
  s_ = std::make_unique<Scratch>(d, scene, acceptanceParameters(p.contacts));
  const RobotModel& model = d.model;
  const std::size_t nl = d.limbs.size();
  if (parameters_.limbs.empty()) {
    for (std::size_t k = 0; k < nl; ++k)
      if (databases_[k]) parameters_.limbs.push_back(static_cast<int>(k));
  }
  s_->planned.assign(nl, 0);
  for (int k : parameters_.limbs) {
    if (k < 0 || k >= static_cast<int>(nl)) throw InputError("", "limbs", "no limb " + std::to_string(k));
    if (!databases_[static_cast<std::size_t>(k)])
      throw InputError("", "limbs", "limb '" + d.limbs[static_cast<std::size_t>(k)].name + "' has no sample database");
    s_->planned[static_cast<std::size_t>(k)] = 1;
  }
  for (std::size_t k = 0; k < nl; ++k) {
    const Limb& limb = d.limbs[k];
    s_->chains.emplace_back(model, limb);
    LimbVector ref;
    s_->chains.back().get(d.defaultConfiguration(), ref);
    s_->reference.push_back(ref);
    const std::string heuristic = k < parameters_.heuristics.size() && !parameters_.heuristics[k].empty()
                                      ? parameters_.heuristics[k]
                                      : limb.heuristic;
    if (databases_[k]) generator_->setHeuristic(static_cast<int>(k), makeHeuristic(heuristic, ref, "", "heuristics"));
    std::vector<int> order;
    if (const LimbSampleDatabase* db = databases_[k]) {
      std::vector<double> dist(static_cast<std::size_t>(db->size()));
      // Fallback order of a free limb: its effector highest first along the vertical of the
      // reference posture (a raised foot or hand clears the surfaces it could hit).
      RobotData rd(model);
      forwardKinematics(model, rd, d.defaultConfiguration());
      LimbChain& ch = s_->chains.back();
      ch.setBase(rd.X_WJ[static_cast<std::size_t>(ch.parentJoint())]);
      const Vec3 upL = ch.X_WL().linear().transpose() * Vec3::UnitZ();
      for (int i = 0; i < db->size(); ++i) {
        dist[static_cast<std::size_t>(i)] = -upL.dot(db->position(i));
      }
      order.resize(dist.size());
      std::iota(order.begin(), order.end(), 0);
      const auto n = std::min<std::size_t>(order.size(), static_cast<std::size_t>(std::max(0, p.freeLimbSamples)));
      std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n), order.end(), [&](int a, int b) {
        const double da = dist[static_cast<std::size_t>(a)], db2 = dist[static_cast<std::size_t>(b)];
        return da < db2 || (da == db2 && a < b);
      });
      order.resize(n);
    }
    s_->freeOrder.push_back(std::move(order));
  }
}

ContactSequencePlanner::~ContactSequencePlanner() = default;

void ContactSequencePlanner::fail(int key, int limb, std::string reason) {
  diagnostics_.keyConfiguration = key;
  diagnostics_.limb = limb;
  diagnostics_.reason = std::move(reason);
  ACYCLIC_INFO("P2: key configuration " << key << ", limb "
                                        << (limb >= 0 ? description_.limbs[static_cast<std::size_t>(limb)].name : "-")
                                        << ": " << diagnostics_.reason);
}

bool ContactSequencePlanner::timeUp() const {
  return (std::isfinite(parameters_.timeLimit) && s_->clock.seconds() > parameters_.timeLimit) || parameters_.stop();
}

bool ContactSequencePlanner::limbCollides(int limb, const VecX& q) {
  ScopedTimer t(diagnostics_.collisionSeconds);
  Scratch& s = *s_;
  s.acceptance.setConfiguration(q);
  return !s.acceptance.collisionFree(&s.acceptance.limbGeometries(limb), s.none, s.why);
}

ContactStatus ContactSequencePlanner::generateContact(const ContactRequest& request, ContactResult& result) {
  // The generator applies the acceptance rule itself (contact_acceptance.hpp).
  ScopedTimer t(diagnostics_.generateSeconds);
  Scratch& s = *s_;
  std::string& k = s.key;
  k.clear();
  auto add = [&k](const void* data, std::size_t n) { k.append(static_cast<const char*>(data), n); };
  add(&request.limb, sizeof request.limb);
  if (request.configuration)
    add(request.configuration->data(), sizeof(double) * static_cast<std::size_t>(request.configuration->size()));
  const char previous = request.hasPreviousRoot ? 1 : 0;
  add(&previous, 1);
  if (request.hasPreviousRoot) add(request.previousRoot.data(), 3 * sizeof(double));
  if (request.contacts)
    for (const LimbContact& c : *request.contacts) {
      add(&c.limb, sizeof c.limb);
      add(&c.type, sizeof c.type);
      add(c.X_WC.data(), 16 * sizeof(double));
      add(c.halfSize.data(), 2 * sizeof(double));
      add(&c.mu, sizeof c.mu);
      add(&c.obstacle, sizeof c.obstacle);
      add(&c.triangle, sizeof c.triangle);
    }
  if (request.alsoAccept) {  // the filter's answer depends on the state the transition starts from
    const char filtered = 1;
    add(&filtered, 1);
    add(s.filterContext.data(), s.filterContext.size());
  }
  if (const auto it = s.generated.find(k); it != s.generated.end()) {
    result = it->second;
    s.replayed.record(result.status);
    return result.status;
  }
  generator_->generate(request, result);
  if (s.generated.size() >= kMaxRemembered) s.generated.clear();  // bounded memory
  s.generated.emplace(k, result);
  return result.status;
}

ContactOutcomeCounts ContactSequencePlanner::outcomes() const {
  ContactOutcomeCounts o = generator_->counts();  // GenerateContact and MaintainContact calls
  o += s_->replayed;
  return o;
}

ContactStatus ContactSequencePlanner::maintainContact(const LimbContact& c, VecX& q,
                                                      const std::vector<LimbContact>* others) {
  Scratch& s = *s_;
  ScopedTimer t(diagnostics_.maintainSeconds);
  MaintainRequest req;
  req.configuration = &q;
  req.contact = &c;
  req.contacts = others;
  req.checkEquilibrium = false;  // Algorithm 2 checks the equilibrium of the whole state
  generator_->maintain(req, s.cres);
  diagnostics_.maintainOutcomes.record(s.cres.status);
  if (s.cres.status == ContactStatus::Success) {
    q = s.cres.configuration;
  } else {
    s.why = s.cres.why;
  }
  return s.cres.status;
}

bool ContactSequencePlanner::freeLimbFree(int limb, VecX& q) {
  if (!limbCollides(limb, q)) return true;
  const auto L = static_cast<std::size_t>(limb);
  LimbChain& chain = s_->chains[L];
  LimbVector keep;
  chain.get(q, keep);
  {
    // The limb's own posture with its effector raised (a limb that just left its contact).
    forwardKinematics(description_.model, s_->data, q);
    chain.setBase(s_->data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
    chain.update(keep);
    IkTarget target;
    target.position = chain.X_WC().translation() + parameters_.freeLimbLift * Vec3::UnitZ();
    LimbVector ql = keep;
    IkResult ik;
    if (solveIk(chain, target, parameters_.contacts.ik, ql, ik) && chain.withinLimits(ql)) {
      chain.set(ql, q);
      if (!limbCollides(limb, q)) return true;
    }
  }
  chain.set(s_->reference[L], q);
  if (!limbCollides(limb, q)) return true;
  if (const LimbSampleDatabase* db = databases_[L]) {
    LimbVector qs;
    for (int i : s_->freeOrder[L]) {
      db->joints(i, qs);
      chain.set(qs, q);
      if (!limbCollides(limb, q)) return true;
    }
  }
  chain.set(keep, q);
  return false;
}

bool ContactSequencePlanner::validState(State& state) {
  Scratch& s = *s_;
  const RobotModel& model = description_.model;
  if (state.q.size() != model.nq() || !withinLimits(model, state.q, 1e-9)) {
    diagnostics_.reason = "joint limits";
    return false;
  }
  s.acceptance.setConfiguration(state.q);
  {
    // The equilibrium LP first: microseconds, against tens of them for the collision tests.
    ScopedTimer t(diagnostics_.equilibriumSeconds);
    state.com = s.acceptance.centerOfMass();
    const bool ok = s.acceptance.inEquilibrium(state.contacts, s.why, s.eqr);
    state.b0 = s.eqr.b0;
    state.robustness = s.eqr.robustness;
    if (!ok) {
      diagnostics_.reason = describe(description_, scene_, s.why);
      return false;
    }
  }
  ScopedTimer t(diagnostics_.collisionSeconds);
  if (!s.acceptance.collisionFree(nullptr, state.contacts, s.why)) {
    diagnostics_.reason = describe(description_, scene_, s.why);
    return false;
  }
  return true;
}

namespace {
std::string names(const RobotDescription& d, std::initializer_list<int> limbs) {
  std::string out;
  for (int k : limbs) {
    if (k < 0) continue;
    if (!out.empty()) out += ", ";
    out += d.limbs[static_cast<std::size_t>(k)].name;
  }
  return out;
}
}  // namespace

// Stance: the planned limbs whose contact frame (in q, whose kinematics `data` holds) lies
// within startProjection of a usable surface, projected onto it and supported. `gaps`: per
// limb without a stance contact, how far the nearest surface is.
void ContactSequencePlanner::Scratch::findStance(const RobotDescription& d, const Scene& scene,
                                                 const SequencePlannerParameters& parameters, const VecX& q,
                                                 std::vector<LimbContact>& stance, std::string& gaps) {
  NearestPointRequest nreq;
  nreq.filter.contactOnly = true;
  NearestPointResult nres;
  for (int k : parameters.limbs) {
    const auto L = static_cast<std::size_t>(k);
    const Limb& limb = d.limbs[L];
    LimbChain& chain = chains[L];
    chain.setBase(data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
    LimbVector ql;
    chain.get(q, ql);
    chain.update(ql);
    const Iso3 X_WC = chain.X_WC();
    nreq.surface.up = X_WC.linear().col(2);
    nreq.surface.maxAngle = limb.contactType == ContactType::Surface ? parameters.contacts.supportAngle : 3.2;
    nreq.maxDistance = parameters.startProjection;
    if (!nearestSurfacePoint(scene, X_WC.translation(), nreq, nres, sq)) {
      nreq.maxDistance = std::numeric_limits<double>::infinity();
      const bool any = nearestSurfacePoint(scene, X_WC.translation(), nreq, nres, sq);
      gaps += (gaps.empty() ? "" : ", ") + limb.name + " " +
              (any ? std::to_string(static_cast<int>(std::lround(nres.distance * 1000))) + " mm"
                   : std::string("no surface")) +
              " from a surface";
      continue;
    }
    LimbContact c;
    c.limb = k;
    c.type = limb.contactType;
    c.halfSize = 0.5 * limb.soleSize;
    c.X_WC = Iso3::Identity();
    c.X_WC.linear() = alignContactRotation(X_WC.linear(), nres.normal);
    c.X_WC.translation() = nres.point;
    c.mu = scene.obstacle(static_cast<std::size_t>(nres.obstacle))
               .friction()
               .value_or(parameters.contacts.defaultFriction);
    c.obstacle = nres.obstacle;
    c.triangle = nres.triangle;
    if (acceptance.supported(c, why)) {
      stance.push_back(c);
    } else {
      gaps +=
          (gaps.empty() ? "" : ", ") + limb.name + " sole not supported (corner " + std::to_string(why.corner) + ")";
    }
  }
}

bool ContactSequencePlanner::initialState(const RootConfiguration& root, const VecX* start, State& state) {
  Scratch& s = *s_;
  const RobotModel& model = description_.model;
  state = State();
  state.root = root;
  state.q = start ? *start : description_.defaultConfiguration();
  if (start)
    state.root = rootOf(description_, state.q);  // the state's root is its configuration's
  else
    setRoot(description_, root, state.q);
  forwardKinematics(model, s.data, state.q);
  // Stance: the planned limbs whose contact frame lies within startProjection of a usable
  // surface (projected onto it below).
  std::vector<LimbContact> stance;
  std::string gaps;  // per limb without a stance contact: how far the nearest surface is
  s.findStance(description_, scene_, parameters_, state.q, stance, gaps);
  // Keep the stance exactly (IK onto the surface points), with every stance contact.
  for (const LimbContact& c : stance) {
    VecX q = state.q;
    if (maintainContact(c, q) == ContactStatus::Success) {
      state.q = q;
      state.makeContact(c);
    }
  }
  for (int k : parameters_.limbs)
    if (!state.inContact(k)) state.freeLimbs.push_back(k);
  if (!start) {
    // Every other planned limb that can make a contact does, in limb order.
    const std::deque<int> free = state.freeLimbs;
    for (int k : free) {
      ContactRequest req;
      req.configuration = &state.q;
      req.limb = k;
      req.contacts = &state.contacts;
      generateContact(req, s.cres);
      if (s.cres.status == ContactStatus::Success) {
        state.q = s.cres.configuration;
        state.makeContact(s.cres.contact);
      }
    }
  }
  for (int k : std::deque<int>(state.freeLimbs)) freeLimbFree(k, state.q);
  state.broke = state.made = -1;
  if (!validState(state)) {
    fail(0, -1,
         "initial state: " + diagnostics_.reason + " (" + std::to_string(state.contacts.size()) + " contacts" +
             (gaps.empty() || !state.contacts.empty() ? std::string() : "; " + gaps) + ")");
    return false;
  }
  return true;
}

// One step of Algorithm 2 from `previous` into `next`. GenFullBody, at a new root: maintain all
// the contacts (at most one breaks), make one contact, or else reposition one at the new root.
// IntermediateContactState, at the same root: make one contact, or reposition or break one.
struct ContactSequencePlanner::Scratch::Transition {
  ContactSequencePlanner& planner;
  Scratch& s;
  const State& previous;
  State& next;
  const int key;
  int broken = -1;        // the limb whose contact broke
  std::string brokenWhy;  // why it broke
  std::string why;        // the last contact attempt's failure

  Transition(ContactSequencePlanner& p, const State& from, State& to, int keyIndex)
      : planner(p), s(*p.s_), previous(from), next(to), key(keyIndex) {}

  const std::string& limbName(int k) const { return planner.description_.limbs[static_cast<std::size_t>(k)].name; }

  // GenerateContact for limb k from state `from` (into s.cres). With a transition test (motion
  // on), each candidate is tried as the state `finish` completes from `from` plus the contact,
  // and refused unless valid with a motion (P3 inside the generator: the next candidate is tried).
  ContactStatus generate(const State& from, int k, int kind = 0, const std::function<bool(State&)>& finish = nullptr) {
    ContactRequest req;
    req.configuration = &from.q;
    req.limb = k;
    req.contacts = &from.contacts;
    req.hasPreviousRoot = true;
    req.previousRoot = previous.root.position;
    std::function<bool(const VecX&, const LimbContact&)> filter;
    if (finish && planner.parameters_.transitionCheck) {
      filter = [&](const VecX& q, const LimbContact& c) {
        State candidate = from;
        candidate.q = q;
        candidate.makeContact(c);
        candidate.made = k;
        return finish(candidate) && valid(candidate);
      };
      req.alsoAccept = &filter;
      setFilterContext(kind);
    }
    return planner.generateContact(req, s.cres);
  }

  // What a filtered GenerateContact depends on besides its request: the previous state and the
  // kind of candidate (which finish).
  void setFilterContext(int kind) {
    std::string& k = s.filterContext;
    k.assign(reinterpret_cast<const char*>(&kind), sizeof kind);
    k.append(reinterpret_cast<const char*>(previous.q.data()),
             sizeof(double) * static_cast<std::size_t>(previous.q.size()));
    for (const LimbContact& c : previous.contacts) {
      k.append(reinterpret_cast<const char*>(&c.limb), sizeof c.limb);
      k.append(reinterpret_cast<const char*>(c.X_WC.data()), 16 * sizeof(double));
    }
  }

  // A new contact too close to the old one to count as a move.
  bool nearlySame(const LimbContact& c, const LimbContact& old) const {
    return (c.position() - old.position()).norm() <= planner.parameters_.minReposition &&
           c.normal().dot(old.normal()) >= std::cos(planner.parameters_.contacts.supportAngle);
  }

  // The transition from `previous` to the candidate has a motion (transitionCheck, when set).
  bool motionFeasible(const State& candidate) {
    const auto& check = planner.parameters_.transitionCheck;
    if (!check) return true;
    std::string failure;
    if (check(previous, candidate, failure)) return true;
    planner.diagnostics_.reason = "motion: " + failure;
    ++planner.diagnostics_.motionRejections;
    return false;
  }

  // The candidate's free limbs made collision-free, the state valid and its transition feasible.
  bool valid(State& candidate) {
    return freeLimbsFree(candidate) && planner.validState(candidate) && motionFeasible(candidate);
  }

  // Every free limb of the candidate collision-free (stops at the first that cannot be).
  bool freeLimbsFree(State& candidate) {
    bool ok = true;
    for (int f : std::deque<int>(candidate.freeLimbs)) ok = ok && planner.freeLimbFree(f, candidate.q);
    return ok;
  }

  // MaintainContact, oldest contact first; at most one contact may break.
  bool maintainAll() {
    for (int k : previous.contactLimbs) {
      const LimbContact c = *next.contact(k);
      if (planner.maintainContact(c, next.q) == ContactStatus::Success) continue;
      if (broken >= 0) {
        planner.fail(key, k,
                     "contacts of " + names(planner.description_, {broken, k}) + " cannot both be maintained (" +
                         brokenWhy + "; " + describe(planner.description_, planner.scene_, s.why) + ")");
        return false;
      }
      broken = k;
      brokenWhy = describe(planner.description_, planner.scene_, s.why);
      next.breakContact(k);
      next.broke = k;
    }
    return true;
  }

  // The broken limb found (nearly) the contact it had: typically MaintainContact's IK, warm
  // started from the previous posture, missed a placement that the generator reaches from
  // a sample. Keep the old contact exactly from the new posture (the contact is then
  // maintained, nothing broken or made), or drop a candidate too close to count as a move
  // (false).
  bool keepOldContact(State& candidate, int k) {
    const LimbContact& old = *previous.contact(k);
    const LimbContact& c = s.cres.contact;
    if (nearlySame(c, old)) {
      candidate.breakContact(k);
      if (planner.maintainContact(old, candidate.q) != ContactStatus::Success) return false;
      candidate.makeContact(old);
      candidate.contactLimbs = previous.contactLimbs;  // the queue as if it had been maintained
      candidate.freeLimbs = previous.freeLimbs;
      candidate.broke = candidate.made = -1;
    }
    return true;
  }

  // GenerateContact for the free limbs, longest free first, until one contact is made.
  bool makeOne() {
    for (int k : std::deque<int>(next.freeLimbs)) {
      const auto finish = [&, k](State& candidate) { return k != broken || keepOldContact(candidate, k); };
      if (generate(next, k, 1, finish) != ContactStatus::Success) {
        why = limbName(k) + ": " + describe(planner.description_, planner.scene_, s.cres.why);
        continue;
      }
      State candidate = next;
      candidate.q = s.cres.configuration;
      candidate.makeContact(s.cres.contact);
      candidate.made = k;
      if (k == broken && !keepOldContact(candidate, k)) continue;
      if (valid(candidate)) {
        next = std::move(candidate);
        return true;
      }
      why = limbName(k) + ": " + planner.diagnostics_.reason;
    }
    return false;
  }

  // Every contact maintained but the state is not valid (typically the COM has left the
  // support): the oldest contact that can be is repositioned at the new root instead (one
  // contact broken and made by the same limb, the rule of the transition).
  bool reposition() {
    for (int k : std::deque<int>(next.contactLimbs)) {
      const LimbContact old = *next.contact(k);
      State base = next;
      base.breakContact(k);
      const auto finish = [&, k](State& candidate) {
        candidate.broke = candidate.made = k;
        return !nearlySame(candidate.contact(k) ? *candidate.contact(k) : old, old);
      };
      if (generate(base, k, 2, finish) != ContactStatus::Success) continue;
      const LimbContact& c = s.cres.contact;
      if (nearlySame(c, old)) continue;
      State candidate = base;
      candidate.q = s.cres.configuration;
      candidate.makeContact(c);
      candidate.broke = candidate.made = k;
      if (valid(candidate)) {
        next = std::move(candidate);
        return true;
      }
    }
    return false;
  }

  // IntermediateContactState's steps.

  // The candidate, its free limbs made collision-free, when it is valid: into `next`.
  bool accepted(State& candidate) {
    if (!valid(candidate)) return false;
    next = std::move(candidate);
    return true;
  }

  // A contact for a free limb, longest free first.
  bool contactForFreeLimb() {
    for (int k : previous.freeLimbs) {
      ContactRequest req;
      req.configuration = &previous.q;
      req.limb = k;
      req.contacts = &previous.contacts;
      std::function<bool(const VecX&, const LimbContact&)> filter;
      if (planner.parameters_.transitionCheck) {  // P3 inside the generator (see generate)
        filter = [&](const VecX& q, const LimbContact& c) {
          State candidate = previous;
          candidate.broke = -1;
          candidate.made = k;
          candidate.q = q;
          candidate.makeContact(c);
          return valid(candidate);
        };
        req.alsoAccept = &filter;
        setFilterContext(3);
      }
      planner.generateContact(req, s.cres);
      if (s.cres.status != ContactStatus::Success) continue;
      State candidate = previous;
      candidate.broke = -1;
      candidate.made = k;
      candidate.q = s.cres.configuration;
      candidate.makeContact(s.cres.contact);
      if (accepted(candidate)) return true;
    }
    return false;
  }

  // A new contact far enough from the old one to count as a move.
  bool moved(const LimbContact& c, const LimbContact& old) const {
    return (c.position() - old.position()).norm() > planner.parameters_.minReposition ||
           c.normal().dot(old.normal()) < std::cos(planner.parameters_.contacts.supportAngle);
  }

  // Limb k's contact repositioned (first where the limb will need it, toward the target), or
  // only broken.
  bool repositionOrBreak(int k, const RootConfiguration* target) {
    const LimbContact old = *previous.contact(k);
    State base = previous;
    base.breakContact(k);
    base.broke = k;
    base.made = -1;
    ContactRequest req;
    req.limb = k;
    req.contacts = &base.contacts;
    if (target && planner.parameters_.repositionTowardTarget) {
      // Where the limb will need its contact: generated with the root at the target, then kept
      // at the current root.
      VecX ahead = base.q;
      setRoot(planner.description_, *target, ahead);
      req.configuration = &ahead;
      req.hasPreviousRoot = true;
      req.previousRoot = previous.root.position;
      planner.generateContact(req, s.cres);
      if (s.cres.status == ContactStatus::Success) {
        const LimbContact c = s.cres.contact;
        State candidate = base;
        if (moved(c, old) && planner.maintainContact(c, candidate.q) == ContactStatus::Success) {
          candidate.makeContact(c);
          candidate.made = k;
          if (accepted(candidate)) return true;
        }
      }
      req.hasPreviousRoot = false;
    }
    req.configuration = &base.q;
    planner.generateContact(req, s.cres);
    if (s.cres.status == ContactStatus::Success) {
      const LimbContact& c = s.cres.contact;
      if (moved(c, old)) {
        State candidate = base;
        candidate.q = s.cres.configuration;
        candidate.makeContact(c);
        candidate.made = k;
        if (accepted(candidate)) return true;
      }
    }
    State candidate = base;
    return accepted(candidate);
  }
};

bool ContactSequencePlanner::genFullBody(const State& previous, const RootConfiguration& root, State& next, int key) {
  next = previous;
  next.broke = next.made = -1;
  next.root = root;
  setRoot(description_, root, next.q);
  Scratch::Transition t(*this, previous, next, key);
  if (!t.maintainAll()) return false;
  if (t.broken >= 0) freeLimbFree(t.broken, next.q);
  if (t.makeOne()) return true;
  const bool ok = t.freeLimbsFree(next);
  if (ok && validState(next) && t.motionFeasible(next)) return true;
  const std::string plainWhy = ok ? diagnostics_.reason : std::string("no collision-free free-limb configuration");
  if (t.broken < 0 && parameters_.repositionAtNewRoot && t.reposition()) return true;
  diagnostics_.reason = plainWhy;
  fail(key, t.broken,
       (t.broken >= 0 ? "contact of " + names(description_, {t.broken}) + " broken (" + t.brokenWhy + "), "
                      : std::string()) +
           plainWhy + (t.why.empty() ? std::string() : " (last contact attempt " + t.why + ")"));
  return false;
}

bool ContactSequencePlanner::intermediateContactState(const State& previous, State& next, int key,
                                                      const RootConfiguration* target) {
  Scratch::Transition t(*this, previous, next, key);
  // A contact for a free limb, longest free first.
  if (t.contactForFreeLimb()) return true;
  // Else reposition the oldest contact (the next oldest when it cannot), or only break it.
  for (int k : previous.contactLimbs)
    if (t.repositionOrBreak(k, target)) return true;
  fail(key, previous.contactLimbs.empty() ? -1 : previous.contactLimbs.front(),
       "no intermediate contact state (" + diagnostics_.reason + ")");
  return false;
}

SequenceResult ContactSequencePlanner::interpolate(const State& initial, const std::vector<RootConfiguration>& keys) {
  SequenceResult result;
  result.states.push_back(initial);
  result.keys = keys;
  for (std::size_t i = 1; i < keys.size(); ++i) {
    const int key = static_cast<int>(i);
    if (parameters_.onKey)
      parameters_.onKey(key, static_cast<int>(keys.size()), static_cast<int>(result.states.size()));
    for (int tries = 0;; ++tries) {
      if (timeUp()) {
        fail(key, -1, "time limit reached");
        result.status = SequenceStatus::TimeLimit;
        result.diagnostics = diagnostics_;
        result.diagnostics.outcomes = outcomes();
        return result;
      }
      State next;
      if (genFullBody(result.states.back(), keys[i], next, key)) {
        result.states.push_back(std::move(next));
        break;
      }
      State intermediate;
      if (tries >= parameters_.maxTries ||
          !intermediateContactState(result.states.back(), intermediate, key, &keys[i])) {
        if (repairFailedKey(result, i)) break;  // key_repair.cpp
        result.status = SequenceStatus::Failed;
        result.diagnostics = diagnostics_;
        result.diagnostics.outcomes = outcomes();
        return result;
      }
      result.states.push_back(std::move(intermediate));
      ++diagnostics_.intermediateStates;
    }
  }
  diagnostics_.keyConfiguration = diagnostics_.limb = -1;
  diagnostics_.reason.clear();
  result.status = SequenceStatus::Success;
  result.diagnostics = diagnostics_;
  result.diagnostics.outcomes = outcomes();
  return result;
}

bool ContactSequencePlanner::repairFailedKey(SequenceResult& result, std::size_t key) {
  // The last key is the problem's goal: a repaired (moved) goal would end the plan elsewhere.
  if (key + 1 == result.keys.size()) return false;
  const SequenceDiagnostics failure = diagnostics_;  // the failure reported if the repair fails
  const std::size_t before = result.states.size();
  const auto repaired = repairKey(*this, parameters_.repair, parameters_.maxTries, result.states, result.keys, key,
                                  diagnostics_.keyRepair);
  if (!repaired) {
    diagnostics_.keyConfiguration = failure.keyConfiguration;
    diagnostics_.limb = failure.limb;
    diagnostics_.reason = failure.reason;
    return false;
  }
  diagnostics_.intermediateStates += static_cast<int>(result.states.size() - before) - 1;
  result.keys[key] = *repaired;
  result.repairedKeys.push_back(static_cast<int>(key));
  return true;
}

SequenceResult ContactSequencePlanner::plan(const std::vector<RootConfiguration>& keys, const VecX* start) {
  s_->clock.restart();
  s_->generated.clear();
  if (keys.empty()) throw InputError("", "keys", "expected at least one key root configuration");
  if (start && start->size() != description_.model.nq())
    throw InputError("", "start", "expected a configuration of size " + std::to_string(description_.model.nq()));
  State initial;
  if (!initialState(keys.front(), start, initial)) {
    SequenceResult r;
    r.status = SequenceStatus::InvalidStart;
    r.diagnostics = diagnostics_;
    r.diagnostics.outcomes = outcomes();
    return r;
  }
  return interpolate(initial, keys);
}

}  // namespace acyclic
