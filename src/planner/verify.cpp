#include "acyclic/planner/verify.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <set>

#include "acyclic/core/error.hpp"
#include "acyclic/equilibrium/contact_set.hpp"
#include "acyclic/equilibrium/static_equilibrium.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/robot/self_collision.hpp"
#include "acyclic/scene/robot_scene.hpp"
#include "acyclic/scene/scene_query.hpp"
#include "scene/obstacle_query.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <limits>

namespace acyclic {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string num(double v, const char* f = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

const Limb* findLimb(const RobotDescription& robot, const std::string& name, int* index = nullptr) {
  for (std::size_t k = 0; k < robot.limbs.size(); ++k)
    if (robot.limbs[k].name == name) {
      if (index) *index = static_cast<int>(k);
      return &robot.limbs[k];
    }
  return nullptr;
}

double angleDeg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) / kDeg;
}

// Smallest weighted distance from r to the guide polyline, and the arc length where it is
// reached (the polyline sampled finely; the guide is piecewise interpolated).
// Where root r lies on the guide, walking forward from arc length `from`: the first guide
// point at or after `from` within `tolerance` of r (a guide may pass the same place twice: a
// replan that steps back and then on again), else the nearest point of the whole guide.
struct GuideMatch {
  double distance = std::numeric_limits<double>::infinity();  ///< to the nearest guide point
  double arc = 0;                                             ///< of the match
  bool onGuideAhead = false;                                  ///< a point at or after `from` is within the tolerance
};
GuideMatch matchOnGuide(const RootPath& guide, const RootConfiguration& r, double from, double tolerance) {
  const double length = guide.length();
  const double h = 2e-4;
  GuideMatch m;
  const int n = std::max(1, static_cast<int>(std::ceil(length / h)));
  for (int i = 0; i <= n; ++i) {
    const double s = length * i / n;
    const double d = rootDistance(guide.at(s), r);
    if (s >= from && d <= tolerance) {
      m.distance = std::min(m.distance, d);
      m.arc = s;
      m.onGuideAhead = true;
      return m;
    }
    if (d < m.distance) {
      m.distance = d;
      m.arc = s;
    }
  }
  return m;
}

struct ActiveContact {
  int limb;
  PlanContact contact;
};

// Does limb `k` own geometry g under the zone rule: g on a body of the limb's subtree, or on
// one of its contact_links?
bool limbOwns(const RobotDescription& robot, int k, int g) {
  const Limb& limb = robot.limbs[static_cast<std::size_t>(k)];
  const RobotGeometry& geo = robot.collision.geometry(g);
  for (int f : limb.contactFrames)
    if (geo.frame == f) return true;
  for (int j = geo.joint; j > 0; j = robot.model.joint(j).parent)
    if (j == limb.rootJoint) return true;
  return false;
}

