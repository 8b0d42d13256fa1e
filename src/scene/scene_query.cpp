#include "acyclic/scene/scene_query.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>
#include <fcl/narrowphase/detail/traversal/collision/mesh_shape_collision_traversal_node.h>
#include <fcl/narrowphase/detail/traversal/collision_node.h>

#include <algorithm>
#include <cmath>

#include "scene/bvh_query.hpp"

namespace acyclic {

namespace {

const Obstacle* obstacleOf(const fcl::CollisionObjectd* o) { return static_cast<const Obstacle*>(o->getUserData()); }

// ---------------------------------------------------------------------------- collision

struct CollideContext {
  const fcl::CollisionObjectd* query;
  const CollisionRequest* request;
  CollisionResult* result;
  SceneQueryData* data;
  int objectIndex;
};

// Appends a hit; the first one is also the result's summary.
void addHit(CollisionResult& r, const SceneHit& h) {
  if (!r.collision) {
    r.collision = true;
    r.object = h.object;
    r.obstacle = h.obstacle;
    r.triangle = h.triangle;
  }
  r.hits.push_back(h);
}

// A box, cylinder or sphere as a libccd shape with its bounding box (false for anything else,
// or a degenerate shape).
bool primitiveShape(const fcl::CollisionGeometryd& g, detail::CcdShape& shape, detail::ShapeBox& box) {
  switch (g.getNodeType()) {
    case fcl::GEOM_BOX:
      shape.half = 0.5 * static_cast<const fcl::Boxd&>(g).side;
      box.halfExtent = shape.half;
      return true;
    case fcl::GEOM_CYLINDER: {
      const auto& cyl = static_cast<const fcl::Cylinderd&>(g);
      shape.radius = cyl.radius;
      shape.halfLength = 0.5 * cyl.lz;
      box.halfExtent = Vec3(cyl.radius, cyl.radius, 0.5 * cyl.lz);
      return shape.halfLength > 0 && shape.radius > 0;
    }
    case fcl::GEOM_SPHERE:
      shape.radius = static_cast<const fcl::Sphered&>(g).radius;
      box.halfExtent = Vec3::Constant(shape.radius);
      return shape.radius > 0;
    default:
      return false;
  }
}

// fcl::collide(mesh, shape) for an OBBRSS mesh and a box, cylinder or sphere, step for step
// (collision-inl.h, collision_func_matrix-inl.h: the libccd solver with the request's
// tolerance, the oriented mesh-shape traversal node, the same traversal), except the shape's
// bounding volume. fcl::collide fits a generic OBBRSS to the shape's bounding vertices on every
// call (a covariance and an eigen decomposition, a third of the planner's time on HyQ); the
// node's BV test reads only the OBB part (OBBRSS-inl.h overlap), and FCL's own OBB of these
// shapes is exact. The exact OBB lies inside the fitted one, so the traversal visits, in the same
// order, the leaves whose triangles can touch the shape.
//
// With a region (firstContactOutside), the nodes whose triangles can only give contact points
// inside it are not descended: their OBB's bounding ball, widened by `pad`, lies in the region.
// A sphere's contact points lie on the triangle (pad 0); the other shapes' (libccd's MPR) lie
// within half the penetration depth of it, less than the shape's circumradius. The other
// contacts come out in the same order, so the first one outside the region is the same.
template <class Shape, class Solver>
class RegionPrunedMeshShapeNode final : public fcl::detail::MeshShapeCollisionTraversalNodeOBBRSS<Shape, Solver> {
 public:
  const ContactRegion* region = nullptr;
  double pad = 0;
  bool BVTesting(int b1, int b2) const override {
    if (region) {
      const fcl::OBBd& obb = this->model1->getBV(b1).bv.obb;
      const Vec3 c = this->tf1 * obb.To;
      const double r = obb.extent.norm() * (1 + 1e-12) + 1e-9 * (1 + c.cwiseAbs().maxCoeff()) + pad;
      if (region->containsBall(c, r)) return true;  // disjoint for the traversal: not descended
    }
    return fcl::detail::MeshShapeCollisionTraversalNodeOBBRSS<Shape, Solver>::BVTesting(b1, b2);
  }
};

double circumradius(const fcl::Sphered&) { return 0; }
double circumradius(const fcl::Boxd& b) { return 0.5 * b.side.norm(); }
double circumradius(const fcl::Cylinderd& c) { return std::hypot(c.radius, 0.5 * c.lz); }

template <class Shape>
std::size_t meshShapeCollide(const fcl::BVHModel<fcl::OBBRSSd>& mesh, const fcl::Transform3d& tf1, const Shape& shape,
                             const fcl::Transform3d& tf2, const fcl::CollisionRequestd& request,
                             fcl::CollisionResultd& result, const ContactRegion* region) {
  using Solver = fcl::detail::GJKSolver_libccd<double>;
  Solver solver;
  solver.collision_tolerance = request.gjk_tolerance;
  RegionPrunedMeshShapeNode<Shape, Solver> node;
  node.region = region;
  node.pad = circumradius(shape) * (1 + 1e-9) + 1e-9;
  node.model1 = &mesh;
  node.tf1 = tf1;
  node.model2 = &shape;
  node.tf2 = tf2;
  node.nsolver = &solver;
  fcl::computeBV(shape, tf2, node.model2_bv.obb);
  node.vertices = mesh.vertices;
  node.tri_indices = mesh.tri_indices;
  node.request = request;
  node.result = &result;
  node.cost_density = mesh.cost_density * shape.cost_density;
  fcl::detail::collide(&node);
  return result.numContacts();
}

// fcl::collide(sceneObject, query) for a mesh obstacle; the exact-OBB path above for primitives.
// With a region, contacts inside it may be left out (meshShapeCollide).
std::size_t collideWithObstacle(const fcl::CollisionObjectd& sceneObject, const fcl::CollisionObjectd& query,
                                const fcl::CollisionRequestd& request, fcl::CollisionResultd& result,
                                const ContactRegion* region = nullptr) {
  const fcl::CollisionGeometryd& o = *sceneObject.collisionGeometry();
  const fcl::CollisionGeometryd& g = *query.collisionGeometry();
  const bool plain = request.gjk_solver_type == fcl::GST_LIBCCD && !request.enable_cost && request.num_max_contacts > 0;
  if (plain && o.getNodeType() == fcl::BV_OBBRSS && !result.isCollision()) {
    const auto& bvh = static_cast<const fcl::BVHModel<fcl::OBBRSSd>&>(o);
    if (bvh.getModelType() == fcl::BVH_MODEL_TRIANGLES) {
      const fcl::Transform3d& tf1 = sceneObject.getTransform();
      const fcl::Transform3d& tf2 = query.getTransform();
      switch (g.getNodeType()) {
        case fcl::GEOM_SPHERE:
          return meshShapeCollide(bvh, tf1, static_cast<const fcl::Sphered&>(g), tf2, request, result, region);
        case fcl::GEOM_CYLINDER:
          return meshShapeCollide(bvh, tf1, static_cast<const fcl::Cylinderd&>(g), tf2, request, result, region);
        case fcl::GEOM_BOX:
          return meshShapeCollide(bvh, tf1, static_cast<const fcl::Boxd&>(g), tf2, request, result, region);
        default:
          break;
      }
    }
  }
  return fcl::collide(&sceneObject, &query, request, result);
}

// The dynamic AABB tree calls back with (scene object, query object); which one is the
// query is checked by address rather than assumed.
bool collideCallback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* cdata) {
  auto& c = *static_cast<CollideContext*>(cdata);
  fcl::CollisionObjectd* sceneObject = (a == c.query) ? b : a;
  const Obstacle* obstacle = obstacleOf(sceneObject);
  if (!obstacle || !c.request->filter.accepts(*obstacle)) return false;
  CollisionResult& r = *c.result;
  const std::size_t wanted = std::max<std::size_t>(1, c.request->maxContacts);
  auto& req = c.data->fclCollisionRequest;
  auto& res = c.data->fclCollisionResult;
  // A box, cylinder or sphere against a mesh, when the first intersecting triangle is all that
  // is asked: the traversal of bvh_query.hpp (the shape's bounding box, FCL's OBB test, libccd's
  // MPR on the triangles, as FCL's libccd solver) instead of fcl::collide, which fits an OBBRSS
  // to the shape (covariance, eigen decomposition) on every call: a third of the planning time
  // on the HyQ rubble scenario (perf, session 5).
  if (!c.request->contactPoints && wanted - r.hits.size() == 1 &&
      sceneObject->collisionGeometry()->getNodeType() == fcl::BV_OBBRSS) {
    detail::CcdShape shape;
    detail::ShapeBox box;
    const bool primitive = primitiveShape(*c.query->collisionGeometry(), shape, box);
    if (primitive) {
      const auto& bvh = static_cast<const fcl::BVHModel<fcl::OBBRSSd>&>(*sceneObject->collisionGeometry());
      const int t = detail::firstIntersectingTriangle(bvh, sceneObject->getTransform(), shape, c.query->getTransform(),
                                                      box, c.data->nodes);
      if (t < 0) return false;
      SceneHit h;
      h.object = c.objectIndex;
      h.obstacle = obstacle->index();
      h.triangle = t;
      addHit(r, h);
      return r.hits.size() >= wanted;
    }
  }
  req.num_max_contacts = wanted - r.hits.size();
  // Triangle ids are enough unless asked: contact points cost a GJK/EPA each.
  req.enable_contact = c.request->contactPoints;
  res.clear();
  // Obstacle first so that b1 is always the obstacle triangle.
  if (collideWithObstacle(*sceneObject, *c.query, req, res) == 0) return false;
  for (std::size_t k = 0; k < res.numContacts() && r.hits.size() < wanted; ++k) {
    const fcl::Contactd& ct = res.getContact(k);
    SceneHit h;
    h.object = c.objectIndex;
    h.obstacle = obstacle->index();
    h.triangle = static_cast<int>(ct.b1);
    h.objectPrimitive = ct.b2 == fcl::Contactd::NONE ? -1 : static_cast<int>(ct.b2);
    if (c.request->contactPoints) {
      h.point = ct.pos;
      h.depth = ct.penetration_depth;
    }
    addHit(r, h);
  }
  return r.hits.size() >= wanted;  // true stops the broad phase
}

void collideOne(const Scene& scene, const fcl::CollisionObjectd& object, int index, const CollisionRequest& request,
                CollisionResult& result, SceneQueryData& data) {
  CollideContext c{&object, &request, &result, &data, index};
  // FCL's broad phase takes a non-const pointer but does not modify the query object.
  scene.broadPhase().collide(const_cast<fcl::CollisionObjectd*>(&object), &c, collideCallback);
}

// ---------------------------------------------------------------------------- contact zones

struct OutsideContext {
  const fcl::CollisionObjectd* query;
  const ContactOutsideRequest* request;
  const ContactRegion* region;
  SceneHit* hit;
  double* outside;
  SceneQueryData* data;
  bool found;
};

bool outsideCallback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* cdata) {
  auto& c = *static_cast<OutsideContext*>(cdata);
  fcl::CollisionObjectd* sceneObject = (a == c.query) ? b : a;
  const Obstacle* obstacle = obstacleOf(sceneObject);
  if (!obstacle || !c.request->filter.accepts(*obstacle)) return false;
  const ContactRegion& region = *c.region;
  auto report = [&](int triangle, int objectTriangle, const Vec3& p, double o) {
    c.hit->obstacle = obstacle->index();
    c.hit->triangle = triangle;
    c.hit->objectPrimitive = objectTriangle;
    c.hit->point = p;
    *c.outside = o;
    c.found = true;
  };
  const fcl::CollisionGeometryd& g = *c.query->collisionGeometry();
  if (g.getNodeType() == fcl::BV_OBBRSS && sceneObject->collisionGeometry()->getNodeType() == fcl::BV_OBBRSS) {
    const auto& obstacleBvh = static_cast<const fcl::BVHModel<fcl::OBBRSSd>&>(*sceneObject->collisionGeometry());
    const auto& meshBvh = static_cast<const fcl::BVHModel<fcl::OBBRSSd>&>(g);
    detail::meshContacts(
        obstacleBvh, sceneObject->getTransform(), meshBvh, c.query->getTransform(), c.data->nodePairs,
        [&](const Vec3& centre, double radius) { return region.containsBall(centre, radius); },
        [&](int ot, int mt, const Vec3& p) {
          const double o = region.outside(p);
          if (o > 0) report(ot, mt, p, o);
          return o > 0;
        });
    return c.found;
  }
  // Any other pair: FCL's contact points, as `acyclic verify` reads them (through fcl::collide's
  // own traversal without its OBBRSS fit of the shape, collideWithObstacle). (Calling FCL's
  // shape-triangle solver per triangle near the shape instead gave other points than the
  // traversal on the same triangles, so the two rules drifted apart: not done.)
  auto& req = c.data->fclCollisionRequest;
  auto& res = c.data->fclCollisionResult;
  req.num_max_contacts = std::max<std::size_t>(1, c.request->maxContacts);
  req.enable_contact = true;
  res.clear();
  if (collideWithObstacle(*sceneObject, *c.query, req, res, &region) == 0) return false;
  const bool complete = res.numContacts() < req.num_max_contacts;
  for (std::size_t k = 0; k < res.numContacts(); ++k) {
    const fcl::Contactd& ct = res.getContact(k);
    const double o = region.outside(ct.pos);
    if (o > 0 || !complete) {
      report(static_cast<int>(ct.b1), ct.b2 == fcl::Contactd::NONE ? -1 : static_cast<int>(ct.b2), ct.pos, o);
      return true;
    }
  }
  return false;
}

