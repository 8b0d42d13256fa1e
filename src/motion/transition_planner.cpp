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
  std::vector<LimbContact> held;

  Impl(const RobotDescription& description, const Scene& s, const MotionParameters& parameters,
       const AcceptanceParameters& a, const IkParameters& ikp)
      : d(description),
        model(description.model),
        scene(s),
        p(parameters),
        ik(ikp),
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

  // The limb's contact frame onto `target` (IK from the limb's joints in q, root and other
  // limbs fixed; the kinematics of q must be in `data`). Position only for point contacts.
  bool reach(int k, const Iso3& target, VecX& q) {
    const auto L = static_cast<std::size_t>(k);
    LimbChain& chain = chains[L];
    chain.setBase(data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
    LimbVector ql;
    chain.get(q, ql);
    IkTarget t;
    t.position = target.translation();
    if (d.limbs[L].contactType == ContactType::Surface) {
      t.kind = IkTarget::Kind::Pose;
      t.rotation = target.linear();
    }
    IkResult r;
    if (!solveIk(chain, t, ik, ql, r) || !chain.withinLimits(ql)) return false;
    chain.set(ql, q);
    return true;
  }

  // Every held contact kept (IK) at configuration q. False: the limb that cannot.
  bool holdContacts(const std::vector<LimbContact>& contacts, VecX& q, int& failed) {
    forwardKinematics(model, data, q);
    for (const LimbContact& c : contacts)
      if (!reach(c.limb, c.X_WC, q)) {
        failed = c.limb;
        return false;
      }
    return true;
  }

  // The acceptance rule at q with `contacts` held: limits, equilibrium, collisions.
  bool valid(const VecX& q, const std::vector<LimbContact>& contacts) {
    if (!withinLimits(model, q, 1e-9)) {
      reason = "joint limits";
      return false;
    }
    acceptance.setConfiguration(q);
    if (!acceptance.inEquilibrium(contacts, why, eq) || !acceptance.collisionFree(nullptr, contacts, why)) {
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
                   const std::vector<LimbContact>* last, TransitionSamples& out) {
    if (sampleSteps(f, phase, contacts, last, out)) return true;
    reason = std::string(toString(phase.kind)) + (phase.limb.empty() ? "" : " of " + phase.limb) + ": " + reason;
    return false;
  }

  bool sampleSteps(const PathFn& f, MotionPhase phase, const std::vector<LimbContact>& contacts,
                   const std::vector<LimbContact>* last, TransitionSamples& out) {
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
      if (!valid(q, m == n && last ? *last : contacts)) return false;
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

  bool plan(const State& from, const State& to, int A, int B, TransitionSamples& out);
  bool supportConfiguration(const State& from, const State& to, int A, int B, const std::vector<LimbContact>& H,
                            std::vector<VecX>& candidates);
  bool swingThrough(const VecX& qs, const State& from, const State& to, int A, int B, const std::vector<LimbContact>& H,
                    TransitionSamples& out);
  bool arc(int k, const Iso3& X0, const Iso3& X1, double apex, const std::vector<LimbContact>& H,
           TransitionSamples& out);
  bool jointSwing(int k, const VecX& target, const std::vector<LimbContact>& H, TransitionSamples& out);
};

// Root placements where the contacts that stay (H) can carry the robot while A and B move:
// along the segment from -> to (middle first), each shifted horizontally toward H's contacts
// until the equilibrium on H holds; every contact of `from` kept there (IK), B's new contact
// reachable. Best robustness first.
bool TransitionPlanner::Impl::supportConfiguration(const State& from, const State& to, int A, int B,
                                                   const std::vector<LimbContact>& H, std::vector<VecX>& candidates) {
  (void)A;
  std::vector<std::pair<double, VecX>> found;
  Vec3 target = Vec3::Zero();
  for (const LimbContact& c : H) target += c.position();
  target /= static_cast<double>(H.size());
  const LimbContact* made = B >= 0 ? to.contact(B) : nullptr;
  for (double t : {0.5, 0.25, 0.75, 0.0, 1.0}) {
    VecX q;
    interpolate(model, from.q, to.q, t, q);
    int failed = -1;
    for (int it = 0; it <= p.shiftIterations; ++it) {
      if (!holdContacts(from.contacts, q, failed)) break;
      acceptance.setConfiguration(q);
      const Vec3 com = acceptance.centerOfMass();
      const bool balanced = acceptance.inEquilibrium(H, why, eq);
      if (balanced) {
        VecX check = q;
        if (!made || reach(B, above(*made, p.approach), check)) found.emplace_back(eq.robustness, q);
        break;
      }
      Vec3 shift = target - com;
      shift.z() = 0;
      q.head<2>() += shift.head<2>();
    }
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (auto& f : found) candidates.push_back(std::move(f.second));
  return !candidates.empty();
}

// The moving limb k from contact frame X0 to X1 (both `approach` above their surfaces) on an
// arc raised by `apex` along world z, its contact frame's orientation slerped.
bool TransitionPlanner::Impl::arc(int k, const Iso3& X0, const Iso3& X1, double apex, const std::vector<LimbContact>& H,
                                  TransitionSamples& out) {
  const Quat R0(X0.linear()), R1(X1.linear());
  const PathFn f = [&, k](double s, VecX& q) {
    Iso3 X = Iso3::Identity();
    X.linear() = R0.slerp(s, R1).toRotationMatrix();
    X.translation() = (1 - s) * X0.translation() + s * X1.translation() + 4 * s * (1 - s) * apex * Vec3::UnitZ();
    forwardKinematics(model, data, q);
    return reach(k, X, q);
  };
  MotionPhase phase;
  phase.kind = MotionPhaseKind::Swing;
  phase.limb = name(k);
  for (const LimbContact& c : H) phase.held.push_back(name(c.limb));
  return samplePhase(f, phase, H, nullptr, out);
}

// Limb k's joints interpolated from their value in the last sample to those of `target`.
bool TransitionPlanner::Impl::jointSwing(int k, const VecX& target, const std::vector<LimbContact>& H,
                                         TransitionSamples& out) {
  const LimbChain& chain = chains[static_cast<std::size_t>(k)];
  LimbVector a, b;
  chain.get(out.q.back(), a);
  chain.get(target, b);
  const PathFn f = [&, a, b](double s, VecX& q) {
    LimbVector v = a + s * (b - a);
    chain.set(v, q);
    return true;
  };
  MotionPhase phase;
  phase.kind = MotionPhaseKind::Swing;
  phase.limb = name(k);
  for (const LimbContact& c : H) phase.held.push_back(name(c.limb));
  return samplePhase(f, phase, H, nullptr, out);
}

// From the support configuration qs: lift A, swing, land B (samples appended to out).
bool TransitionPlanner::Impl::swingThrough(const VecX& qs, const State& from, const State& to, int A, int B,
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
    if (!samplePhase(lift, phase, H, nullptr, out)) return false;
  }
  if (broken && made && A == B) {
    const std::size_t keep = out.q.size(), keepPhases = out.phases.size();
    bool ok = false;
    for (int i = 1; i <= p.swingApexes + 1 && !ok; ++i) {
      const double apex = i <= p.swingApexes ? p.swingHeight * i : 0.0;
      out.q.resize(keep);
      out.phases.resize(keepPhases);
      ok = arc(A, above(*broken, p.approach), above(*made, p.approach), apex, H, out);
      if (timeUp()) break;
    }
    if (!ok) return false;
  } else {
    if (broken && !jointSwing(A, to.q, H, out)) return false;  // to A's free posture
    if (made) {
      VecX top = out.q.back();
      forwardKinematics(model, data, top);
      if (!reach(B, above(*made, p.approach), top)) {
        reason = "the new contact's approach is out of reach";
        return false;
      }
      if (!jointSwing(B, top, H, out)) return false;
    }
  }
  (void)qs;
  if (made) {
    std::vector<LimbContact> withB = H;
    withB.push_back(*made);
    phase.kind = MotionPhaseKind::Land;
    phase.limb = name(B);
    phase.contactsOf = 0;
    const PathFn land = [&](double s, VecX& q) {
      forwardKinematics(model, data, q);
      return reach(B, above(*made, (1 - s) * p.approach), q);
    };
    if (!samplePhase(land, phase, H, &withB, out)) return false;
  }
  return true;
}

bool TransitionPlanner::Impl::plan(const State& from, const State& to, int A, int B, TransitionSamples& out) {
  auto shift = [&](const VecX& qa, const VecX& qb, const State& holding, int contactsOf) {
    MotionPhase phase;
    phase.kind = MotionPhaseKind::Shift;
    phase.contactsOf = contactsOf;
    for (const LimbContact& c : holding.contacts) phase.held.push_back(name(c.limb));
    const PathFn f = [&](double s, VecX& q) {
      interpolate(model, qa, qb, s, q);
      int failed = -1;
      return holdContacts(holding.contacts, q, failed);
    };
    return samplePhase(f, phase, holding.contacts, nullptr, out);
  };
  out.q.assign(1, from.q);
  out.phases.clear();
  if (A < 0 && B < 0) {
    if (!shift(from.q, to.q, from, 0)) return false;
    out.q.back() = to.q;
    out.phases.front().begin = 0;
    return true;
  }
  std::vector<LimbContact> H = contactsWithout(from, A);
  if (H.empty()) {
    reason = "no contact carries the robot while " + d.limbs[static_cast<std::size_t>(A)].name + " moves";
    return false;
  }
  std::vector<VecX> supports;
  if (!supportConfiguration(from, to, A, B, H, supports)) {
    reason = "no root where the contacts that stay carry the robot (" + reason + describe(d, scene, why) + ")";
    return false;
  }
  for (const VecX& qs : supports) {
    out.q.assign(1, from.q);
    out.phases.clear();
    if (!shift(from.q, qs, from, 0)) continue;
    out.phases.front().begin = 0;
    if (!swingThrough(qs, from, to, A, B, H, out)) continue;
    const VecX landed = out.q.back();
    const std::size_t land = out.phases.size() - 1;
    if (!shift(landed, to.q, to, 1)) continue;
    if (B >= 0) {  // the landed sample holds the new contact: the shift's, not the landing's
      --out.phases[land].end;
      --out.phases.back().begin;
    }
    out.q.back() = to.q;
    return true;
  }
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
