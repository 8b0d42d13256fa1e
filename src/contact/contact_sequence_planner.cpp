#include "acyclic/contact/contact_sequence_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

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
  explicit Scratch(const RobotDescription& d, int generators) : data(d.model), cdata(d.collision), cs(generators) {}
  RobotData data;
  RobotCollisionData cdata;
  SceneQueryData sq;
  ContactSet cs;
  StaticEquilibrium eq;
  EquilibriumResult eqr;
  std::vector<LimbChain> chains;
  std::vector<std::vector<int>> limbGeoms;      // per limb: geometries of the bodies below its root joint
  std::vector<int> geomLimb;                    // per geometry: its limb, -1 for the trunk
  std::vector<LimbVector> reference;            // per limb: reference posture's limb joints
  std::vector<std::vector<int>> freeOrder;      // per limb: samples closest to the reference first
  std::vector<int> body;                        // geometries tested against the scene by validState
  std::vector<std::vector<int>> effectorGeoms;  // per limb: geometries of the effector frame's link
  std::vector<int> one;
  RobotSceneRequest ereq;
  std::vector<char> planned;  // per limb
  RobotSceneRequest rreq;
  RobotSceneResult rres;
  SelfCollisionRequest sreq;
  SelfCollisionResult sres;
  ContactResult cres;
  Stopwatch clock;
};

ContactSequencePlanner::ContactSequencePlanner(const RobotDescription& d, const Scene& scene,
                                               std::vector<const LimbSampleDatabase*> databases,
                                               const SequencePlannerParameters& p)
    : description_(d), scene_(scene), databases_(std::move(databases)), parameters_(p) {
  generator_ = std::make_unique<ContactGenerator>(d, scene, databases_, p.contacts);
  s_ = std::make_unique<Scratch>(d, p.contacts.generatorsPerContact);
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
  s_->geomLimb.assign(static_cast<std::size_t>(d.collision.ngeometries()), -1);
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
    s_->limbGeoms.push_back(d.collision.geometriesOfJoints(model.subtree(limb.rootJoint)));
    for (int g : s_->limbGeoms.back()) s_->geomLimb[static_cast<std::size_t>(g)] = static_cast<int>(k);
    s_->effectorGeoms.push_back(d.collision.geometriesOfFrame(limb.effectorFrame));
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
  ACYCLIC_DEBUG("P2: key configuration " << key << ", limb " << limb << ": " << diagnostics_.reason);
}

bool ContactSequencePlanner::timeUp() const {
  return std::isfinite(parameters_.timeLimit) && s_->clock.seconds() > parameters_.timeLimit;
}

bool ContactSequencePlanner::limbCollides(int limb, const VecX& q) {
  ScopedTimer t(diagnostics_.collisionSeconds);
  Scratch& s = *s_;
  const RobotModel& model = description_.model;
  forwardKinematics(model, s.data, q);
  s.cdata.update(model, description_.collision, s.data);
  const auto& geoms = s.limbGeoms[static_cast<std::size_t>(limb)];
  if (geoms.empty()) return false;
  s.sreq.geometries = &geoms;
  selfCollision(model, description_.collision, s.cdata, s.sreq, s.sres);
  if (s.sres.collision) return true;
  s.rreq.geometries = &geoms;
  return collideRobot(scene_, description_.collision, s.cdata, s.rreq, s.rres, s.sq);
}

