#pragma once
/// @file
/// Queries against a whole Scene, in request/result style (as Coal's
/// `collide(o1, o2, request, result)`): collision and distance of FCL objects (robot links,
/// the scaled trunk volume W0 and the limb volumes W^k of the reachability condition, paper
/// eq. 5), and the exact nearest surface point to a point, which contact generation uses to
/// decide whether an effector is "within epsilon of an obstacle" and to project it there
/// (paper Section V).
///
/// All results are in the world frame W. Obstacle indices are Scene indices at query time.
/// Allocation: with a reused SceneQueryData the nearest-point query allocates nothing; the
/// collision and distance queries allocate nothing of their own, FCL's narrow phase
/// allocates a few small blocks per candidate pair (traversal nodes, GJK solver) — see
/// docs/scene-format.md for the measured counts.
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>
#include <fcl/narrowphase/distance_request.h>
#include <fcl/narrowphase/distance_result.h>

#include <limits>
#include <utility>
#include <vector>

#include "acyclic/core/types.hpp"
#include "acyclic/scene/scene.hpp"
#include "acyclic/scene/surface_filter.hpp"

namespace acyclic {

/// Which obstacles a query considers.
struct ObstacleFilter {
  /// Only obstacles usable as contact surfaces (Obstacle::contact()).
  bool contactOnly = false;
  /// Empty: every obstacle; otherwise obstacle i is considered iff i < mask.size() && mask[i].
  std::vector<bool> mask;

  bool accepts(const Obstacle& o) const {
    if (contactOnly && !o.contact()) return false;
    if (mask.empty()) return true;
    const auto i = static_cast<std::size_t>(o.index());
    return i < mask.size() && mask[i];
  }
};

/// One intersecting (object primitive, obstacle triangle) pair.
struct SceneHit {
  int object = 0;            ///< index of the query object (0 for single-object queries)
  int obstacle = -1;         ///< Scene index of the obstacle
  int triangle = -1;         ///< triangle index in the obstacle's mesh
  int objectPrimitive = -1;  ///< triangle of the query object when it is a BVH, else -1
  /// CollisionRequest::contactPoints only: FCL's contact point (W) and penetration depth.
  Vec3 point = Vec3::Zero();
  double depth = 0;
};

struct CollisionRequest {
  /// Hits to collect before stopping; 1 stops at the first intersecting triangle.
  std::size_t maxContacts = 1;
  ObstacleFilter filter;
  /// Also compute each hit's contact point and depth (SceneHit::point; costs a narrow-phase
  /// contact computation per hit). The contact-zone rule (contact/contact_acceptance.hpp) needs it.
  bool contactPoints = false;
};

struct CollisionResult {
  bool collision = false;
  int object = -1;             ///< first hit: query object index
  int obstacle = -1;           ///< first hit: obstacle index
  int triangle = -1;           ///< first hit: obstacle triangle
  std::vector<SceneHit> hits;  ///< all hits found, at most request.maxContacts
  void clear() {
    collision = false;
    object = obstacle = triangle = -1;
    hits.clear();
  }
};

struct DistanceRequest {
  ObstacleFilter filter;
  /// Obstacles farther than this are not searched; when nothing is closer the result has
  /// distance = +inf and obstacle = -1.
  double maxDistance = std::numeric_limits<double>::infinity();
  /// FCL relative / absolute error tolerated on the distance (0: exact up to FCL's GJK).
  double relativeError = 0.0;
  double absoluteError = 0.0;
};

struct DistanceResult {
  /// Minimum distance between the object and the considered obstacles, 0 when they
  /// intersect (then `collision` is true and the points are an intersection witness only
  /// when FCL provides one), +inf when nothing was found within maxDistance.
  double distance = std::numeric_limits<double>::infinity();
  bool collision = false;
  Vec3 pointObject = Vec3::Zero();  ///< nearest point on the object (W)
  Vec3 pointScene = Vec3::Zero();   ///< nearest point on the obstacle (W)
  int object = -1;
  int obstacle = -1;
  int triangle = -1;
  int objectPrimitive = -1;
  void clear() { *this = DistanceResult(); }
};

struct NearestPointRequest {
  ObstacleFilter filter;
  /// Search radius: a surface point farther than this is not reported (found = false).
  /// Set it to epsilon for "is this point within epsilon of a surface".
  double maxDistance = std::numeric_limits<double>::infinity();
  /// Only triangles whose outward world normal n satisfies n . up >= cos(maxAngle) (e.g.
  /// surfaces a foot can stand on: UnitZ, 0.5 rad). The default accepts every triangle.
  SurfaceFilter surface;
};

struct NearestPointResult {
  bool found = false;
  double distance = std::numeric_limits<double>::infinity();  ///< |point - query|
  Vec3 point = Vec3::Zero();                                  ///< nearest point on the surface (W)
  Vec3 normal = Vec3::Zero();                                 ///< outward unit normal of that triangle (W)
  int obstacle = -1;
  int triangle = -1;
};

/// Per-caller scratch for the queries (reuse it: no allocation after the first calls).
/// Not shared between threads.
struct SceneQueryData {
  fcl::CollisionRequestd fclCollisionRequest;
  fcl::CollisionResultd fclCollisionResult;
  fcl::DistanceRequestd fclDistanceRequest;
  fcl::DistanceResultd fclDistanceResult;
  std::vector<std::pair<double, int>> candidates;  // (lower bound, obstacle)
  std::vector<std::pair<double, int>> stack;       // (lower bound, BVH node)
  std::vector<int> nodes;                          // BVH nodes of a primitive-vs-mesh traversal
  std::vector<std::pair<int, int>> nodePairs;      // (obstacle, object) BVH nodes of a mesh-vs-mesh traversal
};

/// Does `object` intersect the scene? `object` must have an up-to-date AABB
/// (fcl::CollisionObjectd::computeAABB() after setTransform). @return result.collision.
bool collide(const Scene& scene, const fcl::CollisionObjectd& object, const CollisionRequest& request,
             CollisionResult& result, SceneQueryData& data);
/// The same for a set of objects (e.g. the links of a robot); `subset` lists the indices of
/// `objects` to test (empty: all). Hits carry the object index. Stops once maxContacts hits
/// are found.
bool collide(const Scene& scene, const std::vector<fcl::CollisionObjectd>& objects, const std::vector<int>& subset,
             const CollisionRequest& request, CollisionResult& result, SceneQueryData& data);

/// Where the contact-zone rule lets an object touch the scene: a region of W (the contact
/// zones of contact/contact_acceptance.hpp).
class ContactRegion {
 public:
  /// Distance of p_W outside the region, 0 inside.
  virtual double outside(const Vec3& p_W) const = 0;
  /// True only if the whole ball (centre_W, radius) is inside the region (false is always safe).
  virtual bool containsBall(const Vec3& centre_W, double radius) const = 0;

