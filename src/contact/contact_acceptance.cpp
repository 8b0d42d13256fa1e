#include "acyclic/contact/contact_acceptance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "acyclic/reachability/limb_self_collision.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/self_collision.hpp"
#include "acyclic/scene/robot_scene.hpp"
#include "acyclic/scene/scene_query.hpp"
#include "reachability/convex_gjk.hpp"

namespace acyclic {

void addToContactSet(const LimbContact& c, ContactSet& set) {
  if (c.type == ContactType::Surface) {
    set.addSurface(c.X_WC, c.halfSize.x(), c.halfSize.y(), c.mu);
  } else {
    set.addPoint(c.X_WC.translation(), c.X_WC.linear().col(2), c.mu);
  }
}

const char* toString(ContactStatus s) {
  switch (s) {
    case ContactStatus::Success:
      return "success";
    case ContactStatus::NoCandidates:
      return "no_candidates";
    case ContactStatus::Kinematic:
      return "kinematic";
    case ContactStatus::Unsupported:
      return "unsupported";
    case ContactStatus::Collision:
      return "collision";
    case ContactStatus::Equilibrium:
      return "equilibrium";
  }
  return "?";
}

double outsideContactZone(const Limb& limb, const LimbContact& c, const Vec3& p_W) {
  const double m = limb.zoneMargin;
  if (c.type == ContactType::Surface) {
    const Vec3 p = c.X_WC.inverse() * p_W;
    const Vec3 half(c.halfSize.x() + m, c.halfSize.y() + m, m);
    return (p.cwiseAbs() - half).cwiseMax(0.0).norm();
  }
  return std::max(0.0, (p_W - c.position()).norm() - (limb.contactRadius + m));
}

namespace {
std::string acceptanceFmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}
std::string acceptancePoint(const Vec3& p) {
  return "(" + acceptanceFmt("%.3f", p.x()) + ", " + acceptanceFmt("%.3f", p.y()) + ", " +
         acceptanceFmt("%.3f", p.z()) + ")";
}
std::string acceptanceGeometryName(const RobotDescription& robot, int g) {
  if (g < 0 || g >= robot.collision.ngeometries()) return "?";
  const RobotGeometry& geo = robot.collision.geometry(g);
  const std::string& link = robot.model.frame(geo.frame).name;
  return geo.name.rfind(link, 0) == 0 ? geo.name : geo.name + " (" + link + ")";
}
}  // namespace

std::string describe(const RobotDescription& robot, const Scene& scene, const Rejection& r) {
  std::string out = toString(r.status);
  switch (r.status) {
    case ContactStatus::Success:
    case ContactStatus::NoCandidates:
      break;
    case ContactStatus::Kinematic:
      if (r.normalDeviation >= 0) {
        out += ": contact normal " + acceptanceFmt("%.0f", r.normalDeviation * 180 / 3.14159265358979323846) +
               " deg from the surface normal";
      } else {
        out += ": IK residual " + acceptanceFmt("%.2g", r.positionError * 1e3) + " mm, " +
               acceptanceFmt("%.2g", r.angleError * 180 / 3.14159265358979323846) + " deg";
        if (r.limitJoint > 0) out += ", joint " + robot.model.joint(r.limitJoint).name + " at its limit";
      }
      break;
    case ContactStatus::Unsupported:
      out += ": sole corner " + std::to_string(r.corner) + " not on a surface aligned with the contact";
      break;
    case ContactStatus::Collision:
      out += ": " + acceptanceGeometryName(robot, r.geometry);
      if (r.otherGeometry >= 0) {
        out += " with " + acceptanceGeometryName(robot, r.otherGeometry) + " (self-collision)";
      } else {
        const std::string name = r.obstacle >= 0 && static_cast<std::size_t>(r.obstacle) < scene.size()
                                     ? scene.obstacle(static_cast<std::size_t>(r.obstacle)).name()
                                     : std::string("?");
        out += " with '" + name + "' triangle " + std::to_string(r.triangle);
        if (r.zoneLimb >= 0)
          out += " at " + acceptancePoint(r.point) + ", " + acceptanceFmt("%.1f", r.outside * 100) + " cm outside " +
                 robot.limbs[static_cast<std::size_t>(r.zoneLimb)].name + "'s contact zone";
      }
      break;
    case ContactStatus::Equilibrium:
      // Not "equilibrium: ...": the planner's messages say "no contact" / "not in robust static
      // equilibrium" in words.
      if (r.noContact)
        out = "no contact";
      else if (!r.feasible)
        out = "not in robust static equilibrium (no equilibrium at all; threshold r >= " +
              acceptanceFmt("%.3g", r.threshold) + " N)";
      else
        out = "not in robust static equilibrium (r = " + acceptanceFmt("%.3g", r.robustness) + " N, threshold " +
              acceptanceFmt("%.3g", r.threshold) + " N)";
      break;
  }
  return out;
}

