#include "acyclic/reachability/reachability_checker.hpp"

#include <cmath>
#include <limits>

#include "acyclic/core/error.hpp"
#include "scene/bvh_query.hpp"
#include "scene/obstacle_bvh.hpp"

namespace acyclic {

namespace {
// Contact obstacles of more triangles are not copied into the merged surfaces of a filter
// (a copy, and a BVH build, per checker and filter: linear in the scene) but tested in place
// with the filter applied per triangle.
constexpr std::size_t kMergeMaxTriangles = 4096;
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
  }
  for (const auto& l : volumes_.limbs()) {
    Vec3 centre = Vec3::Zero();
    for (const auto& p : l.rom.mesh.vertices) centre += p;
    limbCentres_.push_back(centre / static_cast<double>(l.rom.mesh.vertices.size()));
    const Eigen::AlignedBox3d b = l.rom.mesh.bounds();
    detail::ShapeBox sb;
    sb.center = b.center();
    sb.halfExtent = 0.5 * b.sizes();
    limbBounds_.push_back(sb);
  }
  lastSurfaces_.assign(volumes_.limbs().size(), nullptr);
  stack_.reserve(256);
  setScale(1.0);
}

ReachabilityChecker::~ReachabilityChecker() = default;

void ReachabilityChecker::refresh() {
  surfaces_.clear();
  std::fill(lastSurfaces_.begin(), lastSurfaces_.end(), nullptr);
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

std::unique_ptr<ReachabilityChecker::FilteredSurfaces> ReachabilityChecker::merge(const SurfaceFilter& filter,
                                                                                  bool contactOnly) const {
  // The accepted triangles of every obstacle merged into one world-frame obstacle: FCL fits a
  // bounding volume (covariance + eigen decomposition) to the query shape once per (shape,
  // obstacle) pair, which dominated the check when a limb volume, large and always near the
  // ground, was tested against the obstacles one by one (HyQ on rubble: 2x faster merged).
  auto f = std::make_unique<FilteredSurfaces>();
  f->filter = filter;
  const Vec3 up = filter.up.normalized();
  const double cosMax = std::cos(filter.maxAngle);
  const bool any = !filter.restricts();
  TriangleMesh merged;
  for (std::size_t o = 0; o < scene_.size(); ++o) {
    const Obstacle& ob = scene_.obstacle(o);
    if (contactOnly && !ob.contact()) continue;
    if (ob.triangleCount() > kMergeMaxTriangles) {  // tested in place, filtered per triangle
      f->large.push_back(static_cast<int>(o));
      continue;
    }
    const auto& normals = ob.worldNormals();
    const auto& world = ob.worldMesh();
    for (std::size_t t = 0; t < normals.size(); ++t) {
      if (!(any || normals[t].dot(up) >= cosMax)) continue;
      const int base = static_cast<int>(merged.vertices.size());
      for (int i = 0; i < 3; ++i) {
        merged.vertices.push_back(world.vertices[static_cast<std::size_t>(world.triangles[t][i])]);
      }
      merged.triangles.emplace_back(base, base + 1, base + 2);
      f->source.emplace_back(static_cast<int>(o), static_cast<int>(t));
    }
  }
  if (!merged.triangles.empty()) f->scene.add(Obstacle("merged obstacles", std::move(merged)));
  return f;
}

const ReachabilityChecker::FilteredSurfaces& ReachabilityChecker::surfaces(const SurfaceFilter& filter) {
  for (const auto& f : surfaces_) {
    if (f->filter == filter) return *f;
  }
  surfaces_.push_back(merge(filter, true));
  return *surfaces_.back();
}

bool ReachabilityChecker::limbTest(int limb, const Iso3& X_WR, const RootConfiguration& q0, const SurfaceFilter& filter,
                                   int& obstacle, int& triangle) {
  const auto k = static_cast<std::size_t>(limb);
  if (!lastSurfaces_[k] || lastSurfaces_[k]->filter != filter) lastSurfaces_[k] = &surfaces(filter);
  const FilteredSurfaces& fs = *lastSurfaces_[k];
  if (fs.scene.empty() && fs.large.empty()) return false;
  const LimbVolume& v = volumes_.limbs()[k];
  const Iso3 X_WL = X_WR * v.limbRootInRoot(q0.extraJoints);
  const detail::ShapeBox& sb = limbBounds_[k];
  const Vec3 reach = X_WL.linear().cwiseAbs() * sb.halfExtent;
  const Vec3 centre = X_WL * sb.center;
  const Eigen::AlignedBox3d aabb(centre - reach, centre + reach);
  detail::CcdShape cs;
  cs.points = v.rom.mesh.vertices.data();
  cs.count = v.rom.vertexCount();
  cs.centerS = limbCentres_[k];
  if (!fs.scene.empty()) {
    const Obstacle& surfaces = fs.scene.obstacle(0);
    if (surfaces.bounds().intersects(aabb)) {
      const int t = detail::withBvh(surfaces, [&](const auto& bvh) {
        return detail::firstIntersectingTriangle(bvh, surfaces.pose(), cs, X_WL, sb, stack_);
      });
      if (t >= 0) {
        const auto& src = fs.source[static_cast<std::size_t>(t)];
        obstacle = src.first;
        triangle = src.second;
        return true;
      }
    }
  }
  const Vec3 up = filter.up.normalized();
  const double cosMax = std::cos(filter.maxAngle);
  const bool any = !filter.restricts();
  for (const int o : fs.large) {
    const Obstacle& ob = scene_.obstacle(static_cast<std::size_t>(o));
    if (!ob.bounds().intersects(aabb)) continue;
    const std::vector<Vec3>& normals = ob.worldNormals();
    const auto accept = [&](int t) { return any || normals[static_cast<std::size_t>(t)].dot(up) >= cosMax; };
    const int t = detail::withBvh(ob, [&](const auto& bvh) {
      return detail::firstIntersectingTriangle(bvh, ob.pose(), cs, X_WL, sb, stack_, accept, true);
    });
    if (t >= 0) {
      obstacle = o;
      triangle = t;
      return true;
    }
  }
  return false;
}

int ReachabilityChecker::trunkHit(int box, const Iso3& X_WB) {
  // Obstacle by obstacle (W0 is small and mostly away from obstacles: the AABB test prunes
  // nearly everything; merging obstacles as for the limbs made the HRP-2 check slower).
  const auto& shape = *boxes_[static_cast<std::size_t>(box)];
  const Vec3 half = 0.5 * shape.side;
  const Vec3 reach = X_WB.linear().cwiseAbs() * half;
  const Eigen::AlignedBox3d aabb(X_WB.translation() - reach, X_WB.translation() + reach);
  detail::ShapeBox sb;
  sb.halfExtent = half;
  detail::CcdShape cs;
  cs.half = half;
  for (std::size_t o = 0; o < scene_.size(); ++o) {
    const Obstacle& ob = scene_.obstacle(o);
    if (!ob.bounds().intersects(aabb)) continue;
    const int t = detail::withBvh(
        ob, [&](const auto& bvh) { return detail::firstIntersectingTriangle(bvh, ob.pose(), cs, X_WB, sb, stack_); });
    if (t >= 0) {
      return static_cast<int>(o);
    }
  }
  return -1;
}

bool ReachabilityChecker::trunkFree(const RootConfiguration& q0, double scale) {
  setScale(scale);
  const Iso3 X_WR = q0.placement();
  const auto& boxes = volumes_.trunk().boxes;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (trunkHit(static_cast<int>(i), X_WR * volumes_.trunk().boxInRoot(i, q0.extraJoints)) >= 0) return false;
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
    const int hit = trunkHit(static_cast<int>(i), X_WR * volumes_.trunk().boxInRoot(i, q0.extraJoints));
    if (hit >= 0) {
      result.trunkCollision = true;
      result.trunkBox = static_cast<int>(i);
      result.trunkObstacle = hit;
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
