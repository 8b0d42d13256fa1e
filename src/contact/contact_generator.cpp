#include "acyclic/contact/contact_generator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "acyclic/core/error.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_collision.hpp"

namespace acyclic {

void ContactOutcomeCounts::record(ContactStatus s, long n) {
  switch (s) {
    case ContactStatus::Success:
      success += n;
      break;
    case ContactStatus::NoCandidates:
      noCandidates += n;
      break;
    case ContactStatus::Kinematic:
      kinematic += n;
      break;
    case ContactStatus::Unsupported:
      unsupported += n;
      break;
    case ContactStatus::Collision:
      collision += n;
      break;
    case ContactStatus::Equilibrium:
      equilibrium += n;
      break;
  }
}

ContactOutcomeCounts& ContactOutcomeCounts::operator+=(const ContactOutcomeCounts& o) {
  success += o.success;
  noCandidates += o.noCandidates;
  kinematic += o.kinematic;
  unsupported += o.unsupported;
  collision += o.collision;
  equilibrium += o.equilibrium;
  return *this;
}

struct ContactGenerator::Scratch {
  Scratch(const RobotDescription& d, const Scene& scene, const AcceptanceParameters& ap)
      : data(d.model), acceptance(d, scene, ap), q(d.model.nq()) {}
  RobotData data;
  ContactAcceptance acceptance;  // the one acceptance rule (contact_acceptance.hpp)
  std::vector<LimbChain> chains;
  CandidateResult cand;
  CandidateQueryData cq;
  struct Ranked {
    double score;
    int sample;
    int block;  // lazy: the block of the sample; eager: the index of the candidate
  };
  std::vector<Ranked> heap;
  std::vector<LimbContact> contacts;  // the other limbs' contacts and the new one
  EquilibriumResult eqr;
  VecX q;
  LimbVector ql;

  struct Better {  // heap: best on top
    bool operator()(const Ranked& a, const Ranked& b) const {
      return a.score < b.score || (a.score == b.score && a.sample > b.sample);
    }
  };
  static double scoreOf(double x) { return std::isnan(x) ? -std::numeric_limits<double>::infinity() : x; }

