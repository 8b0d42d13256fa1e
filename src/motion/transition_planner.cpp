// P3: the motion of one transition (docs/motion.md; transition_planner.hpp says what it is).
#include "acyclic/motion/transition_planner.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "acyclic/core/stopwatch.hpp"
#include "acyclic/robot/kinematics.hpp"

namespace acyclic {

const char* toString(MotionPhaseKind kind) {
  switch (kind) {
    case MotionPhaseKind::Shift:
      return "shift";
    case MotionPhaseKind::Lift:
      return "lift";
    case MotionPhaseKind::Swing:
      return "swing";
    case MotionPhaseKind::Land:
      return "land";
  }
  return "shift";
}

namespace {

// Configuration of the path between qa and qb at s: root position and joints linear, root
// orientation by slerp.
void interpolate(const RobotModel& model, const VecX& qa, const VecX& qb, double s, VecX& out) {
  out = qa + s * (qb - qa);
  if (model.hasFloatingBase()) {
    const Quat a(qa[6], qa[3], qa[4], qa[5]), b(qb[6], qb[3], qb[4], qb[5]);
    const Quat q = a.slerp(s, b).normalized();
    out[3] = q.x();
    out[4] = q.y();
    out[5] = q.z();
    out[6] = q.w();
  }
}

// The largest distance a point of the robot's collision geometry can move between two
// placements of the bodies: per body |o1 - o0| + angle(R0' R1) r_b (r_b: the body's geometry
// radius about its origin).
double pointDisplacement(const std::vector<double>& radius, const RobotData& a, const RobotData& b) {
  double worst = 0;
  for (std::size_t j = 0; j < radius.size(); ++j) {
    if (radius[j] <= 0) continue;
    const Iso3 &A = a.X_WJ[j], &B = b.X_WJ[j];
    const double c = std::clamp(0.5 * ((A.linear().transpose() * B.linear()).trace() - 1.0), -1.0, 1.0);
    worst = std::max(worst, (B.translation() - A.translation()).norm() + std::acos(c) * radius[j]);
  }
  return worst;
}

}  // namespace

// The held contacts must stay on their surfaces to far below the contact rule's tolerances: a
// foot whose geometry is larger than its sole would otherwise touch the floor beyond its
// contact zone by the IK's residual tilt.
// Held contacts are kept this far off their surface (m; the contact tolerance of the plan is
// 1 mm), so that a foot geometry wider than its sole does not graze the surface outside its
// contact zone at the IK's residual tilt.
constexpr double kHover = 5e-5;

static IkParameters tight(IkParameters ik) {
  ik.positionTolerance = std::min(ik.positionTolerance, 1e-6);
  ik.angleTolerance = std::min(ik.angleTolerance, 1e-6);
  ik.maxIterations = std::max(ik.maxIterations, 100);
  ik.stallIterations = std::max(ik.stallIterations, 20);
  ik.stallImprovement = std::min(ik.stallImprovement, 1e-3);
  return ik;
}

struct TransitionPlanner::Impl {
  using PathFn = std::function<bool(double s, VecX& q)>;

  const RobotDescription& d;
  const RobotModel& model;
  const Scene& scene;
  const MotionParameters& p;
  IkParameters ik;
  ContactAcceptance acceptance;
  RobotData data, dataB;
  std::vector<LimbChain> chains;
  std::vector<double> radius;  // per body (joint id)
  Rejection why;
  EquilibriumResult eq;
  std::string reason;
  Stopwatch clock;
  std::vector<char> grips;  // per limb: a gripping point contact (setGrips)
  std::vector<Quat> gripFrom, gripTo;
  double gripBlend = 0;  // 0: gripFrom, 1: gripTo

  Impl(const RobotDescription& description, const Scene& s, const MotionParameters& parameters,
       const AcceptanceParameters& a, const IkParameters& ikp)
      : d(description),
        model(description.model),
        scene(s),
        p(parameters),
        ik(tight(ikp)),
        acceptance(description, s, a),
        data(description.model),
        dataB(description.model),
        radius(static_cast<std::size_t>(description.model.njoints()), 0.0) {
    for (const Limb& limb : d.limbs) chains.emplace_back(model, limb);
    for (int g = 0; g < d.collision.ngeometries(); ++g) {
      const RobotGeometry& geo = d.collision.geometry(g);
      double& r = radius[static_cast<std::size_t>(geo.joint)];
      for (const Vec3& v : geo.mesh.vertices) r = std::max(r, (geo.X_JG * v).norm());
    }
  }