// ---------------------------------------------------------------------------- distance

struct DistanceContext {
  const fcl::CollisionObjectd* query;
  const DistanceRequest* request;
  DistanceResult* result;
  SceneQueryData* data;
  int objectIndex;
};

bool distanceCallback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* cdata, double& dist) {
  auto& c = *static_cast<DistanceContext*>(cdata);
  DistanceResult& r = *c.result;
  const double bound = std::min(r.distance, c.request->maxDistance);
  dist = std::min(dist, bound);  // prunes broad-phase nodes farther than the best so far
  fcl::CollisionObjectd* sceneObject = (a == c.query) ? b : a;
  const Obstacle* obstacle = obstacleOf(sceneObject);
  if (!obstacle || !c.request->filter.accepts(*obstacle)) return false;
  // The first leaf is reported without an AABB test: skip obstacles beyond the bound.
  if (sceneObject->getAABB().distance(c.query->getAABB()) >= bound) return false;
  auto& req = c.data->fclDistanceRequest;
  auto& res = c.data->fclDistanceResult;
  req.enable_nearest_points = true;
  req.enable_signed_distance = false;
  // FCL's own GJK: as fast as libccd here, and about 2 heap allocations per query instead of
  // about 110 (libccd wrappers allocate per triangle); measured in bench_scene.
  req.gjk_solver_type = fcl::GST_INDEP;
  req.rel_err = c.request->relativeError;
  req.abs_err = c.request->absoluteError;
  res.clear();
  fcl::distance(sceneObject, c.query, req, res);
  // FCL reports intersecting pairs with a distance <= 0 (BVH pairs: 0, GJK: -1).
  const bool hit = res.min_distance <= 0;
  const double d = hit ? 0.0 : res.min_distance;
  if (d < bound || (hit && !r.collision)) {
    r.distance = d;
    r.collision = hit;
    r.pointScene = res.nearest_points[0];
    r.pointObject = res.nearest_points[1];
    r.object = c.objectIndex;
    r.obstacle = obstacle->index();
    r.triangle = res.b1 == fcl::DistanceResultd::NONE ? -1 : static_cast<int>(res.b1);
    r.objectPrimitive = res.b2 == fcl::DistanceResultd::NONE ? -1 : static_cast<int>(res.b2);
  }
  dist = std::min(dist, r.distance);
  return hit;  // nothing is closer than an intersection
}