// Named, not anonymous: ContactAcceptance::Scratch (external linkage) holds them.
namespace detail {
// The contact zones that apply to one geometry: those of its limbs in contact (a point is
// acceptable when inside any of them).
struct ZoneRegion final : ContactRegion {
  const RobotDescription* robot = nullptr;
  std::vector<const LimbContact*> zones;

  double outside(const Vec3& p_W) const override {
    double best;
    nearest(p_W, best);
    return best;
  }
  bool containsBall(const Vec3& centre_W, double radius) const override {
    for (const LimbContact* c : zones) {
      const Limb& limb = robot->limbs[static_cast<std::size_t>(c->limb)];
      const double m = limb.zoneMargin;
      if (c->type == ContactType::Surface) {
        const Vec3 p = c->X_WC.inverse() * centre_W;
        if (std::abs(p.x()) + radius <= c->halfSize.x() + m && std::abs(p.y()) + radius <= c->halfSize.y() + m &&
            std::abs(p.z()) + radius <= m)
          return true;
      } else if ((centre_W - c->position()).norm() + radius <= limb.contactRadius + m) {
        return true;
      }
    }
    return false;
  }
  // The limb whose zone is nearest to p_W, and the distance outside it (0 inside).
  int nearest(const Vec3& p_W, double& best) const {
    best = std::numeric_limits<double>::infinity();
    int limb = -1;
    for (const LimbContact* c : zones) {
      const double o = outsideContactZone(robot->limbs[static_cast<std::size_t>(c->limb)], *c, p_W);
      if (o < best) best = o, limb = c->limb;
    }
    return limb;
  }
};

// Self-collision pairs proved apart by GJK on the two geometries' convex hulls (the shared
// SamplingHullCache; each hull taken on first use: a warm run tests few pairs closely enough to
// need one). Hulls contain their meshes, so a proof is the exact test's answer.
struct HullPrefilter final : SelfCollisionPrefilter {
  const SamplingHullCache* hulls = nullptr;  // not null when in use
  std::vector<const ConvexSupport*> supports;
  std::vector<char> known;
  std::vector<int> hints;  // per pair, both sides' last support vertices

  const ConvexSupport* support(std::size_t g) {
    if (!known[g]) {
      known[g] = 1;
      supports[g] = hulls->get(static_cast<int>(g)).support.get();
    }
    return supports[g];
  }
  bool apart(std::size_t pair, const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) override {
    const auto [ia, ib] = (*pairs)[pair];
    const ConvexSupport* sa = support(static_cast<std::size_t>(ia));
    const ConvexSupport* sb = sa ? support(static_cast<std::size_t>(ib)) : nullptr;
    return sa && sb &&
           !gjkMayIntersect(*sa, a.getTransform(), hints[2 * pair], *sb, b.getTransform(), hints[2 * pair + 1]);
  }
  const std::vector<std::pair<int, int>>* pairs = nullptr;  // the model's self-collision pairs
};
}  // namespace detail

struct ContactAcceptance::Scratch {
  Scratch(const RobotDescription& d, int generators) : data(d.model), cdata(d.collision), cs(generators) {}
  RobotData data;
  RobotCollisionData cdata;
  SceneQueryData sq;
  ContactSet cs;
  StaticEquilibrium eq;
  std::vector<std::vector<int>> limbGeoms;  // per limb, sorted
  std::vector<std::vector<int>> geomLimbs;  // per geometry: the limbs whose zone it obeys
  std::vector<int> plain, zoned;            // scratch: geometries of a query, split
  std::vector<int> one;
  RobotSceneRequest plainReq,
      nonContactReq;  // nonContactReq: mask of the non-contact obstacles, empty if none
  ContactOutsideRequest zoneReq;
  detail::ZoneRegion region;
  SceneHit zoneHit;
  RobotSceneResult res;
  NearestPointRequest npreq;
  NearestPointResult npres;
  SelfCollisionRequest sreq;
  SelfCollisionResult sres;
  detail::HullPrefilter prefilter;
};