  // The steps of generate (the paper's GenerateContact), on this scratch.
  void rankBlockSamples(const LimbSampleDatabase& db, const Heuristic& h);
  int rankCandidates(const LimbSampleDatabase& db, const Heuristic& h, const Scene& scene, const RobotModel& model,
                     const ContactRequest& req, const Iso3& X_WL, const ContactGeneratorParameters& parameters);
  const Candidate* nextLazyCandidate(const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL, double epsilon,
                                     Candidate& out, ContactResult& result);
  const Candidate* nextCandidate(bool lazy, const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL,
                                 double epsilon, std::size_t& next, Candidate& out, ContactResult& result);
  bool reachCandidate(const LimbSampleDatabase& db, LimbChain& chain, const Limb& limb, const Candidate& candidate,
                      const ContactGeneratorParameters& parameters, IkResult& ik, Rejection& why);
  void placeContact(LimbChain& chain, const Candidate& candidate, const Scene& scene, double defaultFriction,
                    LimbContact& contact);
};

AcceptanceParameters acceptanceParameters(const ContactGeneratorParameters& p) {
  AcceptanceParameters a;
  a.supportTolerance = p.supportTolerance;
  a.supportAngle = p.supportAngle;
  a.robustnessThreshold = p.robustnessThreshold;
  a.generatorsPerContact = p.generatorsPerContact;
  a.backend = p.backend;
  a.hulls = p.hulls;
  return a;
}

ContactGenerator::ContactGenerator(const RobotDescription& d, const Scene& scene,
                                   std::vector<const LimbSampleDatabase*> databases,
                                   const ContactGeneratorParameters& p)
    : description_(d), scene_(scene), databases_(std::move(databases)), parameters_(p) {
  if (databases_.size() != d.limbs.size())
    throw InputError("", "databases",
                     "expected one sample database per limb (" + std::to_string(d.limbs.size()) + "), got " +
                         std::to_string(databases_.size()));
  s_ = std::make_unique<Scratch>(d, scene, acceptanceParameters(p));
  const RobotModel& model = d.model;
  for (std::size_t k = 0; k < d.limbs.size(); ++k) {
    const Limb& limb = d.limbs[k];
    s_->chains.emplace_back(model, limb);
    LimbVector ref;
    s_->chains.back().get(d.defaultConfiguration(), ref);
    heuristics_.push_back(makeHeuristic(limb.heuristic, ref, d.file, "limbs[" + std::to_string(k) + "].heuristic"));
  }
  s_->contacts.reserve(d.limbs.size() + 1);
}

ContactGenerator::~ContactGenerator() = default;

void ContactGenerator::setHeuristic(int limb, std::unique_ptr<Heuristic> h) {
  heuristics_.at(static_cast<std::size_t>(limb)) = std::move(h);
}

bool ContactGenerator::accept(int limbIndex, const LimbContact& contact, bool checkSupport, bool checkEquilibrium,
                              const std::vector<LimbContact>* others, Rejection& why, ContactResult& result) {
  Scratch& s = *s_;
  ContactAcceptance& acc = s.acceptance;
  if (checkSupport && !acc.supported(contact, why)) return false;
  acc.setConfiguration(s.q);
  s.contacts.clear();
  if (others) {
    for (const LimbContact& c : *others)
      if (c.limb != limbIndex) s.contacts.push_back(c);
  }
  s.contacts.push_back(contact);
  // The equilibrium LP (a few microseconds) before the collision tests (tens of microseconds
  // on meshes): a candidate is accepted when both hold, so the order changes only which test a
  // rejected candidate is counted under.
  if (checkEquilibrium) {
    if (!acc.inEquilibrium(s.contacts, why, s.eqr)) return false;
    result.b0 = s.eqr.b0;
    result.robustness = s.eqr.robustness;
  }
  // Only the limb moved: its geometries against the robot and the scene (the others' were
  // accepted with their own contacts).
  return acc.collisionFree(&acc.limbGeometries(limbIndex), s.contacts, why);
}

namespace {
// The kinematic failure's detail: the residual and a limb joint left at its limit.
void kinematicRejection(const LimbChain& chain, const Limb& limb, const LimbVector& ql, const IkResult& ik,
                        Rejection& why) {
  why.status = ContactStatus::Kinematic;
  why.positionError = ik.positionError;
  why.angleError = ik.angleError;
  const int j = chain.jointAtLimit(ql);
  why.limitJoint = j >= 0 ? limb.joints[static_cast<std::size_t>(j)] : -1;
}

int stageRank(ContactStatus s) {
  switch (s) {
    case ContactStatus::NoCandidates:
      return 0;
    case ContactStatus::Kinematic:
      return 1;
    case ContactStatus::Unsupported:
      return 2;
    case ContactStatus::Equilibrium:
      return 3;
    case ContactStatus::Collision:
      return 4;
    case ContactStatus::Success:
      return 5;
  }
  return 0;
}

// The request's limb database, after the request is checked.
const LimbSampleDatabase& requestedDatabase(const RobotDescription& d,
                                            const std::vector<const LimbSampleDatabase*>& databases,
                                            const ContactRequest& req) {
  const RobotModel& model = d.model;
  if (!req.configuration || req.configuration->size() != model.nq())
    throw InputError("", "configuration", "expected a configuration of size " + std::to_string(model.nq()));
  if (req.limb < 0 || req.limb >= static_cast<int>(d.limbs.size()))
    throw InputError("", "limb", "no limb " + std::to_string(req.limb));
  const auto L = static_cast<std::size_t>(req.limb);
  const LimbSampleDatabase* db = databases[L];
  if (!db) throw InputError("", "limb", "limb '" + d.limbs[L].name + "' has no sample database");
  return *db;
}

// The contact a limb makes, before it is placed.
LimbContact unplacedContact(int limbIndex, const Limb& limb) {
  LimbContact contact;
  contact.limb = limbIndex;
  contact.type = limb.contactType;
  contact.halfSize = 0.5 * limb.soleSize;
  return contact;
}

// A rejected candidate counted; its rejection kept when it went at least as far as any before.
void recordRejection(const Rejection& why, ContactStatus& furthest, ContactResult& result) {
  result.rejected.record(why.status);
  if (stageRank(why.status) >= stageRank(furthest)) {
    furthest = why.status;
    result.why = why;
  }
}

void recordSuccess(const VecX& q, const LimbContact& contact, int sample, ContactResult& result) {
  result.status = ContactStatus::Success;
  result.configuration = q;
  result.contact = contact;
  result.sample = sample;
  result.why = Rejection();
}

void resetResult(ContactResult& result) {
  result.status = ContactStatus::NoCandidates;
  result.sample = -1;
  result.candidates = result.tried = result.refused = 0;
  result.rejected = ContactOutcomeCounts();
  result.ik = IkResult();
  result.why = Rejection();
}
}  // namespace

// Lazy ranking. The score does not depend on the surface: rank every sample of the blocks near
// the scene, and run the exact surface test only on those popped in order (the same sequence
// as ranking the exact candidates).
void ContactGenerator::Scratch::rankBlockSamples(const LimbSampleDatabase& db, const Heuristic& h) {
  heap.clear();
  const HeuristicContext none;
  for (std::size_t b = 0; b < cq.blocks.size(); ++b) {
    for (int i = cq.blocks[b].first; i < cq.blocks[b].last; ++i)
      heap.push_back({scoreOf(h.score(db, i, none)), i, static_cast<int>(b)});
  }
  std::make_heap(heap.begin(), heap.end(), Better());
}

// Eager ranking: each exact candidate scored in its context (the root's motion, the surface
// normal and friction, in L). @return the number of candidates to try.
int ContactGenerator::Scratch::rankCandidates(const LimbSampleDatabase& db, const Heuristic& h, const Scene& scene,
                                              const RobotModel& model, const ContactRequest& req, const Iso3& X_WL,
                                              const ContactGeneratorParameters& parameters) {
  const Mat3 R_LW = X_WL.linear().transpose();
  HeuristicContext ctx;
  if (req.hasPreviousRoot) {
    const Vec3 d = rootPlacement(model, q).translation() - req.previousRoot;
    if (d.norm() > 1e-12) ctx.motion = R_LW * d.normalized();
  }
  heap.clear();
  for (std::size_t c = 0; c < cand.candidates.size(); ++c) {
    const CandidateRef& ref = cand.candidates[c];
    const CandidateQueryData::Triangle& T = cq.triangles[static_cast<std::size_t>(ref.triangle)];
    ctx.normal = R_LW * T.nW;
    ctx.mu = scene.obstacle(static_cast<std::size_t>(T.obstacle)).friction().value_or(parameters.defaultFriction);
    heap.push_back({scoreOf(h.score(db, ref.sample, ctx)), ref.sample, static_cast<int>(c)});
  }
  // Only the first maxCandidates are ever tried: a partial sort orders just those (best
  // score first, ties to the lower sample index).
  const int tries = std::min<int>(std::max(0, parameters.maxCandidates), static_cast<int>(heap.size()));
  std::partial_sort(heap.begin(), heap.begin() + tries, heap.end(),
                    [](const Ranked& a, const Ranked& b) { return Better()(b, a); });
  return tries;
}

// The best-ranked block sample left that passes the exact surface test (into `out`), or
// nullptr when none is left.
const Candidate* ContactGenerator::Scratch::nextLazyCandidate(const LimbSampleDatabase& db, const Scene& scene,
                                                              const Iso3& X_WL, double epsilon, Candidate& out,
                                                              ContactResult& result) {
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), Better());
    const Ranked top = heap.back();
    heap.pop_back();
    if (evaluateCandidate(db, scene, X_WL, epsilon, cq, top.block, top.sample, out)) {
      ++result.candidates;
      return &out;
    }
  }
  return nullptr;
}