 protected:
  ~ContactRegion() = default;
};

struct ContactOutsideRequest {
  ObstacleFilter filter;
  /// Pairs other than mesh against mesh: FCL contact points examined per (object, obstacle);
  /// a pair with this many is reported as outside (its points are not all known).
  std::size_t maxContacts = 512;
};

/// The first point where `object` touches an obstacle outside `region`. A mesh against a mesh
/// obstacle: the extreme points of each intersecting triangle pair's intersection (exact points
/// of both surfaces; the object's BVH nodes inside the region are not descended); any other
/// pair: FCL's contact points. @return true, with the hit (obstacle, obstacle triangle, object
/// triangle, point) and its distance from the region, when there is such a point.
bool firstContactOutside(const Scene& scene, const fcl::CollisionObjectd& object, const ContactOutsideRequest& request,
                         const ContactRegion& region, SceneHit& hit, double& outside, SceneQueryData& data);

/// Minimum distance between `object` and the scene, with nearest points (W) and the
/// obstacle/triangle reached. @return result.distance.
double distance(const Scene& scene, const fcl::CollisionObjectd& object, const DistanceRequest& request,
                DistanceResult& result, SceneQueryData& data);
/// The same over a set of objects (`subset` as for collide()).
double distance(const Scene& scene, const std::vector<fcl::CollisionObjectd>& objects, const std::vector<int>& subset,
                const DistanceRequest& request, DistanceResult& result, SceneQueryData& data);

/// Exact nearest point of the scene's triangles to `p_W` (point-triangle distance, obstacles
/// visited nearest-AABB first, each obstacle's BVH traversed branch-and-bound).
/// @return result.found.
bool nearestSurfacePoint(const Scene& scene, const Vec3& p_W, const NearestPointRequest& request,
                         NearestPointResult& result, SceneQueryData& data);

/// Closest point to p on triangle (a, b, c) (exact; degenerate triangles handled).
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace acyclic