// Distance of p (W) outside the contact zone of an active contact (0 inside): the sole
// rectangle grown by the margin and within the margin of the contact plane, or the ball of
// radius contact radius + margin about a point contact.
double zoneGap(const Limb& limb, const PlanContact& c, const Vec3& p) {
  const double m = limb.zoneMargin;
  if (limb.contactType == ContactType::Surface) {
    const Vec3 local = c.placement.linear().transpose() * (p - c.placement.translation());
    const double dx = std::max(0.0, std::abs(local.x()) - (0.5 * limb.soleSize.x() + m));
    const double dy = std::max(0.0, std::abs(local.y()) - (0.5 * limb.soleSize.y() + m));
    const double dz = std::max(0.0, std::abs(local.z()) - m);
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return std::max(0.0, (p - c.placement.translation()).norm() - limb.contactRadius - m);
}

// Where two triangles touch, as the zone rule reads it: the points both surfaces have in
// common. Their convex hull is P ∩ Q, whose extreme points all lie on an edge of one triangle
// inside the other, so each edge of P is cut by Q and each edge of Q by P (an edge crossing the
// other's plane gives a point, kept when inside that triangle; an edge in the plane is clipped
// by the triangle's edge lines). Written here independently of the planner's
// triangleIntersection, which gets the same set another way (plane-line overlap).
void edgeCuts(const Vec3 (&A)[3], const Vec3 (&B)[3], std::vector<Vec3>& points) {
  const Vec3 n = (B[1] - B[0]).cross(B[2] - B[0]);
  const double area2 = n.norm();
  if (!(area2 > 0)) return;
  const Vec3 u = n / area2;
  constexpr double kOn = 1e-12;
  auto inside = [&](const Vec3& x) {  // x in B's plane (up to kOn): inside B, edges included
    for (int e = 0; e < 3; ++e)
      if (u.dot((B[(e + 1) % 3] - B[e]).cross(x - B[e])) < -kOn * (B[(e + 1) % 3] - B[e]).norm()) return false;
    return true;
  };
  for (int i = 0; i < 3; ++i) {
    const Vec3& a = A[i];
    const Vec3& b = A[(i + 1) % 3];
    double da = u.dot(a - B[0]), db = u.dot(b - B[0]);
    if (std::abs(da) < kOn) da = 0;
    if (std::abs(db) < kOn) db = 0;
    if ((da > 0 && db > 0) || (da < 0 && db < 0)) continue;
    if (da == 0 && db == 0) {
      // In the plane: clip [a, b] by B's three edge lines (parametric clipping).
      double t0 = 0, t1 = 1;
      for (int e = 0; e < 3 && t0 <= t1; ++e) {
        const Vec3 inward = u.cross(B[(e + 1) % 3] - B[e]);
        const double fa = inward.dot(a - B[e]), fb = inward.dot(b - B[e]);
        if (fa < 0 && fb < 0)
          t0 = 2, t1 = -1;
        else if (fa < 0)
          t0 = std::max(t0, fa / (fa - fb));
        else if (fb < 0)
          t1 = std::min(t1, fa / (fa - fb));
      }
      if (t0 <= t1) {
        points.push_back(a + t0 * (b - a));
        points.push_back(a + t1 * (b - a));
      }
      continue;
    }
    const Vec3 x = da == 0 ? a : (db == 0 ? b : Vec3(a + (da / (da - db)) * (b - a)));
    if (inside(x)) points.push_back(x);
  }
}

// Geometry g against every obstacle, pair by pair with FCL: "" when the rule holds, else
// the violation. Under a contact zone, a mesh against a mesh obstacle is read through its
// intersecting triangle pairs (FCL's list, their common points from edgeCuts); any other pair
// through FCL's contact points.
std::string sceneCollision(const RobotDescription& robot, const Scene& scene, const RobotCollisionData& collision,
                           int g, const std::vector<ActiveContact>& active) {
  const fcl::CollisionObjectd& object = collision.objects[static_cast<std::size_t>(g)];
  std::vector<const ActiveContact*> zones;
  for (const ActiveContact& a : active)
    if (limbOwns(robot, a.limb, g)) zones.push_back(&a);
  const RobotGeometry& geo = robot.collision.geometry(g);
  const std::string who = geo.name + " (link " + robot.model.frame(geo.frame).name + ")";
  constexpr std::size_t kMaxContacts = 512, kMaxPairs = 1u << 20;
  constexpr double kZoneTolerance = 1e-9;  // m: rounding between this and the planner's points
  std::vector<Vec3> points;
  SceneQueryData queryData;
  for (std::size_t o = 0; o < scene.size(); ++o) {
    const Obstacle& obstacle = scene.obstacle(o);
    if (!object.getAABB().overlap(obstacle.collisionObject().getAABB())) continue;
    const bool zoned = !zones.empty() && obstacle.contact();
    const bool meshes = object.collisionGeometry()->getNodeType() == fcl::BV_OBBRSS;
    const Iso3 X_WO = obstacle.collisionObject().getTransform(), X_WM = object.getTransform();
    const std::size_t cap = !zoned ? 1 : (meshes ? kMaxPairs : kMaxContacts);
    fcl::CollisionRequestd request(cap, zoned && !meshes);
    fcl::CollisionResultd result;
    if (detail::collideObstacle(obstacle, object, request, result, nullptr, queryData) == 0) continue;
    if (!zoned) return who + " collides with obstacle '" + obstacle.name() + "'";
    if (result.numContacts() >= cap)
      return who + " touches obstacle '" + obstacle.name() + "' at more than " + std::to_string(cap) +
             (meshes ? " triangle pairs" : " points");
    for (std::size_t i = 0; i < result.numContacts(); ++i) {
      const fcl::Contactd& ct = result.getContact(i);
      points.clear();
      if (meshes) {
        const TriangleMesh& ob = obstacle.localMesh();
        const auto& mb = static_cast<const fcl::BVHModel<fcl::OBBRSSd>&>(*object.collisionGeometry());
        const Vec3i& ti = ob.triangles[static_cast<std::size_t>(ct.b1)];
        const fcl::Triangle& mi = mb.tri_indices[ct.b2];
        const Vec3 P[3] = {X_WO * ob.vertices[static_cast<std::size_t>(ti[0])],
                           X_WO * ob.vertices[static_cast<std::size_t>(ti[1])],
                           X_WO * ob.vertices[static_cast<std::size_t>(ti[2])]};
        const Vec3 Q[3] = {X_WM * mb.vertices[mi[0]], X_WM * mb.vertices[mi[1]], X_WM * mb.vertices[mi[2]]};
        edgeCuts(P, Q, points);
        edgeCuts(Q, P, points);
      } else {
        points.push_back(ct.pos);
      }
      for (const Vec3& p : points) {
        double gap = std::numeric_limits<double>::infinity();
        const ActiveContact* nearest = nullptr;
        for (const ActiveContact* a : zones) {
          const double d = zoneGap(robot.limbs[static_cast<std::size_t>(a->limb)], a->contact, p);
          if (d < gap) {
            gap = d;
            nearest = a;
          }
        }
        if (gap > kZoneTolerance)
          return who + " touches obstacle '" + obstacle.name() + "' (triangle " + std::to_string(ct.b1) + ") " +
                 num(gap * 100, "%.1f") + " cm outside the contact zone of " + nearest->contact.limb;
      }
    }
  }
  return "";
}

// A plan contact into an equilibrium contact set: the sole's rectangle or the point.
void addToSet(const Limb& limb, const PlanContact& c, ContactSet& set) {
  if (limb.contactType == ContactType::Surface)
    set.addSurface(c.placement, 0.5 * limb.soleSize.x(), 0.5 * limb.soleSize.y(), c.friction);
  else
    set.addPoint(c.placement.translation(), c.normal, c.friction);
}

// What a plan names must exist in its problem: every contact's obstacle is an obstacle of the
// scene (with the edits the plan was made after applied). Checked before anything else.
void checkReferences(const Problem& problem, const Plan& plan, VerifyReport& report) {
  const Scene& scene = *problem.scene;
  for (std::size_t i = 0; i < plan.states.size(); ++i)
    for (const PlanContact& c : plan.states[i].contacts)
      if (!c.obstacle.empty() && !scene.contains(c.obstacle))
        report.violations.push_back(
            {static_cast<int>(i), "contact",
             c.limb + ": contact on obstacle '" + quoteCapped(c.obstacle, 100) + "', which is not in the scene"});
}

}  // namespace