double distanceOne(const Scene& scene, const fcl::CollisionObjectd& object, int index, const DistanceRequest& request,
                   DistanceResult& result, SceneQueryData& data) {
  DistanceContext c{&object, &request, &result, &data, index};
  scene.broadPhase().distance(const_cast<fcl::CollisionObjectd*>(&object), &c, distanceCallback);
  return result.distance;
}

// ---------------------------------------------------------------------------- nearest point

// Distance from p to an oriented box (a lower bound for every triangle inside it).
double pointObbDistance(const Vec3& p, const fcl::OBBd& obb) {
  const Vec3 d = obb.axis.transpose() * (p - obb.To);
  return (d.cwiseAbs() - obb.extent).cwiseMax(0.0).norm();
}

double pointAabbDistance(const Vec3& p, const Eigen::AlignedBox3d& b) {
  return (b.min() - p).cwiseMax(p - b.max()).cwiseMax(0.0).norm();
}

Vec3 closestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  if (l2 <= 0) return a;
  return a + std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) * ab;
}

}  // namespace

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Voronoi-region walk (Ericson, "Real-Time Collision Detection", 2005, section 5.1.5).
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = va + vb + vc;
  if (!(denom > 0)) {
    // Degenerate (zero-area) triangle: the nearest of its edges.
    const Vec3 q1 = closestOnSegment(p, a, b), q2 = closestOnSegment(p, b, c), q3 = closestOnSegment(p, c, a);
    const double e1 = (p - q1).squaredNorm(), e2 = (p - q2).squaredNorm(), e3 = (p - q3).squaredNorm();
    return e1 <= e2 && e1 <= e3 ? q1 : (e2 <= e3 ? q2 : q3);
  }
  const double v = vb / denom, w = vc / denom;
  return a + v * ab + w * ac;
}