ContactAcceptance::ContactAcceptance(const RobotDescription& d, const Scene& scene, const AcceptanceParameters& p)
    : robot_(&d), scene_(&scene), parameters_(p), s_(std::make_unique<Scratch>(d, p.generatorsPerContact)) {
  Scratch& s = *s_;
  s.geomLimbs.resize(static_cast<std::size_t>(d.collision.ngeometries()));
  for (std::size_t k = 0; k < d.limbs.size(); ++k) {
    const Limb& limb = d.limbs[k];
    std::vector<int> g = d.collision.geometriesOfJoints(d.model.subtree(limb.rootJoint));
    for (int f : limb.contactFrames) {
      const std::vector<int> extra = d.collision.geometriesOfFrame(f);
      g.insert(g.end(), extra.begin(), extra.end());
    }
    std::sort(g.begin(), g.end());
    g.erase(std::unique(g.begin(), g.end()), g.end());
    for (int i : g) s.geomLimbs[static_cast<std::size_t>(i)].push_back(static_cast<int>(k));
    s.limbGeoms.push_back(std::move(g));
  }
  s.zoneReq.maxContacts = static_cast<std::size_t>(std::max(1, p.maxZoneContacts));
  s.zoneReq.filter.contactOnly = true;
  s.region.robot = &d;
  s.region.zones.reserve(d.limbs.size());
  s.npreq.filter.contactOnly = true;
  s.npreq.maxDistance = p.supportTolerance;
  std::vector<bool> nonContact(scene.size(), false);
  bool any = false;
  for (std::size_t i = 0; i < scene.size(); ++i) any |= (nonContact[i] = !scene.obstacle(i).contact());
  if (any) s.nonContactReq.collision.filter.mask = std::move(nonContact);
  s.plain.reserve(s.geomLimbs.size());
  if (const SamplingHullCache* hulls = hullsFor(p.hulls, d)) {
    detail::HullPrefilter& f = s.prefilter;
    f.hulls = hulls;
    f.pairs = &d.collision.selfCollisionPairs();
    f.supports.assign(static_cast<std::size_t>(d.collision.ngeometries()), nullptr);
    f.known.assign(static_cast<std::size_t>(d.collision.ngeometries()), 0);
    f.hints.assign(2 * f.pairs->size(), 0);
    s.sreq.prefilter = &f;
  }
  s.zoned.reserve(s.geomLimbs.size());
}

ContactAcceptance::~ContactAcceptance() = default;
ContactAcceptance::ContactAcceptance(ContactAcceptance&&) noexcept = default;

void ContactAcceptance::setConfiguration(const VecX& q) {
  forwardKinematics(robot_->model, s_->data, q);
  s_->cdata.update(robot_->model, robot_->collision, s_->data);
}

const RobotData& ContactAcceptance::kinematics() const { return s_->data; }

Vec3 ContactAcceptance::centerOfMass() { return acyclic::centerOfMass(robot_->model, s_->data); }

const std::vector<int>& ContactAcceptance::limbGeometries(int limb) const {
  return s_->limbGeoms.at(static_cast<std::size_t>(limb));
}

bool ContactAcceptance::supported(const LimbContact& c, Rejection& why) {
  if (c.type != ContactType::Surface) return true;
  Scratch& s = *s_;
  const double cosMax = std::cos(parameters_.supportAngle);
  const Vec3 n = c.normal();
  for (int k = 0; k < 4; ++k) {
    const Vec3 corner = c.X_WC * Vec3((k & 1 ? 1 : -1) * c.halfSize.x(), (k & 2 ? 1 : -1) * c.halfSize.y(), 0.0);
    if (!nearestSurfacePoint(*scene_, corner, s.npreq, s.npres, s.sq) || s.npres.normal.dot(n) < cosMax) {
      why = Rejection();
      why.status = ContactStatus::Unsupported;
      why.corner = k;
      return false;
    }
  }
  return true;
}

