#include "acyclic/reachability/reachability_checker.hpp"

#include <cmath>
#include <limits>

#include "acyclic/core/error.hpp"

namespace acyclic {

namespace {
// More hits than any limb volume can overlap: the exhaustive second pass of limbTest().
constexpr std::size_t kAllHits = std::numeric_limits<int>::max();

fcl::Transform3d toFcl(const Iso3& X) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.linear() = X.linear();
  T.translation() = X.translation();
  return T;
}
}  // namespace

std::string ReachabilityResult::reason() const {
  if (valid) return "valid";
  if (trunkCollision) return "trunk collision";
  if (requiredLimbFailed >= 0)
    return "required limb " + std::to_string(requiredLimbFailed) + " touches no usable surface";
  return "no limb touches a usable surface";
}

std::vector<int> ReachabilityResult::limbsTouchingNothing() const {
  std::vector<int> out;
  for (std::size_t k = 0; k < limbTested.size(); ++k) {
    if (limbTested[k] && !limbTouches[k]) out.push_back(static_cast<int>(k));
  }
  return out;
}

ReachabilityChecker::ReachabilityChecker(const ReachabilityVolumes& volumes, const Scene& scene)
    : volumes_(volumes), scene_(scene) {
  for (const auto& b : volumes_.trunk().boxes) {
    auto box = std::make_shared<fcl::Boxd>(b.size);
    boxes_.push_back(box);
    boxObjects_.push_back(std::make_unique<fcl::CollisionObjectd>(box));
  }
  for (const auto& l : volumes_.limbs()) {
    auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
    for (const auto& v : l.rom.mesh.vertices) vertices->push_back(v);
    auto faces = std::make_shared<std::vector<int>>();
    for (const auto& t : l.rom.mesh.triangles) {
      faces->push_back(3);
      for (int i = 0; i < 3; ++i) faces->push_back(t[i]);
    }
    auto convex = std::make_shared<fcl::Convexd>(vertices, l.rom.faceCount(), faces);
    convex->computeLocalAABB();
    limbObjects_.push_back(std::make_unique<fcl::CollisionObjectd>(convex));
  }
  filters_.resize(volumes_.limbs().size());
  trunkRequest_.maxContacts = 1;
  collisionResult_.hits.reserve(1024);
  setScale(1.0);
}

ReachabilityChecker::~ReachabilityChecker() = default;

void ReachabilityChecker::refresh() {
  for (auto& f : filters_) f.built = false;
}

void ReachabilityChecker::setScale(double s) {
  if (s == scale_) return;
  if (!(s > 0) || !std::isfinite(s)) {
    throw InputError("", "scale", "expected a finite trunk scale s > 0, got " + std::to_string(s));
  }
  const auto& boxes = volumes_.trunk().boxes;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    boxes_[i]->side = s * boxes[i].size;
    boxes_[i]->computeLocalAABB();
  }
  scale_ = s;
}

void ReachabilityChecker::updateFilter(int limb, const SurfaceFilter& filter) {
  auto& c = filters_[static_cast<std::size_t>(limb)];
  const std::size_t n = scene_.size();
  c.filter = filter;
  c.obstacles.contactOnly = true;
  c.obstacles.mask.assign(n, false);
  c.allAccepted.assign(n, 0);
  c.accepted.resize(n);
  const Vec3 up = filter.up.normalized();
  const double cosMax = std::cos(filter.maxAngle);
  const bool any = filter.maxAngle >= 3.14159265358979323846;
  for (std::size_t o = 0; o < n; ++o) {
    const Obstacle& ob = scene_.obstacle(o);
    const auto& normals = ob.worldNormals();
    auto& acc = c.accepted[o];
    acc.assign(normals.size(), 0);
    std::size_t count = 0;
    for (std::size_t t = 0; t < normals.size(); ++t) {
      acc[t] = any || normals[t].dot(up) >= cosMax;
      count += acc[t];
    }
    c.obstacles.mask[o] = ob.contact() && count > 0;
    c.allAccepted[o] = count == normals.size();
  }
  c.built = true;
}