namespace {

// What the checks of one verification share: the inputs, the report, the scratch.
struct Verifier {
  const Problem& problem;
  const Plan& plan;
  const VerifyOptions& o;
  VerifyReport& report;
  const RobotDescription& robot;
  const RobotModel& model;
  const Scene& scene;
  RobotData data;
  RobotCollisionData collision;
  SceneQueryData query;
  StaticEquilibrium lp;
  double previousArc = 0;  // how far along the guide the states have come

  Verifier(const Problem& p, const Plan& pl, const VerifyOptions& opt, VerifyReport& r)
      : problem(p),
        plan(pl),
        o(opt),
        report(r),
        robot(*p.robot),
        model(robot.model),
        scene(*p.scene),
        data(model),
        collision(robot.collision) {}

  void fail(int state, const char* check, std::string message) {
    report.violations.push_back({state, check, std::move(message)});
  }

  // Where a check sends its violations: the state's list, or the motion's (with the sample).
  using Sink = std::function<void(const char* check, std::string message)>;
  Sink toState(int si) {
    return [this, si](const char* check, std::string message) { fail(si, check, std::move(message)); };
  }

  // Joint limits of q.
  void limits(const VecX& q, const Sink& out) const {
    for (int j = 1; j < model.njoints(); ++j) {
      const Joint& jt = model.joint(j);
      if (jt.nq != 1) continue;
      const double v = q[jt.idxQ];
      if (v < jt.lower - o.limitTolerance || v > jt.upper + o.limitTolerance)
        out("limits", "joint " + jt.name + " = " + num(v) + " outside [" + num(jt.lower) + ", " + num(jt.upper) + "]");
    }
  }

  // Root: the state's root agrees with its configuration, lies on the guide (ahead of the
  // previous state), and the first and last states are at the start and the goal.
  void root(std::size_t i, const PlanState& s) {
    const int si = static_cast<int>(i);
    RootConfiguration fromQ;
    const Iso3 X_WR = rootPlacement(model, s.q);
    fromQ.position = X_WR.translation();
    fromQ.orientation = Quat(X_WR.linear()).normalized();
    fromQ.extraJoints.resize(static_cast<Eigen::Index>(robot.extraRootJoints.size()));
    for (std::size_t e = 0; e < robot.extraRootJoints.size(); ++e)
      fromQ.extraJoints[static_cast<Eigen::Index>(e)] = s.q[model.joint(robot.extraRootJoints[e]).idxQ];
    if (s.root.extraJoints.size() != fromQ.extraJoints.size() || rootDistance(fromQ, s.root) > o.rootTolerance)
      fail(si, "root", "the state's root does not match the root of its configuration");
    if (!plan.guide.empty()) {
      const GuideMatch m = matchOnGuide(plan.guide, fromQ, previousArc - o.rootTolerance, o.rootTolerance);
      if (m.onGuideAhead) {
        previousArc = std::max(previousArc, m.arc);
      } else if (m.distance > o.rootTolerance) {
        fail(si, "root", "root is " + num(m.distance) + " (weighted) away from the guide path");
      } else {
        fail(si, "root", "root moves backwards along the guide");
      }
    }
    if (i == 0 && rootDistance(fromQ, problem.start) > o.rootTolerance)
      fail(si, "root", "the first state is not at the problem's start");
    if (i + 1 == plan.states.size() && plan.status == PlanStatus::Solved &&
        rootDistance(fromQ, problem.goal) > o.rootTolerance)
      fail(si, "root", "the last state is not at the problem's goal");
  }