// The next candidate to try (into `out`): the lazy ranking's next that passes the exact
// surface test (nullptr when none is left), or the eager ranking's next one.
const Candidate* ContactGenerator::Scratch::nextCandidate(bool lazy, const LimbSampleDatabase& db, const Scene& scene,
                                                          const Iso3& X_WL, double epsilon, std::size_t& next,
                                                          Candidate& out, ContactResult& result) {
  if (lazy) return nextLazyCandidate(db, scene, X_WL, epsilon, out, result);
  resolveCandidate(db, X_WL, cq, cand.candidates[static_cast<std::size_t>(heap[next++].block)], out);
  return &out;
}

// The limb on a candidate: the sample's joints, the contact normal within maxNormalDeviation of
// the surface normal, then the IK onto the point (and the normal: surface contacts) within the
// joint limits. false with the kinematic rejection in `why` (its status already Kinematic).
bool ContactGenerator::Scratch::reachCandidate(const LimbSampleDatabase& db, LimbChain& chain, const Limb& limb,
                                               const Candidate& candidate, const ContactGeneratorParameters& parameters,
                                               IkResult& ik, Rejection& why) {
  db.joints(candidate.sample, ql);
  chain.update(ql);
  IkTarget target;
  target.position = candidate.point;
  if (limb.contactType == ContactType::Surface) {
    target.kind = IkTarget::Kind::Pose;
    target.rotation = alignContactRotation(chain.X_WC().linear(), candidate.normal);
  }
  const double alignment =
      limb.contactType == ContactType::Surface ? chain.X_WC().linear().col(2).dot(candidate.normal) : 1.0;
  const bool aligned = alignment >= std::cos(parameters.maxNormalDeviation);
  if (!aligned) {
    why.normalDeviation = std::acos(std::clamp(alignment, -1.0, 1.0));
    return false;
  }
  if (!(solveIk(chain, target, parameters.ik, ql, ik) && chain.withinLimits(ql))) {
    kinematicRejection(chain, limb, ql, ik, why);
    return false;
  }
  return true;
}