bool collide(const Scene& scene, const fcl::CollisionObjectd& object, const CollisionRequest& request,
             CollisionResult& result, SceneQueryData& data) {
  result.clear();
  collideOne(scene, object, 0, request, result, data);
  return result.collision;
}

bool collide(const Scene& scene, const std::vector<fcl::CollisionObjectd>& objects, const std::vector<int>& subset,
             const CollisionRequest& request, CollisionResult& result, SceneQueryData& data) {
  result.clear();
  const std::size_t wanted = std::max<std::size_t>(1, request.maxContacts);
  const std::size_t n = subset.empty() ? objects.size() : subset.size();
  for (std::size_t k = 0; k < n && result.hits.size() < wanted; ++k) {
    const int i = subset.empty() ? static_cast<int>(k) : subset[k];
    collideOne(scene, objects.at(static_cast<std::size_t>(i)), i, request, result, data);
  }
  return result.collision;
}

bool firstContactOutside(const Scene& scene, const fcl::CollisionObjectd& object, const ContactOutsideRequest& request,
                         const ContactRegion& region, SceneHit& hit, double& outside, SceneQueryData& data) {
  hit = SceneHit();
  outside = 0;
  OutsideContext c{&object, &request, &region, &hit, &outside, &data, false};
  scene.broadPhase().collide(const_cast<fcl::CollisionObjectd*>(&object), &c, outsideCallback);
  return c.found;
}