  // Supporting surface of one contact: the contact point (and each sole corner) within
  // tolerance of a contact-usable triangle whose normal agrees.
  void support(int si, const PlanContact& c, const Limb& limb) {
    const Vec3 pc = c.placement.translation();
    std::vector<Vec3> points{pc};
    const double hx = 0.5 * limb.soleSize.x(), hy = 0.5 * limb.soleSize.y();
    if (limb.contactType == ContactType::Surface)
      for (int cx : {-1, 1})
        for (int cy : {-1, 1}) points.push_back(c.placement * Vec3(cx * hx, cy * hy, 0));
    NearestPointRequest nreq;
    nreq.maxDistance = o.contactTolerance;
    nreq.surface.up = c.normal;
    nreq.surface.maxAngle = o.normalTolerance * kDeg;
    nreq.filter.contactOnly = true;
    for (std::size_t pi = 0; pi < points.size(); ++pi) {
      NearestPointResult nres;
      const double angle = pi == 0 ? o.normalTolerance : o.supportAngle;
      nreq.surface.maxAngle = angle * kDeg;
      nearestSurfacePoint(scene, points[pi], nreq, nres, query);
      if (!nres.found)
        fail(si, "contact",
             c.limb + (pi == 0 ? ": contact point" : ": sole corner " + std::to_string(pi)) +
                 " is not on a usable scene surface aligned with the normal (within " + num(o.contactTolerance * 1e3) +
                 " mm, " + num(angle) + " deg)");
    }
  }

  // The effector (FK in data) on its contact: its contact point within tolerance of the
  // placement and, for a surface contact, its normal along the contact normal (a point contact
  // constrains the position only).
  void effectorOnPatch(const Limb& limb, const PlanContact& c, const Sink& out) const {
    const Iso3& X_WF = data.X_WF[static_cast<std::size_t>(limb.effectorFrame)];
    const double d = (X_WF * limb.effectorOffset - c.placement.translation()).norm();
    if (d > o.contactTolerance)
      out("contact", c.limb + ": effector is " + num(d * 1e3) + " mm from its contact placement");
    const double a = angleDeg(X_WF.linear() * limb.contactNormal, c.normal);
    if (limb.contactType == ContactType::Surface && a > o.normalTolerance)
      out("contact", c.limb + ": effector normal is " + num(a) + " deg from the contact normal");
  }

  // Contacts: on a usable surface, aligned, matching FK; their equilibrium contact set and the
  // active contacts (for the contact-zone rule) as results.
  void contacts(int si, const PlanState& s, ContactSet& set, std::vector<ActiveContact>& active) {
    for (const PlanContact& c : s.contacts) {
      int k = -1;
      const Limb* limb = findLimb(robot, c.limb, &k);
      if (!limb) {
        fail(si, "contact", "unknown limb '" + c.limb + "'");
        continue;
      }
      bool used = false;
      for (int u : problem.limbs) used |= (u == k);
      if (!used) fail(si, "contact", "limb " + c.limb + " is not one of the problem's limbs");
      effectorOnPatch(*limb, c, toState(si));
      if (angleDeg(c.placement.linear().col(2), c.normal) > o.normalTolerance)
        fail(si, "contact", c.limb + ": contact frame z is not the contact normal");
      if (!(c.friction > 0) || !std::isfinite(c.friction)) fail(si, "contact", c.limb + ": friction must be > 0");
      support(si, c, *limb);
      addToSet(*limb, c, set);
      active.push_back({k, c});
    }
  }

  // Collisions with the scene under the contact-zone rule (docs/contact-generation.md,
  // "Contact acceptance"; checked here pair by pair, independently of the planner's kernel),
  // and self-collisions.
  void collisions(const std::vector<ActiveContact>& active, const Sink& out) {
    for (int g = 0; g < robot.collision.ngeometries(); ++g) {
      const std::string failure = sceneCollision(robot, scene, collision, g, active);
      if (!failure.empty()) out("collision", failure);
    }
    SelfCollisionResult sres;
    selfCollision(model, robot.collision, collision, SelfCollisionRequest{}, sres);
    if (sres.collision)
      out("self-collision",
          robot.collision.geometry(sres.first).name + " collides with " + robot.collision.geometry(sres.second).name);
  }

  // Equilibrium at the COM of the configuration in data, from scratch with CLP, on the
  // contacts last given to lp.setContacts (`set`, which tells whether there is any).
  void equilibrium(const ContactSet& set, const Sink& out) {
    if (set.empty()) {
      out("equilibrium", "no contact: the robot cannot be in static equilibrium");
      return;
    }
    EquilibriumRequest ereq;
    ereq.com = centerOfMass(model, data);
    ereq.mass = model.totalMass();
    ereq.backend = EquilibriumBackend::Clp;
    const EquilibriumResult eres = lp.solve(ereq);
    if (!eres.equilibrium)
      out("equilibrium", std::string("not in static equilibrium (LP ") + toString(eres.status) +
                             ", r = " + num(eres.robustness) + " N)");
    else if (eres.robustness < problem.parameters.robustness - o.equilibriumTolerance)
      out("equilibrium", "robustness r = " + num(eres.robustness) + " N below the threshold " +
                             num(problem.parameters.robustness) + " N");
  }