// The reached posture into q, and the contact it makes.
void ContactGenerator::Scratch::placeContact(LimbChain& chain, const Candidate& candidate, const Scene& scene,
                                             double defaultFriction, LimbContact& contact) {
  chain.set(ql, q);
  chain.update(ql);
  // The contact frame: on the surface point, z = the surface normal (the IK reached both
  // within tolerance; the exact values are what the equilibrium and the plan use).
  const Mat3 R = alignContactRotation(chain.X_WC().linear(), candidate.normal);
  contact.X_WC = Iso3::Identity();
  contact.X_WC.linear() = R;
  contact.X_WC.translation() = candidate.point;
  contact.mu = scene.obstacle(static_cast<std::size_t>(candidate.obstacle)).friction().value_or(defaultFriction);
  contact.obstacle = candidate.obstacle;
  contact.triangle = candidate.triangle;
}

void ContactGenerator::generate(const ContactRequest& req, ContactResult& result) {
  const LimbSampleDatabase& db = requestedDatabase(description_, databases_, req);
  const RobotModel& model = description_.model;
  const auto L = static_cast<std::size_t>(req.limb);
  Scratch& s = *s_;
  const Limb& limb = description_.limbs[L];
  LimbChain& chain = s.chains[L];
  resetResult(result);

  s.q = *req.configuration;
  forwardKinematics(model, s.data, s.q);
  chain.setBase(s.data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
  const Iso3 X_WL = chain.X_WL();
  CandidateRequest creq;
  creq.epsilon = parameters_.epsilon;
  if (L < parameters_.surfaceFilters.size()) {
    creq.surface = parameters_.surfaceFilters[L];
  }
  const Heuristic& h = *heuristics_[L];
  const bool lazy = !h.usesContext();
  int tries = 0;
  if (lazy) {
    creq.blockLevels = parameters_.lazyBlockLevels;
    collectCandidateBlocks(db, scene_, X_WL, creq, s.cand, s.cq);
    s.rankBlockSamples(db, h);
    tries = std::max(0, parameters_.maxCandidates);
  } else {
    findCandidates(db, scene_, X_WL, creq, s.cand, s.cq);
    result.candidates = static_cast<int>(s.cand.candidates.size());
    if (s.cand.candidates.empty()) {
      counts_.record(result.status);
      return;
    }
    tries = s.rankCandidates(db, h, scene_, model, req, X_WL, parameters_);
  }

  // The candidates in order until one is accepted.
  ContactStatus furthest = ContactStatus::NoCandidates;
  LimbContact contact = unplacedContact(req.limb, limb);
  Candidate resolved;
  std::size_t next = 0;
  while (result.tried < tries) {
    const Candidate* pc = s.nextCandidate(lazy, db, scene_, X_WL, creq.epsilon, next, resolved, result);
    if (!pc) break;
    const Candidate& cand = *pc;
    ++result.tried;
    Rejection why;
    why.status = ContactStatus::Kinematic;
    if (s.reachCandidate(db, chain, limb, cand, parameters_, result.ik, why)) {
      s.placeContact(chain, cand, scene_, parameters_.defaultFriction, contact);
      if (accept(req.limb, contact, true, true, req.contacts, why, result)) {
        if (req.alsoAccept && !(*req.alsoAccept)(s.q, contact)) {
          ++result.refused;
          continue;
        }
        recordSuccess(s.q, contact, cand.sample, result);
        counts_.record(result.status);
        return;
      }
    }
    recordRejection(why, furthest, result);
  }
  result.status = result.candidates == 0 ? ContactStatus::NoCandidates : furthest;
  counts_.record(result.status);
}

void ContactGenerator::maintain(const MaintainRequest& req, ContactResult& result) {
  const RobotModel& model = description_.model;
  if (!req.configuration || req.configuration->size() != model.nq())
    throw InputError("", "configuration", "expected a configuration of size " + std::to_string(model.nq()));
  if (!req.contact || req.contact->limb < 0 || req.contact->limb >= static_cast<int>(description_.limbs.size()))
    throw InputError("", "contact", "expected the limb's existing contact");
  Scratch& s = *s_;
  const LimbContact& contact = *req.contact;
  const auto L = static_cast<std::size_t>(contact.limb);
  const Limb& limb = description_.limbs[L];
  LimbChain& chain = s.chains[L];
  result.status = ContactStatus::Kinematic;
  result.sample = -1;
  result.candidates = 1;
  result.tried = 1;
  result.rejected = ContactOutcomeCounts();
  s.q = *req.configuration;
  forwardKinematics(model, s.data, s.q);
  chain.setBase(s.data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
  chain.get(s.q, s.ql);
  IkTarget target;
  target.position = contact.position();
  if (limb.contactType == ContactType::Surface) {
    target.kind = IkTarget::Kind::Pose;
    target.rotation = contact.X_WC.linear();
  }
  Rejection why;
  why.status = ContactStatus::Kinematic;
  if (solveIk(chain, target, parameters_.ik, s.ql, result.ik) && chain.withinLimits(s.ql)) {
    chain.set(s.ql, s.q);
    if (accept(contact.limb, contact, false, req.checkEquilibrium, req.contacts, why, result)) {
      result.status = ContactStatus::Success;
      result.configuration = s.q;
      result.contact = contact;
      result.why = Rejection();
      counts_.record(result.status);
      return;
    }
  } else {
    kinematicRejection(chain, limb, s.ql, result.ik, why);
  }
  result.rejected.record(why.status);
  result.status = why.status;
  result.why = why;
  counts_.record(result.status);
}

}  // namespace acyclic