  bool timeUp() const { return clock.seconds() > p.timeBudget; }
  const std::string& name(int k) const { return d.limbs[static_cast<std::size_t>(k)].name; }
  // Limb k's joints of `source` into q.
  void copyLimb(int k, const VecX& source, VecX& q) const {
    LimbVector v;
    chains[static_cast<std::size_t>(k)].get(source, v);
    chains[static_cast<std::size_t>(k)].set(v, q);
  }

  // The limb's contact frame onto `target` (IK from the limb's joints in q, root and other
  // limbs fixed; the kinematics of q must be in `data`). Position only for point contacts,
  // unless `pose`.
  bool reach(int k, const Iso3& target, VecX& q, bool pose = false) {
    const auto L = static_cast<std::size_t>(k);
    LimbChain& chain = chains[L];
    chain.setBase(data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
    LimbVector ql;
    chain.get(q, ql);
    IkTarget t;
    t.position = target.translation();
    if (pose || d.limbs[L].contactType == ContactType::Surface) {
      t.kind = IkTarget::Kind::Pose;
      t.rotation = target.linear();
    }
    IkResult r;
    if (!solveIk(chain, t, ik, ql, r) || !chain.withinLimits(ql)) return false;
    chain.set(ql, q);
    return true;
  }

  // The grips of a transition: a held point contact of a limb with six joints or more (a hand
  // on a rail) keeps its effector's orientation too, that of the state it starts from, blended
  // to that of the state it ends in during the last shift (gripBlend); a point contact of a
  // shorter limb (a leg) only its position.
  void setGrips(const State& from, const State& to) {
    grips.assign(d.limbs.size(), 0);
    gripFrom.assign(d.limbs.size(), Quat::Identity());
    gripTo.assign(d.limbs.size(), Quat::Identity());
    gripBlend = 0;
    auto effector = [&](const VecX& q, int k) {
      forwardKinematics(model, dataB, q);
      LimbChain& chain = chains[static_cast<std::size_t>(k)];
      chain.setBase(dataB.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
      LimbVector ql;
      chain.get(q, ql);
      chain.update(ql);
      return Quat(chain.X_WC().linear());
    };
    for (const State* s : {&from, &to})
      for (const LimbContact& c : s->contacts) {
        const auto L = static_cast<std::size_t>(c.limb);
        if (c.type == ContactType::Surface || chains[L].size() < 6) continue;
        grips[L] = 1;
        gripFrom[L] = effector(from.contact(c.limb) ? from.q : to.q, c.limb);
        gripTo[L] = effector(to.contact(c.limb) ? to.q : from.q, c.limb);
      }
  }

  // Every held contact kept (IK) at configuration q. False: the limb that cannot.
  bool holdContacts(const std::vector<LimbContact>& contacts, VecX& q, int& failed) {
    forwardKinematics(model, data, q);
    for (const LimbContact& c : contacts)
      if (const auto L = static_cast<std::size_t>(c.limb); L < grips.size() && grips[L]) {
        Iso3 X = above(c, kHover);
        X.linear() = gripFrom[L].slerp(gripBlend, gripTo[L]).toRotationMatrix();
        if (!reach(c.limb, X, q, true)) {
          failed = c.limb;
          return false;
        }
      } else if (!reach(c.limb, above(c, kHover), q)) {
        failed = c.limb;
        return false;
      }
    return true;
  }

  // The acceptance rule at q with `contacts` held: limits, equilibrium, collisions.
  bool valid(const VecX& q, const std::vector<LimbContact>& contacts) { return valid(q, contacts, contacts); }
  // The same with the contact zones of `zones` for the collision test (a limb lifting off or
  // landing may touch its own surface inside its contact zone; it carries nothing).
  bool valid(const VecX& q, const std::vector<LimbContact>& contacts, const std::vector<LimbContact>& zones) {
    if (!withinLimits(model, q, 1e-9)) {
      reason = "joint limits";
      return false;
    }
    acceptance.setConfiguration(q);
    if (!acceptance.inEquilibrium(contacts, why, eq) || !acceptance.collisionFree(nullptr, zones, why)) {
      reason = describe(d, scene, why);
      return false;
    }
    return true;
  }

  // Step time between two samples (their kinematics in data / dataB): the point speed, the
  // scaled joint velocity limits and the root speeds.
  double stepTime(const VecX& qa, const VecX& qb) const {
    double t = pointDisplacement(radius, data, dataB) / p.pointSpeed;
    for (int j = 1; j < model.njoints(); ++j) {
      const Joint& jt = model.joint(j);
      if (jt.nq != 1 || !std::isfinite(jt.velocityLimit) || jt.velocityLimit <= 0) continue;
      t = std::max(t, std::abs(qb[jt.idxQ] - qa[jt.idxQ]) / (p.velocityScale * jt.velocityLimit));
    }
    if (model.hasFloatingBase()) {
      t = std::max(t, (qb.head<3>() - qa.head<3>()).norm() / p.rootSpeed);
      const Quat a(qa[6], qa[3], qa[4], qa[5]), b(qb[6], qb[3], qb[4], qb[5]);
      t = std::max(t, a.angularDistance(b) / p.rootAngularSpeed);
    }
    return t;
  }

  // Times of a fine grid along the path (cumulative, seconds); false when the path cannot be
  // evaluated somewhere.
  bool timeGrid(const PathFn& f, const VecX& start, std::vector<double>& s, std::vector<double>& t) {
    constexpr int kGrid = 24;
    VecX qa = start, qb = start;
    forwardKinematics(model, dataB, qa);
    s.assign(1, 0.0);
    t.assign(1, 0.0);
    for (int i = 1; i <= kGrid; ++i) {
      const double si = static_cast<double>(i) / kGrid;
      qb = qa;
      if (!f(si, qb)) return false;
      std::swap(data, dataB);
      forwardKinematics(model, dataB, qb);
      s.push_back(si);
      t.push_back(t.back() + stepTime(qa, qb));
      qa = qb;
    }
    return true;
  }

  // Samples of one phase at the fixed step (s in (0, 1]) appended to out.q, each checked with
  // `contacts` held (the last one with `last` when given: the landing contact made).
  bool samplePhase(const PathFn& f, MotionPhase phase, const std::vector<LimbContact>& contacts,
                   const std::vector<LimbContact>* last, TransitionSamples& out,
                   const std::vector<LimbContact>* zones = nullptr) {
    if (sampleSteps(f, phase, contacts, last, zones ? *zones : contacts, out)) return true;
    reason = std::string(toString(phase.kind)) + (phase.limb.empty() ? "" : " of " + phase.limb) + ": " + reason;
    return false;
  }

  bool sampleSteps(const PathFn& f, MotionPhase phase, const std::vector<LimbContact>& contacts,
                   const std::vector<LimbContact>* last, const std::vector<LimbContact>& zones,
                   TransitionSamples& out) {
    std::vector<double> gs, gt;
    const VecX start = out.q.back();
    if (!timeGrid(f, start, gs, gt)) {
      reason = "the path leaves the limbs' reach";
      return false;
    }
    const int n = std::max(1, static_cast<int>(std::ceil(gt.back() / p.dt - 1e-9)));
    phase.begin = static_cast<int>(out.q.size());
    VecX q = start;
    std::size_t g = 1;
    for (int m = 1; m <= n; ++m) {
      if (timeUp()) {
        reason = "time budget of " + std::to_string(p.timeBudget) + " s spent";
        return false;
      }
      const double tm = gt.back() * m / n;
      while (g + 1 < gt.size() && gt[g] < tm) ++g;
      const double span = gt[g] - gt[g - 1];
      const double s = m == n ? 1.0 : gs[g - 1] + (span > 0 ? (tm - gt[g - 1]) / span : 1.0) * (gs[g] - gs[g - 1]);
      if (!f(s, q)) {
        reason = "the path leaves the limbs' reach";
        return false;
      }
      if (!(m == n && last ? valid(q, *last) : valid(q, contacts, zones))) return false;
      out.q.push_back(q);
    }
    phase.end = static_cast<int>(out.q.size());
    out.phases.push_back(phase);
    return true;
  }

  std::vector<LimbContact> contactsWithout(const State& s, int limb) const {
    std::vector<LimbContact> out;
    for (const LimbContact& c : s.contacts)
      if (c.limb != limb) out.push_back(c);
    return out;
  }

  // A contact frame moved along its normal by h.
  static Iso3 above(const LimbContact& c, double h) {
    Iso3 X = c.X_WC;
    X.translation() += h * c.normal();
    return X;
  }

  using Found = std::vector<std::pair<double, VecX>>;
  bool balancedRoot(const std::vector<LimbContact>& H, const std::vector<LimbContact>& holding, const LimbContact* made,
                    const Vec3& target, VecX& q, Found& found);
  void supportRoots(const State& from, const State& to, const std::vector<LimbContact>& H,
                    const std::vector<LimbContact>& holding, const LimbContact* made, std::initializer_list<double> ts,
                    Found& found);
  bool swingThrough(const VecX& q2, const State& from, const State& to, int A, int B, const std::vector<LimbContact>& H,
                    TransitionSamples& out);
  bool swing(int k, const VecX& qa, const VecX& qb, const std::vector<LimbContact>& H,
             const std::function<bool(double, VecX&)>& moveLimb, TransitionSamples& out);
  std::function<bool(double, VecX&)> jointPath(int k, const VecX& a, const VecX& b) const;
  bool step(int A, const LimbContact& broken, const LimbContact& made, const VecX& start, const VecX& q2,
            const std::vector<LimbContact>& H, TransitionSamples& out);
  bool throughRoots(const VecX& q1, const VecX& q2, const State& from, const State& to, int A, int B,
                    const std::vector<LimbContact>& H, TransitionSamples& out);
  bool plan(const State& from, const State& to, int A, int B, TransitionSamples& out);
  // A shift: the root (and every joint) from qa to qb with `holding`'s contacts kept.
  bool shift(const VecX& qa, const VecX& qb, const State& holding, int contactsOf, TransitionSamples& out) {
    MotionPhase phase;
    phase.kind = MotionPhaseKind::Shift;
    phase.contactsOf = contactsOf;
    for (const LimbContact& c : holding.contacts) phase.held.push_back(name(c.limb));
    const PathFn f = [&](double s, VecX& q) {
      interpolate(model, qa, qb, s, q);
      int failed = -1;
      gripBlend = contactsOf == 1 ? s : 0.0;  // the last shift turns the grips to the next state's
      const bool ok = holdContacts(holding.contacts, q, failed);
      gripBlend = 0;
      return ok;
    };
    return samplePhase(f, phase, holding.contacts, nullptr, out);
  }
};

// From q, the smallest horizontal move toward `target` (0, 1/4, .., 5/4 of the COM's offset)
// for which H carries the robot with `holding` kept and `made`'s approach reachable: into
// `found` with its robustness. False when there is none.
bool TransitionPlanner::Impl::balancedRoot(const std::vector<LimbContact>& H, const std::vector<LimbContact>& holding,
                                           const LimbContact* made, const Vec3& target, VecX& q, Found& found) {
  int failed = -1;
  if (!holdContacts(holding, q, failed)) return false;
  acceptance.setConfiguration(q);
  const Eigen::Vector2d offset = (target - acceptance.centerOfMass()).head<2>();
  const VecX base = q;
  for (double alpha : {0.0, 0.25, 0.5, 0.75, 1.0, 1.25}) {
    q = base;
    q.head<2>() += alpha * offset;
    if (alpha > 0 && !holdContacts(holding, q, failed)) return false;  // the move loses a held contact
    acceptance.setConfiguration(q);
    if (!acceptance.inEquilibrium(H, why, eq)) continue;
    VecX check = q;
    forwardKinematics(model, data, check);
    if (made && !reach(made->limb, above(*made, p.approach), check)) return false;
    found.emplace_back(eq.robustness, q);
    return true;
  }
  return false;
}

// Root placements where the contacts that stay (H) carry the robot: along the segment from ->
// to at the fractions `ts`, each moved horizontally by the smallest fraction (0, 1/4, .., 5/4)
// of the COM's offset from H's supporting contacts for which the equilibrium on H holds;
// `holding` kept there (IK), and `made`'s approach reachable when given. Into `found` with
// their robustness.
void TransitionPlanner::Impl::supportRoots(const State& from, const State& to, const std::vector<LimbContact>& H,
                                           const std::vector<LimbContact>& holding, const LimbContact* made,
                                           std::initializer_list<double> ts, Found& found) {
  Vec3 target = Vec3::Zero();
  double weight = 0;
  for (const LimbContact& c : H) {  // contacts that carry weight (facing up) count most
    const double w = 0.05 + std::max(0.0, c.normal().z());
    target += w * c.position();
    weight += w;
  }
  target /= weight;
  for (double t : ts)
    for (double dz : {0.0, -0.04, -0.08, -0.12}) {  // a lower root reaches further out
      VecX q;
      interpolate(model, from.q, to.q, t, q);
      if (model.hasFloatingBase()) q[2] += dz;
      // Warm starts: a limb that moves keeps its joints of the state where it is in contact.
      if (to.broke >= 0) copyLimb(to.broke, from.q, q);
      if (made) copyLimb(made->limb, to.q, q);
      if (balancedRoot(H, holding, made, target, q, found)) break;
    }
}

// A swing of limb k: the root goes from qa's to qb's (H held, every other joint linear) while
// `moveLimb` places limb k at s (its joints of the previous sample as the warm start).
bool TransitionPlanner::Impl::swing(int k, const VecX& qa, const VecX& qb, const std::vector<LimbContact>& H,
                                    const std::function<bool(double, VecX&)>& moveLimb, TransitionSamples& out) {
  const LimbChain& chain = chains[static_cast<std::size_t>(k)];
  const PathFn f = [&](double s, VecX& q) {
    LimbVector keep;
    chain.get(q, keep);
    interpolate(model, qa, qb, s, q);
    chain.set(keep, q);
    int failed = -1;
    return holdContacts(H, q, failed) && moveLimb(s, q);
  };
  MotionPhase phase;
  phase.kind = MotionPhaseKind::Swing;
  phase.limb = name(k);
  for (const LimbContact& c : H) phase.held.push_back(name(c.limb));
  return samplePhase(f, phase, H, nullptr, out);
}

// Limb k's joints from their value in `a` to that in `b` (a joint-space swing step).
std::function<bool(double, VecX&)> TransitionPlanner::Impl::jointPath(int k, const VecX& a, const VecX& b) const {
  const LimbChain* chain = &chains[static_cast<std::size_t>(k)];
  LimbVector va, vb;
  chain->get(a, va);
  chain->get(b, vb);
  return [chain, va, vb](double s, VecX& q) {
    chain->set(LimbVector(va + s * (vb - va)), q);
    return true;
  };
}

// A step of limb A: an arc from `approach` above its old contact to above the new one, the
// root from `start`'s to q2's, the apex raised until the arc is clear.
bool TransitionPlanner::Impl::step(int A, const LimbContact& broken, const LimbContact& made, const VecX& start,
                                   const VecX& q2, const std::vector<LimbContact>& H, TransitionSamples& out) {
  const Iso3 X0 = above(broken, p.approach), X1 = above(made, p.approach);
  const Quat R0(X0.linear()), R1(X1.linear());
  const std::size_t keep = out.q.size(), keepPhases = out.phases.size();
  for (int i = 1; i <= p.swingApexes + 1; ++i) {
    const double apex = i <= p.swingApexes ? p.swingHeight * i : 0.0;
    out.q.resize(keep);
    out.phases.resize(keepPhases);
    const auto arcAt = [&, apex](double s, VecX& q) {
      Iso3 X = Iso3::Identity();
      X.linear() = R0.slerp(s, R1).toRotationMatrix();
      X.translation() = (1 - s) * X0.translation() + s * X1.translation() + 4 * s * (1 - s) * apex * Vec3::UnitZ();
      forwardKinematics(model, data, q);
      return reach(A, X, q);
    };
    if (swing(A, start, q2, H, arcAt, out)) return true;
    if (timeUp()) break;
  }
  return false;
}

// From the lift root q1 to the landing root q2: lift A, swing, land B (samples appended).
bool TransitionPlanner::Impl::swingThrough(const VecX& q2, const State& from, const State& to, int A, int B,
                                           const std::vector<LimbContact>& H, TransitionSamples& out) {
  MotionPhase phase;
  for (const LimbContact& c : H) phase.held.push_back(name(c.limb));
  const LimbContact* broken = A >= 0 ? from.contact(A) : nullptr;
  const LimbContact* made = B >= 0 ? to.contact(B) : nullptr;
  if (broken) {
    phase.kind = MotionPhaseKind::Lift;
    phase.limb = name(A);
    const PathFn lift = [&](double s, VecX& q) {
      forwardKinematics(model, data, q);
      return reach(A, above(*broken, s * p.approach), q);
    };
    std::vector<LimbContact> withA = H;
    withA.push_back(*broken);
    if (!samplePhase(lift, phase, H, nullptr, out, &withA)) return false;
  }
  const VecX start = out.q.back();
  if (broken && made && A == B) {
    if (!step(A, *broken, *made, start, q2, H, out)) return false;
  } else {
    if (broken && !swing(A, start, q2, H, jointPath(A, start, to.q), out)) return false;  // to A's free posture
    if (made) {  // B from its free posture to above its new contact
      VecX top = out.q.back();
      forwardKinematics(model, data, top);
      if (!reach(B, above(*made, p.approach), top)) {
        reason = "the new contact's approach is out of reach";
        return false;
      }
      const VecX here = out.q.back();
      if (!swing(B, here, here, H, jointPath(B, here, top), out)) return false;
    }
  }
  if (made) {
    std::vector<LimbContact> withB = H;
    withB.push_back(*made);
    phase.kind = MotionPhaseKind::Land;
    phase.limb = name(B);
    const PathFn land = [&](double s, VecX& q) {
      forwardKinematics(model, data, q);
      return reach(B, above(*made, (1 - s) * p.approach), q);
    };
    if (!samplePhase(land, phase, H, &withB, out, &withB)) return false;
  }
  return true;
}

// The whole transition through the lift root q1 and the landing root q2.
bool TransitionPlanner::Impl::throughRoots(const VecX& q1, const VecX& q2, const State& from, const State& to, int A,
                                           int B, const std::vector<LimbContact>& H, TransitionSamples& out) {
  out.q.assign(1, from.q);
  out.phases.clear();
  if (!shift(from.q, q1, from, 0, out)) return false;
  out.phases.front().begin = 0;
  if (!swingThrough(q2, from, to, A, B, H, out)) return false;
  const VecX landed = out.q.back();
  const std::size_t land = out.phases.size() - 1;
  if (!shift(landed, to.q, to, 1, out)) return false;
  if (B >= 0) {  // the landed sample holds the new contact: the shift's, not the landing's
    --out.phases[land].end;
    --out.phases.back().begin;
  }
  out.q.back() = to.q;
  return true;
}

bool TransitionPlanner::Impl::plan(const State& from, const State& to, int A, int B, TransitionSamples& out) {
  setGrips(from, to);
  out.q.assign(1, from.q);
  out.phases.clear();
  if (A < 0 && B < 0) {
    if (!shift(from.q, to.q, from, 0, out)) return false;
    out.q.back() = to.q;
    out.phases.front().begin = 0;
    return true;
  }
  const std::vector<LimbContact> H = contactsWithout(from, A);
  if (H.empty()) {
    reason = "no contact carries the robot while " + name(A) + " moves";
    return false;
  }
  Found lifts, lands;
  if (A >= 0) supportRoots(from, to, H, from.contacts, nullptr, {0.5, 0.25, 0.0, 0.75, 1.0}, lifts);
  if (B >= 0) supportRoots(from, to, H, H, to.contact(B), {0.5, 0.75, 1.0, 0.25, 0.0}, lands);
  const auto byRobustness = [](const auto& a, const auto& b) { return a.first > b.first; };
  std::stable_sort(lifts.begin(), lifts.end(), byRobustness);
  std::stable_sort(lands.begin(), lands.end(), byRobustness);
  if ((A >= 0 && lifts.empty()) || (B >= 0 && lands.empty())) {
    reason = "no root where the contacts that stay carry the robot" +
             (A >= 0 && lifts.empty() ? " with " + name(A) + " still in contact" : " and " + name(B) + " reaches") +
             " (" + describe(d, scene, why) + ")";
    return false;
  }
  if (A < 0) lifts = lands;
  if (B < 0) lands = lifts;
  constexpr std::size_t kPairs = 3;  // candidates of each root tried
  std::string first;
  for (std::size_t i = 0; i < std::min(kPairs, lifts.size()); ++i)
    for (std::size_t j = 0; j < std::min(kPairs, lands.size()); ++j) {
      if ((A < 0 || B < 0) && i != j) continue;  // one root only
      if (throughRoots(lifts[i].second, lands[j].second, from, to, A, B, H, out)) return true;
      if (first.empty()) first = reason;
      if (timeUp()) break;
    }
  reason = first;
  return false;
}

TransitionPlanner::TransitionPlanner(const RobotDescription& description, const Scene& scene,
                                     const MotionParameters& parameters, const AcceptanceParameters& acceptance,
                                     const IkParameters& ik)
    : parameters_(parameters) {
  impl_ = std::make_unique<Impl>(description, scene, parameters_, acceptance, ik);
}
TransitionPlanner::~TransitionPlanner() = default;
TransitionPlanner::TransitionPlanner(TransitionPlanner&&) noexcept = default;

bool TransitionPlanner::plan(const State& from, const State& to, TransitionSamples& out) {
  Impl& m = *impl_;
  m.clock.restart();
  m.reason.clear();
  const int A = to.broke, B = to.made;
  const bool ok = m.plan(from, to, A, B, out);
  reason_ = ok ? std::string() : m.reason;
  out.planned = false;
  return ok;
}

}  // namespace acyclic