  // A state's equilibrium: its COM is that of its configuration, and the LP on its contacts.
  void equilibrium(int si, const PlanState& s, const ContactSet& set) {
    if ((centerOfMass(model, data) - s.com).norm() > 1e-6)
      fail(si, "equilibrium", "the state's COM is not the COM of its configuration");
    if (!set.empty()) lp.setContacts(set);
    equilibrium(set, toState(si));
  }

  // Transition from the previous state: at most one contact broken and one created, as the
  // state's broke/made fields say.
  void transition(int si, const PlanState& prev, const PlanState& s) {
    std::set<std::string> broke, made;
    for (const PlanContact& a : prev.contacts) {
      const PlanContact* b = nullptr;
      for (const PlanContact& c : s.contacts)
        if (c.limb == a.limb) b = &c;
      const bool moved = b && ((b->placement.translation() - a.placement.translation()).norm() > o.contactTolerance ||
                               angleDeg(b->normal, a.normal) > o.normalTolerance);
      if (!b || moved) broke.insert(a.limb);
      if (moved) made.insert(a.limb);
    }
    for (const PlanContact& c : s.contacts) {
      bool before = false;
      for (const PlanContact& a : prev.contacts) before |= (a.limb == c.limb);
      if (!before) made.insert(c.limb);
    }
    if (broke.size() > 1 || made.size() > 1)
      fail(si, "transition",
           std::to_string(broke.size()) + " contacts broken and " + std::to_string(made.size()) +
               " created since the previous state (at most one of each)");
    const std::string b = broke.size() == 1 ? *broke.begin() : "";
    const std::string m = made.size() == 1 ? *made.begin() : "";
    if (broke.size() <= 1 && made.size() <= 1 && (b != s.broke || m != s.made))
      fail(si, "transition",
           "broke/made fields (" + (s.broke.empty() ? "-" : s.broke) + "/" + (s.made.empty() ? "-" : s.made) +
               ") disagree with the contacts (" + (b.empty() ? "-" : b) + "/" + (m.empty() ? "-" : m) + ")");
  }

  // Every check of one state, in the report's order.
  void state(std::size_t i) {
    const PlanState& s = plan.states[i];
    const int si = static_cast<int>(i);
    ++report.statesChecked;
    if (s.q.size() != model.nq() || !s.q.allFinite()) {
      fail(
          si, "plan",
          "configuration has " + std::to_string(s.q.size()) + " finite values, expected " + std::to_string(model.nq()));
      return;
    }
    limits(s.q, toState(si));
    forwardKinematics(model, data, s.q);
    collision.update(model, robot.collision, data);
    root(i, s);
    ContactSet set;
    std::vector<ActiveContact> active;
    contacts(si, s, set, active);
    collisions(active, toState(si));
    equilibrium(si, s, set);
    if (i > 0) transition(si, plan.states[i - 1], s);
  }
};

// The checks of the plan's motion (docs/plan-format.md, "acyclic verify"): its structure
// against the states first (transitions, sample ranges, phases, held contacts), then every
// sample with the contacts its phase holds and every step between two consecutive samples.
// Every violation has the check "motion"; the first VerifyReport::kMaxMotionListed are listed.
struct MotionVerifier {
  // A phase as its samples are checked: its held contacts (patches of state contacts_of), the
  // contact zones of the collision test (the held contacts, and the moving limb's own patch
  // during a lift or a landing: it may touch it, carrying no force) and its equilibrium set.
  struct Phase {
    int state = -1;     // the transition's `to` state: the state of the violations
    std::string label;  // "transition 3 -> 4, swing of rleg"
    std::vector<ActiveContact> held, zones;
    ContactSet set;
  };
  static constexpr int kUnowned = -1;      // owner of a sample no phase owns
  static constexpr int kUncheckable = -2;  // owner of a sample whose phase names what is not there

  Verifier& v;
  const Motion& motion;
  const int samples, states;
  std::vector<Phase> phases;
  std::vector<int> owner;        // per sample: index in phases, or kUnowned / kUncheckable
  std::vector<char> wellFormed;  // per sample: nq finite values
  std::vector<double> radius;    // per body: largest distance of its geometry from its origin, -1: none
  RobotData previous;            // kinematics of the previous sample
  int lpPhase = -1;              // the phase whose contacts the LP holds