bool ContactAcceptance::collisionFree(const std::vector<int>* geometries, const std::vector<LimbContact>& contacts,
                                      Rejection& why) {
  Scratch& s = *s_;
  const RobotDescription& d = *robot_;
  s.sreq.geometries = geometries;
  selfCollision(d.model, d.collision, s.cdata, s.sreq, s.sres);
  if (s.sres.collision) {
    why = Rejection();
    why.status = ContactStatus::Collision;
    why.geometry = s.sres.first;
    why.otherGeometry = s.sres.second;
    return false;
  }
  // Split the geometries: those of a limb in contact obey its zone, the rest touch nothing.
  s.plain.clear();
  s.zoned.clear();
  auto classify = [&](int g) {
    bool zone = false;
    for (int k : s.geomLimbs[static_cast<std::size_t>(g)])
      for (const LimbContact& c : contacts) zone = zone || c.limb == k;
    (zone ? s.zoned : s.plain).push_back(g);
  };
  if (geometries) {
    for (int g : *geometries) classify(g);
  } else {
    for (int g = 0; g < d.collision.ngeometries(); ++g) classify(g);
  }
  if (!s.plain.empty()) {
    s.plainReq.geometries = &s.plain;
    if (collideRobot(*scene_, d.collision, s.cdata, s.plainReq, s.res, s.sq)) {
      why = Rejection();
      why.status = ContactStatus::Collision;
      why.geometry = s.res.geometry;
      why.obstacle = s.res.obstacle;
      why.triangle = s.res.triangle;
      return false;
    }
  }
  for (int g : s.zoned) {
    s.one.assign(1, g);
    // Contact surfaces: every point where g touches one inside the zone of one of g's limbs in
    // contact.
    s.region.zones.clear();
    for (int k : s.geomLimbs[static_cast<std::size_t>(g)])
      for (const LimbContact& c : contacts)
        if (c.limb == k) s.region.zones.push_back(&c);
    double outside = 0;
    if (firstContactOutside(*scene_, s.cdata.objects[static_cast<std::size_t>(g)], s.zoneReq, s.region, s.zoneHit,
                            outside, s.sq)) {
      why = Rejection();
      why.status = ContactStatus::Collision;
      why.geometry = g;
      why.obstacle = s.zoneHit.obstacle;
      why.triangle = s.zoneHit.triangle;
      why.point = s.zoneHit.point;
      double gap;
      why.zoneLimb = s.region.nearest(s.zoneHit.point, gap);
      why.outside = outside;
      return false;
    }
    // Obstacles that are not contact surfaces: nothing may touch them.
    if (!s.nonContactReq.collision.filter.mask.empty()) {
      s.nonContactReq.geometries = &s.one;
      if (collideRobot(*scene_, d.collision, s.cdata, s.nonContactReq, s.res, s.sq)) {
        why = Rejection();
        why.status = ContactStatus::Collision;
        why.geometry = g;
        why.obstacle = s.res.obstacle;
        why.triangle = s.res.triangle;
        return false;
      }
    }
  }
  return true;
}

bool ContactAcceptance::inEquilibrium(const std::vector<LimbContact>& contacts, Rejection& why,
                                      EquilibriumResult& result) {
  Scratch& s = *s_;
  const RobotModel& model = robot_->model;
  if (contacts.empty()) {
    why = Rejection();
    why.status = ContactStatus::Equilibrium;
    why.noContact = true;
    why.threshold = parameters_.robustnessThreshold;
    result = EquilibriumResult();
    return false;
  }
  s.cs.clear();
  for (const LimbContact& c : contacts) addToContactSet(c, s.cs);
  s.eq.setContacts(s.cs);
  EquilibriumRequest er;
  er.com = acyclic::centerOfMass(model, s.data);
  er.mass = model.totalMass();
  er.backend = parameters_.backend;
  s.eq.solve(er, result);
  if (!robustEnough(result, parameters_.robustnessThreshold)) {
    why = Rejection();
    why.status = ContactStatus::Equilibrium;
    why.feasible = result.equilibrium;
    why.robustness = result.robustness;
    why.threshold = parameters_.robustnessThreshold;
    return false;
  }
  return true;
}

}  // namespace acyclic