bool ContactSequencePlanner::contactLimbCollides(const LimbContact& c, const VecX& q) {
  ScopedTimer t(diagnostics_.collisionSeconds);
  Scratch& s = *s_;
  const RobotModel& model = description_.model;
  const auto L = static_cast<std::size_t>(c.limb);
  forwardKinematics(model, s.data, q);
  s.cdata.update(model, description_.collision, s.data);
  s.sreq.geometries = &s.limbGeoms[L];
  selfCollision(model, description_.collision, s.cdata, s.sreq, s.sres);
  if (s.sres.collision) return true;
  const auto& eg = s.effectorGeoms[L];
  s.one.clear();
  for (int g : s.limbGeoms[L])
    if (std::find(eg.begin(), eg.end(), g) == eg.end()) s.one.push_back(g);
  s.rreq.geometries = &s.one;
  if (!s.one.empty() && collideRobot(scene_, description_.collision, s.cdata, s.rreq, s.rres, s.sq)) return true;
  s.ereq.collision.filter.mask.assign(scene_.size(), true);
  if (c.obstacle >= 0) s.ereq.collision.filter.mask[static_cast<std::size_t>(c.obstacle)] = false;
  s.ereq.geometries = &eg;
  return !eg.empty() && collideRobot(scene_, description_.collision, s.cdata, s.ereq, s.rres, s.sq);
}

ContactStatus ContactSequencePlanner::generateContact(const ContactRequest& request, ContactResult& result) {
  // The generator applies the planner's collision rule itself (contact_generator.hpp, test 3).
  ScopedTimer t(diagnostics_.generateSeconds);
  generator_->generate(request, result);
  return result.status;
}