  explicit MotionVerifier(Verifier& verifier)
      : v(verifier),
        motion(verifier.plan.motion),
        samples(static_cast<int>(motion.q.size())),
        states(static_cast<int>(verifier.plan.states.size())),
        owner(motion.q.size(), kUnowned),
        wellFormed(motion.q.size(), 0),
        radius(static_cast<std::size_t>(verifier.model.njoints()), -1.0),
        previous(verifier.model) {
    for (int g = 0; g < v.robot.collision.ngeometries(); ++g) {
      const RobotGeometry& geo = v.robot.collision.geometry(g);
      double& r = radius[static_cast<std::size_t>(geo.joint)];
      r = std::max(r, 0.0);
      for (const Vec3& p : geo.mesh.vertices) r = std::max(r, (geo.X_JG * p).norm());
    }
  }

  void fail(int state, std::string message) {
    if (++v.report.motionViolations <= VerifyReport::kMaxMotionListed) v.fail(state, "motion", std::move(message));
  }
  bool isState(int s) const { return s >= 0 && s < states; }
  const VecX& q(int k) const { return motion.q[static_cast<std::size_t>(k)]; }
  static std::string name(const TransitionMotion& tm) {
    return "transition " + std::to_string(tm.from) + " -> " + std::to_string(tm.to);
  }
  static std::string name(const MotionPhase& ph) {
    return std::string(toString(ph.kind)) + (ph.limb.empty() ? "" : " of " + ph.limb);
  }
  int stateOf(const TransitionMotion& tm) const { return isState(tm.to) ? tm.to : -1; }
  // "sample 57 (t = 2.28 s, transition 3 -> 4, swing of rleg)"
  std::string where(int k) const {
    const int ph = owner[static_cast<std::size_t>(k)];
    return "sample " + std::to_string(k) + " (t = " + num(k * motion.dt, "%.2f") + " s" +
           (ph >= 0 ? ", " + phases[static_cast<std::size_t>(ph)].label : std::string()) + ")";
  }

  // Every sample: the robot's nq values, all finite.
  void sampleShapes() {
    for (int k = 0; k < samples; ++k) {
      const bool sized = q(k).size() == v.model.nq();
      wellFormed[static_cast<std::size_t>(k)] = sized && q(k).allFinite();
      if (!sized)
        fail(-1, "sample " + std::to_string(k) + " has " + std::to_string(q(k).size()) + " values, expected " +
                     std::to_string(v.model.nq()));
      else if (!q(k).allFinite())
        fail(-1, "sample " + std::to_string(k) + " has a value that is not finite");
    }
  }

  // Sample k (the transition's `which` sample) is state s's configuration, 1e-6 per entry.
  void sameAs(const TransitionMotion& tm, int k, const char* which, int s) {
    const VecX& qs = v.plan.states[static_cast<std::size_t>(s)].q;
    if (!wellFormed[static_cast<std::size_t>(k)] || qs.size() != q(k).size()) return;  // reported already
    Eigen::Index i = 0;
    const double d = (q(k) - qs).cwiseAbs().maxCoeff(&i);
    if (d > 1e-6)
      fail(stateOf(tm), name(tm) + ": its " + which + " sample " + std::to_string(k) + " is not state " +
                            std::to_string(s) + "'s configuration (" + v.model.qName(static_cast<int>(i)) +
                            " differs by " + num(d) + ")");
  }

  // The contact of `limb` in state s appended to `out`; false (reported) when s has none.
  bool contactOf(const std::string& limb, int s, std::vector<ActiveContact>& out, int state, const std::string& where,
                 const char* role) {
    int k = -1;
    if (!findLimb(v.robot, limb, &k)) {
      fail(state, where + ": " + role + " '" + quoteCapped(limb, 100) + "' is not a limb of the robot");
      return false;
    }
    for (const PlanContact& c : v.plan.states[static_cast<std::size_t>(s)].contacts)
      if (c.limb == limb) {
        out.push_back({k, c});
        return true;
      }
    fail(state, where + ": " + role + " " + limb + " is not a contact of state " + std::to_string(s));
    return false;
  }

  // A phase's held contacts, zones and contact set: its index in phases, or kUncheckable
  // (reported) when it names a state or a contact that is not there.
  int resolve(const TransitionMotion& tm, const MotionPhase& ph) {
    Phase out;
    out.state = stateOf(tm);
    out.label = name(tm) + ", " + name(ph);
    if ((ph.contactsOf != tm.from && ph.contactsOf != tm.to) || !isState(ph.contactsOf)) {
      fail(out.state, out.label + ": contacts_of " + std::to_string(ph.contactsOf) +
                          " is neither the transition's from nor its to state");
      return kUncheckable;
    }
    bool ok = true;
    for (const std::string& limb : ph.held)
      ok &= contactOf(limb, ph.contactsOf, out.held, out.state, out.label, "held limb");
    out.zones = out.held;
    if (ph.kind == MotionPhaseKind::Lift || ph.kind == MotionPhaseKind::Land)
      ok &= contactOf(ph.limb, ph.kind == MotionPhaseKind::Lift ? tm.from : tm.to, out.zones, out.state, out.label,
                      "moving limb");
    if (!ok) return kUncheckable;
    for (const ActiveContact& a : out.held)
      addToSet(v.robot.limbs[static_cast<std::size_t>(a.limb)], a.contact, out.set);
    phases.push_back(std::move(out));
    return static_cast<int>(phases.size()) - 1;
  }