double distance(const Scene& scene, const fcl::CollisionObjectd& object, const DistanceRequest& request,
                DistanceResult& result, SceneQueryData& data) {
  result.clear();
  return distanceOne(scene, object, 0, request, result, data);
}

double distance(const Scene& scene, const std::vector<fcl::CollisionObjectd>& objects, const std::vector<int>& subset,
                const DistanceRequest& request, DistanceResult& result, SceneQueryData& data) {
  result.clear();
  const std::size_t n = subset.empty() ? objects.size() : subset.size();
  for (std::size_t k = 0; k < n && !result.collision; ++k) {
    const int i = subset.empty() ? static_cast<int>(k) : subset[k];
    distanceOne(scene, objects.at(static_cast<std::size_t>(i)), i, request, result, data);
  }
  return result.distance;
}

bool nearestSurfacePoint(const Scene& scene, const Vec3& p_W, const NearestPointRequest& request,
                         NearestPointResult& result, SceneQueryData& data) {
  result = NearestPointResult();
  double best = request.maxDistance;
  if (!(best >= 0) || !p_W.allFinite()) return false;
  auto& candidates = data.candidates;
  candidates.clear();
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const Obstacle& o = scene.obstacle(i);
    if (!request.filter.accepts(o)) continue;
    const double lb = pointAabbDistance(p_W, o.bounds());
    if (lb <= best) candidates.emplace_back(lb, static_cast<int>(i));
  }
  std::sort(candidates.begin(), candidates.end());
  int bestObstacle = -1, bestTriangle = -1;
  Vec3 bestPoint_O = Vec3::Zero();
  auto& stack = data.stack;
  const bool coneFilter = request.maxNormalAngle < M_PI;
  const double minDot = std::cos(request.maxNormalAngle);
  const Vec3 axis = request.normalDirection.normalized();
  for (const auto& [lb, oi] : candidates) {
    if (lb > best) break;
    const Obstacle& o = scene.obstacle(static_cast<std::size_t>(oi));
    const Vec3 p_O = o.pose().inverse() * p_W;
    const ObstacleBvh& bvh = *o.bvh();
    const auto& verts = o.localMesh().vertices;
    const auto& tris = o.localMesh().triangles;
    stack.clear();
    stack.emplace_back(pointObbDistance(p_O, bvh.getBV(0).bv.obb), 0);
    while (!stack.empty()) {
      const auto [bound, id] = stack.back();
      stack.pop_back();
      if (bound > best) continue;
      const auto& node = bvh.getBV(id);
      if (node.isLeaf()) {
        const int t = node.primitiveId();
        if (coneFilter && o.worldNormals()[static_cast<std::size_t>(t)].dot(axis) < minDot) continue;
        const Vec3i& tri = tris[static_cast<std::size_t>(t)];
        const Vec3 q = closestPointOnTriangle(p_O, verts[tri[0]], verts[tri[1]], verts[tri[2]]);
        const double d = (q - p_O).norm();
        // Ties go to the lower (obstacle, triangle) so results do not depend on BVH order.
        const bool better =
            d < best ||
            (d == best && (bestObstacle < 0 || std::make_pair(oi, t) < std::make_pair(bestObstacle, bestTriangle)));
        if (better) {
          best = d;
          bestObstacle = oi;
          bestTriangle = t;
          bestPoint_O = q;
        }
        continue;
      }
      const int c1 = node.leftChild(), c2 = node.rightChild();
      const double b1 = pointObbDistance(p_O, bvh.getBV(c1).bv.obb);
      const double b2 = pointObbDistance(p_O, bvh.getBV(c2).bv.obb);
      // Push the farther child first so the nearer one is explored first.
      if (b1 <= b2) {
        if (b2 <= best) stack.emplace_back(b2, c2);
        if (b1 <= best) stack.emplace_back(b1, c1);
      } else {
        if (b1 <= best) stack.emplace_back(b1, c1);
        if (b2 <= best) stack.emplace_back(b2, c2);
      }
    }
  }
  if (bestObstacle < 0) return false;
  const Obstacle& o = scene.obstacle(static_cast<std::size_t>(bestObstacle));
  result.found = true;
  result.distance = best;
  result.point = o.pose() * bestPoint_O;
  result.normal = o.worldNormals()[static_cast<std::size_t>(bestTriangle)];
  result.obstacle = bestObstacle;
  result.triangle = bestTriangle;
  return true;
}

}  // namespace acyclic