ContactStatus ContactSequencePlanner::maintainContact(const LimbContact& c, VecX& q) {
  Scratch& s = *s_;
  const RobotModel& model = description_.model;
  const auto L = static_cast<std::size_t>(c.limb);
  LimbChain& chain = s.chains[L];
  ContactStatus status = ContactStatus::Kinematic;
  {
    ScopedTimer t(diagnostics_.maintainSeconds);
    forwardKinematics(model, s.data, q);
    chain.setBase(s.data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
    LimbVector ql;
    chain.get(q, ql);
    IkTarget target;
    target.position = c.position();
    if (c.type == ContactType::Surface) {
      target.kind = IkTarget::Kind::Pose;
      target.rotation = c.X_WC.linear();
    }
    IkResult ik;
    if (solveIk(chain, target, parameters_.contacts.ik, ql, ik) && chain.withinLimits(ql)) {
      chain.set(ql, q);
      status = ContactStatus::Success;
    }
  }
  if (status == ContactStatus::Success && contactLimbCollides(c, q)) status = ContactStatus::Collision;
  diagnostics_.maintainOutcomes.record(status);
  return status;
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
  {
    ScopedTimer t(diagnostics_.collisionSeconds);
    forwardKinematics(model, s.data, state.q);
    s.cdata.update(model, description_.collision, s.data);
    // Every geometry in place, except the effector link's geometries of a contact limb, which
    // are tested against every obstacle but the supporting one (the rule of the contact
    // generator and of verifyPlan).
    s.body.clear();
    for (std::size_t g = 0; g < s.geomLimb.size(); ++g) {
      const int k = s.geomLimb[g];
      const auto& eg = k >= 0 ? s.effectorGeoms[static_cast<std::size_t>(k)] : s.one;
      if (k < 0 || !state.inContact(k) || std::find(eg.begin(), eg.end(), static_cast<int>(g)) == eg.end())
        s.body.push_back(static_cast<int>(g));
    }
    s.one.clear();
    for (const LimbContact& c : state.contacts) {
      s.ereq.collision.filter.mask.assign(scene_.size(), true);
      if (c.obstacle >= 0) s.ereq.collision.filter.mask[static_cast<std::size_t>(c.obstacle)] = false;
      s.ereq.geometries = &s.effectorGeoms[static_cast<std::size_t>(c.limb)];
      if (!s.ereq.geometries->empty() && collideRobot(scene_, description_.collision, s.cdata, s.ereq, s.rres, s.sq)) {
        diagnostics_.reason = "collision of " + model.frame(s.rres.frame).name + " with the scene";
        return false;
      }
    }
    s.rreq.geometries = &s.body;
    if (!s.body.empty() && collideRobot(scene_, description_.collision, s.cdata, s.rreq, s.rres, s.sq)) {
      diagnostics_.reason = "collision of " + model.frame(s.rres.frame).name + " with the scene";
      return false;
    }
    s.sreq.geometries = nullptr;
    selfCollision(model, description_.collision, s.cdata, s.sreq, s.sres);
    if (s.sres.collision) {
      diagnostics_.reason = "self-collision " + description_.collision.geometry(s.sres.first).name + " / " +
                            description_.collision.geometry(s.sres.second).name;
      return false;
    }
  }
  ScopedTimer t(diagnostics_.equilibriumSeconds);
  state.com = centerOfMass(model, s.data);
  if (state.contacts.empty()) {
    diagnostics_.reason = "no contact";
    return false;
  }
  s.cs.clear();
  for (const LimbContact& c : state.contacts) addToContactSet(c, s.cs);
  s.eq.setContacts(s.cs);
  EquilibriumRequest er;
  er.com = state.com;
  er.mass = model.totalMass();
  er.backend = parameters_.contacts.backend;
  s.eq.solve(er, s.eqr);
  state.b0 = s.eqr.b0;
  state.robustness = s.eqr.robustness;
  if (!robustEnough(s.eqr, parameters_.contacts.robustnessThreshold)) {
    diagnostics_.reason = "not in robust static equilibrium";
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
  // Stance: the planned limbs whose contact frame already lies on a usable surface.
  std::vector<LimbContact> stance;
  NearestPointRequest nreq;
  nreq.filter.contactOnly = true;
  nreq.maxDistance = 2e-3;
  NearestPointResult nres;
  for (int k : parameters_.limbs) {
    const auto L = static_cast<std::size_t>(k);
    const Limb& limb = description_.limbs[L];
    LimbChain& chain = s.chains[L];
    chain.setBase(s.data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
    LimbVector ql;
    chain.get(state.q, ql);
    chain.update(ql);
    const Iso3 X_WC = chain.X_WC();
    nreq.normalDirection = X_WC.linear().col(2);
    nreq.maxNormalAngle = limb.contactType == ContactType::Surface ? parameters_.contacts.supportAngle : 3.2;
    if (!nearestSurfacePoint(scene_, X_WC.translation(), nreq, nres, s.sq)) continue;
    LimbContact c;
    c.limb = k;
    c.type = limb.contactType;
    c.halfSize = 0.5 * limb.soleSize;
    c.X_WC = Iso3::Identity();
    c.X_WC.linear() = alignContactRotation(X_WC.linear(), nres.normal);
    c.X_WC.translation() = nres.point;
    const auto& f = scene_.obstacle(static_cast<std::size_t>(nres.obstacle)).friction();
    c.mu = f ? *f : parameters_.contacts.defaultFriction;
    c.obstacle = nres.obstacle;
    c.triangle = nres.triangle;
    bool supported = true;
    if (c.type == ContactType::Surface) {
      NearestPointRequest creq = nreq;
      creq.maxDistance = parameters_.contacts.supportTolerance;
      creq.normalDirection = c.normal();
      creq.maxNormalAngle = parameters_.contacts.supportAngle;
      for (int corner = 0; corner < 4 && supported; ++corner) {
        const Vec3 p = c.X_WC * Vec3((corner & 1 ? 1 : -1) * c.halfSize.x(), (corner & 2 ? 1 : -1) * c.halfSize.y(), 0);
        NearestPointResult cres;
        supported = nearestSurfacePoint(scene_, p, creq, cres, s.sq);
      }
    }
    if (supported) stance.push_back(c);
  }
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
    fail(0, -1, "initial state: " + diagnostics_.reason + " (" + std::to_string(state.contacts.size()) + " contacts)");
    return false;
  }
  return true;
}

bool ContactSequencePlanner::genFullBody(const State& previous, const RootConfiguration& root, State& next, int key) {
  Scratch& s = *s_;
  next = previous;
  next.broke = next.made = -1;
  next.root = root;
  setRoot(description_, root, next.q);
  // MaintainContact, oldest contact first; at most one contact may break.
  int broken = -1;
  std::string brokenWhy;
  for (int k : previous.contactLimbs) {
    const LimbContact c = *next.contact(k);
    const ContactStatus status = maintainContact(c, next.q);
    if (status == ContactStatus::Success) continue;
    if (broken >= 0) {
      fail(key, k,
           "contacts of " + names(description_, {broken, k}) + " cannot both be maintained (" + brokenWhy + ", " +
               toString(status) + ")");
      return false;
    }
    broken = k;
    brokenWhy = toString(status);
    next.breakContact(k);
    next.broke = k;
  }
  if (broken >= 0) freeLimbFree(broken, next.q);
  // GenerateContact for the free limbs, longest free first, until one contact is made.
  std::string why;
  for (int k : std::deque<int>(next.freeLimbs)) {
    ContactRequest req;
    req.configuration = &next.q;
    req.limb = k;
    req.contacts = &next.contacts;
    req.hasPreviousRoot = true;
    req.previousRoot = previous.root.position;
    generateContact(req, s.cres);
    if (s.cres.status != ContactStatus::Success) {
      why = description_.limbs[static_cast<std::size_t>(k)].name + ": " + toString(s.cres.status);
      continue;
    }
    State candidate = next;
    candidate.q = s.cres.configuration;
    candidate.makeContact(s.cres.contact);
    candidate.made = k;
    if (k == broken) {
      // The broken limb found (nearly) the contact it had: typically MaintainContact's IK, warm
      // started from the previous posture, missed a placement that the generator reaches from
      // a sample. Keep the old contact exactly from the new posture (the contact is then
      // maintained, nothing broken or made), or drop a candidate too close to count as a move.
      const LimbContact& old = *previous.contact(k);
      const LimbContact& c = s.cres.contact;
      if ((c.position() - old.position()).norm() <= parameters_.minReposition &&
          c.normal().dot(old.normal()) >= std::cos(parameters_.contacts.supportAngle)) {
        candidate.breakContact(k);
        if (maintainContact(old, candidate.q) != ContactStatus::Success) continue;
        candidate.makeContact(old);
        candidate.contactLimbs = previous.contactLimbs;  // the queue as if it had been maintained
        candidate.freeLimbs = previous.freeLimbs;
        candidate.broke = candidate.made = -1;
      }
    }
    bool ok = true;
    for (int f : std::deque<int>(candidate.freeLimbs)) ok = ok && freeLimbFree(f, candidate.q);
    if (ok && validState(candidate)) {
      next = std::move(candidate);
      return true;
    }
    why = description_.limbs[static_cast<std::size_t>(k)].name + ": " + diagnostics_.reason;
  }
  bool ok = true;
  for (int f : std::deque<int>(next.freeLimbs)) ok = ok && freeLimbFree(f, next.q);
  if (ok && validState(next)) return true;
  const std::string plainWhy = ok ? diagnostics_.reason : std::string("no collision-free free-limb configuration");
  if (broken < 0 && parameters_.repositionAtNewRoot) {
    // Every contact maintained but the state is not valid (typically the COM has left the
    // support): the oldest contact that can be is repositioned at the new root instead (one
    // contact broken and made by the same limb, the rule of the transition).
    for (int k : std::deque<int>(next.contactLimbs)) {
      const LimbContact old = *next.contact(k);
      State base = next;
      base.breakContact(k);
      ContactRequest req;
      req.configuration = &base.q;
      req.limb = k;
      req.contacts = &base.contacts;
      req.hasPreviousRoot = true;
      req.previousRoot = previous.root.position;
      generateContact(req, s.cres);
      if (s.cres.status != ContactStatus::Success) continue;
      const LimbContact& c = s.cres.contact;
      if ((c.position() - old.position()).norm() <= parameters_.minReposition &&
          c.normal().dot(old.normal()) >= std::cos(parameters_.contacts.supportAngle))
        continue;
      State candidate = base;
      candidate.q = s.cres.configuration;
      candidate.makeContact(c);
      candidate.broke = candidate.made = k;
      bool fine = true;
      for (int f : std::deque<int>(candidate.freeLimbs)) fine = fine && freeLimbFree(f, candidate.q);
      if (fine && validState(candidate)) {
        next = std::move(candidate);
        return true;
      }
    }
  }
  diagnostics_.reason = plainWhy;
  fail(key, broken,
       (broken >= 0 ? "contact of " + names(description_, {broken}) + " broken (" + brokenWhy + "), " : std::string()) +
           plainWhy + (why.empty() ? std::string() : " (last contact attempt " + why + ")"));
  return false;
}

bool ContactSequencePlanner::intermediateContactState(const State& previous, State& next, int key,
                                                      const RootConfiguration* target) {
  Scratch& s = *s_;
  auto finish = [&](State& candidate) {
    bool ok = true;
    for (int f : std::deque<int>(candidate.freeLimbs)) ok = ok && freeLimbFree(f, candidate.q);
    return ok && validState(candidate);
  };
  // A contact for a free limb, longest free first.
  for (int k : previous.freeLimbs) {
    ContactRequest req;
    req.configuration = &previous.q;
    req.limb = k;
    req.contacts = &previous.contacts;
    generateContact(req, s.cres);
    if (s.cres.status != ContactStatus::Success) continue;
    State candidate = previous;
    candidate.broke = -1;
    candidate.made = k;
    candidate.q = s.cres.configuration;
    candidate.makeContact(s.cres.contact);
    if (finish(candidate)) {
      next = std::move(candidate);
      return true;
    }
  }
  // Else reposition the oldest contact (the next oldest when it cannot), or only break it.
  for (int k : previous.contactLimbs) {
    const LimbContact old = *previous.contact(k);
    State base = previous;
    base.breakContact(k);
    base.broke = k;
    base.made = -1;
    ContactRequest req;
    req.limb = k;
    req.contacts = &base.contacts;
    if (target && parameters_.repositionTowardTarget) {
      // Where the limb will need its contact: generated with the root at the target, then kept
      // at the current root.
      VecX ahead = base.q;
      setRoot(description_, *target, ahead);
      req.configuration = &ahead;
      req.hasPreviousRoot = true;
      req.previousRoot = previous.root.position;
      generateContact(req, s.cres);
      if (s.cres.status == ContactStatus::Success) {
        const LimbContact c = s.cres.contact;
        const bool moved = (c.position() - old.position()).norm() > parameters_.minReposition ||
                           c.normal().dot(old.normal()) < std::cos(parameters_.contacts.supportAngle);
        State candidate = base;
        if (moved && maintainContact(c, candidate.q) == ContactStatus::Success) {
          candidate.makeContact(c);
          candidate.made = k;
          if (finish(candidate)) {
            next = std::move(candidate);
            return true;
          }
        }
      }
      req.hasPreviousRoot = false;
    }
    req.configuration = &base.q;
    generateContact(req, s.cres);
    if (s.cres.status == ContactStatus::Success) {
      const LimbContact& c = s.cres.contact;
      const bool moved = (c.position() - old.position()).norm() > parameters_.minReposition ||
                         c.normal().dot(old.normal()) < std::cos(parameters_.contacts.supportAngle);
      if (moved) {
        State candidate = base;
        candidate.q = s.cres.configuration;
        candidate.makeContact(c);
        candidate.made = k;
        if (finish(candidate)) {
          next = std::move(candidate);
          return true;
        }
      }
    }
    State candidate = base;
    if (finish(candidate)) {
      next = std::move(candidate);
      return true;
    }
  }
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