  // The phases of transition t: in order, covering [begin, end), each given its samples (the
  // last phase of the last transition also the motion's final sample).
  void phasesOf(std::size_t t) {
    const TransitionMotion& tm = motion.transitions[t];
    const bool known = isState(tm.from) && isState(tm.to);  // else reported by the caller
    const bool lastTransition = t + 1 == motion.transitions.size();
    int cursor = tm.begin;
    for (std::size_t p = 0; p < tm.phases.size(); ++p) {
      const MotionPhase& ph = tm.phases[p];
      if (ph.begin != cursor || ph.end < ph.begin || ph.end > tm.end) {
        fail(stateOf(tm), name(tm) + ": phase " + std::to_string(p) + " (" + name(ph) + ") owns samples [" +
                              std::to_string(ph.begin) + ", " + std::to_string(ph.end) + "), expected [" +
                              std::to_string(cursor) + ", ...) within [" + std::to_string(tm.begin) + ", " +
                              std::to_string(tm.end) + ")");
        return;
      }
      cursor = ph.end;
      const int index = known ? resolve(tm, ph) : kUncheckable;
      const bool final = lastTransition && p + 1 == tm.phases.size() && ph.end == samples - 1;
      for (int k = ph.begin; k < ph.end + (final ? 1 : 0); ++k) owner[static_cast<std::size_t>(k)] = index;
    }
    if (cursor != tm.end)
      fail(stateOf(tm), name(tm) + ": its phases cover samples [" + std::to_string(tm.begin) + ", " +
                            std::to_string(cursor) + "), not [" + std::to_string(tm.begin) + ", " +
                            std::to_string(tm.end) + ")");
  }

  // One transition: the states it joins, its sample range (contiguous with the previous
  // transition's), its boundary samples equal to the states' configurations, its phases.
  void transition(std::size_t t) {
    const TransitionMotion& tm = motion.transitions[t];
    const int ti = static_cast<int>(t);
    if (tm.from != ti || tm.to != ti + 1)
      fail(-1, "transition " + std::to_string(t) + " is " + std::to_string(tm.from) + " -> " + std::to_string(tm.to) +
                   ", expected " + std::to_string(t) + " -> " + std::to_string(t + 1));
    if (!(tm.begin >= 0 && tm.begin < tm.end && tm.end < samples)) {
      fail(stateOf(tm), name(tm) + ": samples [" + std::to_string(tm.begin) + ", " + std::to_string(tm.end) +
                            "] are not a range of the motion's " + std::to_string(samples) + " samples");
      return;
    }
    const int previousEnd = t == 0 ? 0 : motion.transitions[t - 1].end;
    if (tm.begin != previousEnd)
      fail(stateOf(tm), name(tm) + " begins at sample " + std::to_string(tm.begin) + ", expected " +
                            std::to_string(previousEnd) +
                            (t == 0 ? " (the motion's first)" : " (where the previous transition ends)"));
    if (t + 1 == motion.transitions.size() && tm.end != samples - 1)
      fail(stateOf(tm), name(tm) + ", the last, ends at sample " + std::to_string(tm.end) +
                            ", not at the motion's last (" + std::to_string(samples - 1) + ")");
    if (isState(tm.from)) sameAs(tm, tm.begin, "first", tm.from);
    if (isState(tm.to)) sameAs(tm, tm.end, "last", tm.to);
    phasesOf(t);
  }

  // The transitions: one per pair of consecutive states (at most that many for a plan that is
  // not solved); a motion without any is the single state's configuration.
  void structure() {
    if (!(motion.dt > 0) || !std::isfinite(motion.dt))
      fail(-1, "time step dt = " + num(motion.dt) + " s, expected a finite dt > 0");
    const int n = static_cast<int>(motion.transitions.size());
    const bool solved = v.plan.status == PlanStatus::Solved;
    if (solved ? n != states - 1 : n > states - 1)
      fail(-1, "the motion has " + std::to_string(n) + " transitions for " + std::to_string(states) +
                   " states, expected " + std::to_string(states - 1) + " (one per pair of consecutive states)");
    if (n == 0 && states == 1 && samples == 1) {
      TransitionMotion alone;
      alone.to = 0;
      sameAs(alone, 0, "only", 0);
      owner[0] = kUncheckable;  // state 0 itself, checked as a state
    }
    for (std::size_t t = 0; t < motion.transitions.size(); ++t) transition(t);
    for (int k = 0; k < samples;) {  // samples no phase owns, one line per run
      int e = k;
      while (e < samples && owner[static_cast<std::size_t>(e)] == kUnowned) ++e;
      if (e > k)
        fail(-1, (e == k + 1 ? "sample " + std::to_string(k) + " is"
                             : "samples " + std::to_string(k) + ".." + std::to_string(e - 1) + " are") +
                     " owned by no phase");
      k = std::max(e, k + 1);
    }
  }

