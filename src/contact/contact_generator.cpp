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
}  // namespace

void ContactGenerator::generate(const ContactRequest& req, ContactResult& result) {
  const RobotModel& model = description_.model;
  if (!req.configuration || req.configuration->size() != model.nq())
    throw InputError("", "configuration", "expected a configuration of size " + std::to_string(model.nq()));
  if (req.limb < 0 || req.limb >= static_cast<int>(description_.limbs.size()))
    throw InputError("", "limb", "no limb " + std::to_string(req.limb));
  const auto L = static_cast<std::size_t>(req.limb);
  const LimbSampleDatabase* db = databases_[L];
  if (!db) throw InputError("", "limb", "limb '" + description_.limbs[L].name + "' has no sample database");
  Scratch& s = *s_;
  const Limb& limb = description_.limbs[L];
  LimbChain& chain = s.chains[L];
  result.status = ContactStatus::NoCandidates;
  result.sample = -1;
  result.candidates = result.tried = 0;
  result.rejected = ContactOutcomeCounts();
  result.ik = IkResult();
  result.why = Rejection();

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
  auto better = [](const Scratch::Ranked& a, const Scratch::Ranked& b) {
    return a.score < b.score || (a.score == b.score && a.sample > b.sample);  // heap: best on top
  };
  auto scoreOf = [](double x) { return std::isnan(x) ? -std::numeric_limits<double>::infinity() : x; };
  int tries = 0;
  if (lazy) {
    // The score does not depend on the surface: rank every sample of the blocks near the
    // scene, and run the exact surface test only on those popped in order (the same sequence
    // as ranking the exact candidates).
    creq.blockLevels = parameters_.lazyBlockLevels;
    collectCandidateBlocks(*db, scene_, X_WL, creq, s.cand, s.cq);
    s.heap.clear();
    const HeuristicContext none;
    for (std::size_t b = 0; b < s.cq.blocks.size(); ++b) {
      for (int i = s.cq.blocks[b].first; i < s.cq.blocks[b].last; ++i)
        s.heap.push_back({scoreOf(h.score(*db, i, none)), i, static_cast<int>(b)});
    }
    std::make_heap(s.heap.begin(), s.heap.end(), better);
    tries = std::max(0, parameters_.maxCandidates);
  } else {
    findCandidates(*db, scene_, X_WL, creq, s.cand, s.cq);
    result.candidates = static_cast<int>(s.cand.candidates.size());
    if (s.cand.candidates.empty()) {
      counts_.record(result.status);
      return;
    }
    const Mat3 R_LW = X_WL.linear().transpose();
    HeuristicContext ctx;
    if (req.hasPreviousRoot) {
      const Vec3 d = rootPlacement(model, s.q).translation() - req.previousRoot;
      if (d.norm() > 1e-12) ctx.motion = R_LW * d.normalized();
    }
    s.heap.clear();
    for (std::size_t c = 0; c < s.cand.candidates.size(); ++c) {
      const CandidateRef& cand = s.cand.candidates[c];
      const CandidateQueryData::Triangle& T = s.cq.triangles[static_cast<std::size_t>(cand.triangle)];
      ctx.normal = R_LW * T.nW;
      const auto& f = scene_.obstacle(static_cast<std::size_t>(T.obstacle)).friction();
      ctx.mu = f ? *f : parameters_.defaultFriction;
      s.heap.push_back({scoreOf(h.score(*db, cand.sample, ctx)), cand.sample, static_cast<int>(c)});
    }
    // Only the first maxCandidates are ever tried: a partial sort orders just those (best
    // score first, ties to the lower sample index).
    tries = std::min<int>(std::max(0, parameters_.maxCandidates), static_cast<int>(s.heap.size()));
    std::partial_sort(s.heap.begin(), s.heap.begin() + tries, s.heap.end(),
                      [&](const Scratch::Ranked& a, const Scratch::Ranked& b) { return better(b, a); });
  }

  ContactStatus furthest = ContactStatus::NoCandidates;
  LimbContact contact;
  contact.limb = req.limb;
  contact.type = limb.contactType;
  contact.halfSize = 0.5 * limb.soleSize;
  Candidate lazyCandidate;
  std::size_t next = 0;
  while (result.tried < tries) {
    const Candidate* pc = nullptr;
    if (lazy) {
      while (!s.heap.empty() && !pc) {
        std::pop_heap(s.heap.begin(), s.heap.end(), better);
        const Scratch::Ranked top = s.heap.back();
        s.heap.pop_back();
        if (evaluateCandidate(*db, scene_, X_WL, creq.epsilon, s.cq, top.block, top.sample, lazyCandidate)) {
          pc = &lazyCandidate;
          ++result.candidates;
        }
      }
      if (!pc) break;
    } else {
      resolveCandidate(*db, X_WL, s.cq, s.cand.candidates[static_cast<std::size_t>(s.heap[next++].block)],
                       lazyCandidate);
      pc = &lazyCandidate;
    }
    const Candidate& cand = *pc;
    ++result.tried;
    db->joints(cand.sample, s.ql);
    chain.update(s.ql);
    IkTarget target;
    target.position = cand.point;
    if (limb.contactType == ContactType::Surface) {
      target.kind = IkTarget::Kind::Pose;
      target.rotation = alignContactRotation(chain.X_WC().linear(), cand.normal);
    }
    Rejection why;
    why.status = ContactStatus::Kinematic;
    const double alignment =
        limb.contactType == ContactType::Surface ? chain.X_WC().linear().col(2).dot(cand.normal) : 1.0;
    const bool aligned = alignment >= std::cos(parameters_.maxNormalDeviation);
    bool ok = false;
    if (!aligned) {
      why.normalDeviation = std::acos(std::clamp(alignment, -1.0, 1.0));
    } else if (!(solveIk(chain, target, parameters_.ik, s.ql, result.ik) && chain.withinLimits(s.ql))) {
      kinematicRejection(chain, limb, s.ql, result.ik, why);
    } else {
      ok = true;
    }
    if (ok) {
      chain.set(s.ql, s.q);
      chain.update(s.ql);
      // The contact frame: on the surface point, z = the surface normal (the IK reached both
      // within tolerance; the exact values are what the equilibrium and the plan use).
      const Mat3 R = alignContactRotation(chain.X_WC().linear(), cand.normal);
      contact.X_WC = Iso3::Identity();
      contact.X_WC.linear() = R;
      contact.X_WC.translation() = cand.point;
      const auto& f = scene_.obstacle(static_cast<std::size_t>(cand.obstacle)).friction();
      contact.mu = f ? *f : parameters_.defaultFriction;
      contact.obstacle = cand.obstacle;
      contact.triangle = cand.triangle;
      if (accept(req.limb, contact, true, true, req.contacts, why, result)) {
        result.status = ContactStatus::Success;
        result.configuration = s.q;
        result.contact = contact;
        result.sample = cand.sample;
        result.why = Rejection();
        counts_.record(result.status);
        return;
      }
    }
    result.rejected.record(why.status);
    if (stageRank(why.status) >= stageRank(furthest)) {
      furthest = why.status;
      result.why = why;
    }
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