bool ReachabilityChecker::limbTest(int limb, const Iso3& X_WR, const RootConfiguration& q0, const SurfaceFilter& filter,
                                   int& obstacle, int& triangle) {
  auto& cache = filters_[static_cast<std::size_t>(limb)];
  if (!cache.built || cache.filter != filter) updateFilter(limb, filter);
  const LimbVolume& v = volumes_.limbs()[static_cast<std::size_t>(limb)];
  auto& object = *limbObjects_[static_cast<std::size_t>(limb)];
  object.setTransform(toFcl(X_WR * v.limbRootInRoot(q0.extraJoints)));
  object.computeAABB();
  limbRequest_.filter.contactOnly = true;
  // The obstacle mask lives in the cache; swap it in instead of copying (no allocation).
  limbRequest_.filter.mask.swap(cache.obstacles.mask);
  auto& r = collisionResult_;
  limbRequest_.maxContacts = 1;
  r.clear();
  bool found = false;
  if (collide(scene_, object, limbRequest_, r, data_)) {
    const auto o = static_cast<std::size_t>(r.obstacle);
    if (cache.allAccepted[o] || cache.accepted[o][static_cast<std::size_t>(r.triangle)]) {
      obstacle = r.obstacle, triangle = r.triangle, found = true;
    } else {
      // The first triangle hit is not usable by this limb: look at every triangle touched.
      limbRequest_.maxContacts = kAllHits;
      r.clear();
      collide(scene_, object, limbRequest_, r, data_);
      for (const auto& h : r.hits) {
        if (cache.accepted[static_cast<std::size_t>(h.obstacle)][static_cast<std::size_t>(h.triangle)]) {
          obstacle = h.obstacle, triangle = h.triangle, found = true;
          break;
        }
      }
    }
  }
  limbRequest_.filter.mask.swap(cache.obstacles.mask);
  return found;
}

bool ReachabilityChecker::trunkFree(const RootConfiguration& q0, double scale) {
  setScale(scale);
  const Iso3 X_WR = q0.placement();
  const auto& boxes = volumes_.trunk().boxes;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    auto& object = *boxObjects_[i];
    object.setTransform(toFcl(X_WR * boxes[i].X_RB));
    object.computeAABB();
    collisionResult_.clear();
    if (collide(scene_, object, trunkRequest_, collisionResult_, data_)) return false;
  }
  return true;
}

bool ReachabilityChecker::limbTouches(int limb, const RootConfiguration& q0, const SurfaceFilter& filter) {
  int o = -1, t = -1;
  return limbTest(limb, q0.placement(), q0, filter, o, t);
}

bool ReachabilityChecker::check(const RootConfiguration& q0, const ReachabilityRequest& request,
                                ReachabilityResult& result) {
  ++checks_;
  const int n = volumes_.limbCount();
  if (q0.extraJoints.size() != volumes_.extraJointCount()) {
    throw InputError("", "extra_root_joints",
                     "expected " + std::to_string(volumes_.extraJointCount()) + " extra root joint values, got " +
                         std::to_string(q0.extraJoints.size()));
  }
  for (int k : request.requiredLimbs) {
    if (k < 0 || k >= n) throw InputError("", "required_limbs", "limb index " + std::to_string(k) + " out of range");
  }
  setScale(request.scale);
  result.valid = false;
  result.trunkCollision = false;
  result.trunkBox = result.trunkObstacle = result.requiredLimbFailed = -1;
  result.limbTouches.assign(static_cast<std::size_t>(n), 0);
  result.limbTested.assign(static_cast<std::size_t>(n), 0);
  result.limbObstacle.assign(static_cast<std::size_t>(n), -1);
  result.limbTriangle.assign(static_cast<std::size_t>(n), -1);

  const Iso3 X_WR = q0.placement();
  const auto& boxes = volumes_.trunk().boxes;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    auto& object = *boxObjects_[i];
    object.setTransform(toFcl(X_WR * boxes[i].X_RB));
    object.computeAABB();
    collisionResult_.clear();
    if (collide(scene_, object, trunkRequest_, collisionResult_, data_)) {
      result.trunkCollision = true;
      result.trunkBox = static_cast<int>(i);
      result.trunkObstacle = collisionResult_.obstacle;
      break;
    }
  }
  if (result.trunkCollision && !request.exhaustive) return false;

  static const SurfaceFilter kAny;
  auto test = [&](int k) {
    const SurfaceFilter& f =
        static_cast<std::size_t>(k) < request.filters.size() ? request.filters[static_cast<std::size_t>(k)] : kAny;
    const auto i = static_cast<std::size_t>(k);
    result.limbTested[i] = 1;
    result.limbTouches[i] = limbTest(k, X_WR, q0, f, result.limbObstacle[i], result.limbTriangle[i]);
    return result.limbTouches[i] != 0;
  };
  bool limbsOk;
  if (!request.requiredLimbs.empty()) {
    limbsOk = true;
    for (int k : request.requiredLimbs) {
      if (!test(k)) {
        limbsOk = false;
        if (result.requiredLimbFailed < 0) result.requiredLimbFailed = k;
        if (!request.exhaustive) break;
      }
    }
    if (request.exhaustive) {
      for (int k = 0; k < n; ++k) {
        if (!result.limbTested[static_cast<std::size_t>(k)]) test(k);
      }
    }
  } else {
    limbsOk = false;
    for (int k = 0; k < n; ++k) {
      limbsOk |= test(k);
      if (limbsOk && !request.exhaustive) break;
    }
  }
  result.valid = !result.trunkCollision && limbsOk;
  return result.valid;
}

}  // namespace acyclic