  // Sample k (kinematics in v.data) with the contacts its phase holds: every held effector on
  // its patch, collisions under the contact zones, self-collision, equilibrium on the held
  // contacts.
  void held(int ph, const Verifier::Sink& out) {
    const Phase& p = phases[static_cast<std::size_t>(ph)];
    for (const ActiveContact& a : p.held)
      v.effectorOnPatch(v.robot.limbs[static_cast<std::size_t>(a.limb)], a.contact, out);
    v.collision.update(v.model, v.robot.collision, v.data);
    v.collisions(p.zones, out);
    if (lpPhase != ph && !p.set.empty()) {
      v.lp.setContacts(p.set);
      lpPhase = ph;
    }
    v.equilibrium(p.set, out);
  }

  // From the previous sample (kinematics in `previous`) to this one (in v.data): no point of
  // the collision geometry moves more than motionStep (per body |o1 - o0| + angle r_b), no
  // joint faster than its velocity limit.
  void step(int k, const Verifier::Sink& out) {
    double worst = 0;
    int body = -1;
    for (std::size_t j = 0; j < radius.size(); ++j) {
      if (radius[j] < 0) continue;
      const Iso3 &a = previous.X_WJ[j], &b = v.data.X_WJ[j];
      const double d =
          (b.translation() - a.translation()).norm() + Quat(a.linear()).angularDistance(Quat(b.linear())) * radius[j];
      if (d > worst) worst = d, body = static_cast<int>(j);
    }
    if (worst > v.o.motionStep && body >= 0) {
      const int frame = v.model.joint(body).childFrame;
      out("step", "a point of " + (frame >= 0 ? "link " + v.model.frame(frame).name : v.model.joint(body).name) +
                      " moves up to " + num(worst * 100, "%.2f") + " cm from sample " + std::to_string(k - 1) +
                      " (at most " + num(v.o.motionStep * 100, "%.2f") + " cm)");
    }
    if (!(motion.dt > 0) || !std::isfinite(motion.dt)) return;
    for (int j = 1; j < v.model.njoints(); ++j) {
      const Joint& jt = v.model.joint(j);
      if (jt.nq != 1 || !std::isfinite(jt.velocityLimit)) continue;
      const double speed = std::abs(q(k)[jt.idxQ] - q(k - 1)[jt.idxQ]) / motion.dt;
      const char* unit = jt.type == JointType::Prismatic ? " m/s" : " rad/s";
      if (speed > jt.velocityLimit * (1 + 1e-9))
        out("velocity", "joint " + jt.name + " moves at " + num(speed) + unit + " from sample " +
                            std::to_string(k - 1) + ", above its limit " + num(jt.velocityLimit) + unit);
    }
  }

  // Every sample: one FK, its checks, the step from the previous one.
  void sampleChecks() {
    bool havePrevious = false;
    for (int k = 0; k < samples; ++k) {
      if (!wellFormed[static_cast<std::size_t>(k)]) {
        havePrevious = false;
        continue;
      }
      const int ph = owner[static_cast<std::size_t>(k)];
      const int state = ph >= 0 ? phases[static_cast<std::size_t>(ph)].state : -1;
      const Verifier::Sink out = [&](const char* check, std::string message) {
        fail(state, where(k) + ": " + check + ": " + message);
      };
      forwardKinematics(v.model, v.data, q(k));
      v.limits(q(k), out);
      if (ph >= 0) held(ph, out);
      if (havePrevious) step(k, out);
      std::swap(v.data, previous);
      havePrevious = true;
    }
  }

  void run() {
    v.report.motionSamples = samples;
    v.report.motionDuration = motion.duration();
    sampleShapes();
    structure();
    sampleChecks();
    const int unlisted = v.report.motionViolations - VerifyReport::kMaxMotionListed;
    if (unlisted > 0)
      v.fail(-1, "motion",
             std::to_string(unlisted) + " more motion violation" + (unlisted > 1 ? "s" : "") + " (the first " +
                 std::to_string(VerifyReport::kMaxMotionListed) + " are listed)");
  }
};

}  // namespace

VerifyReport verifyPlan(const Problem& problem, const Plan& plan, const VerifyOptions& o) {
  const RobotModel& model = problem.robot->model;
  VerifyReport report;
  if (!plan.robot.empty() && plan.robot != model.name())
    throw InputError(plan.problemFile, "robot", "plan is for robot '" + plan.robot + "', not " + model.name());
  if (plan.states.empty()) {
    report.violations.push_back({-1, "plan", "the plan has no state"});
    return report;
  }
  checkReferences(problem, plan, report);
  Verifier v(problem, plan, o, report);
  for (std::size_t i = 0; i < plan.states.size(); ++i) v.state(i);
  if (!plan.motion.q.empty() || !plan.motion.transitions.empty()) MotionVerifier(v).run();
  return report;
}

}  // namespace acyclic
