#include "acyclic/scene/scene_query.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/ellipsoid.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/detail/gjk_solver_indep.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>
#include <fcl/narrowphase/detail/primitive_shape_algorithm/triangle_distance.h>
#include <fcl/narrowphase/detail/traversal/collision/intersect.h>
#include <fcl/narrowphase/detail/traversal/collision/mesh_shape_collision_traversal_node.h>
#include <fcl/narrowphase/detail/traversal/collision_node.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "acyclic/core/error.hpp"
#include "scene/bvh_query.hpp"
#include "scene/obstacle_bvh.hpp"
#include "scene/obstacle_query.hpp"

namespace acyclic {

namespace {

const Obstacle* obstacleOf(const fcl::CollisionObjectd* o) { return static_cast<const Obstacle*>(o->getUserData()); }

// ---------------------------------------------------------------------------- collision

// What a broad-phase callback of a collide or distance query reads and writes.
template <class Request, class Result>
struct QueryContext {
  const fcl::CollisionObjectd* query;
  const Request* request;
  Result* result;
  SceneQueryData* data;
  int objectIndex;
};
using CollideContext = QueryContext<CollisionRequest, CollisionResult>;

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
// True when every contact under a node (box centre and half extents in O, placed by X_WO) lies
// inside the region: its bounding ball, widened by a rounding slack and `pad`, is inside.
bool regionHoldsNode(const ContactRegion& region, const Iso3& X_WO, const Vec3& centre, const Vec3& extent,
                     double pad) {
  const Vec3 c = X_WO * centre;
  const double r = extent.norm() * (1 + 1e-12) + 1e-9 * (1 + c.cwiseAbs().maxCoeff()) + pad;
  return region.containsBall(c, r);
}

template <class Shape, class Solver>
class RegionPrunedMeshShapeNode final : public fcl::detail::MeshShapeCollisionTraversalNodeOBBRSS<Shape, Solver> {
 public:
  const ContactRegion* region = nullptr;
  double pad = 0;
  bool BVTesting(int b1, int b2) const override {
    if (region) {
      const fcl::OBBd& obb = this->model1->getBV(b1).bv.obb;
      if (regionHoldsNode(*region, this->tf1, obb.To, obb.extent, pad)) return true;  // not descended
    }
    return fcl::detail::MeshShapeCollisionTraversalNodeOBBRSS<Shape, Solver>::BVTesting(b1, b2);
  }
};

double circumradius(const fcl::Sphered&) { return 0; }
double circumradius(const fcl::Boxd& b) { return 0.5 * b.side.norm(); }
double circumradius(const fcl::Cylinderd& c) { return std::hypot(c.radius, 0.5 * c.lz); }
double circumradius(const fcl::Capsuled& c) { return c.radius + 0.5 * c.lz; }
double circumradius(const fcl::Coned& c) { return std::hypot(c.radius, 0.5 * c.lz); }
double circumradius(const fcl::Ellipsoidd& e) { return e.radii.maxCoeff(); }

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
std::size_t collideWithFclObstacle(const fcl::CollisionObjectd& sceneObject, const fcl::CollisionObjectd& query,
                                   const fcl::CollisionRequestd& request, fcl::CollisionResultd& result,
                                   const ContactRegion* region) {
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

// ------------------------------------------------- compact obstacles (obstacle_bvh.hpp)
//
// FCL's traversals, over the AabbTree of a large obstacle: node boxes against the query's OBB
// (FCL's own box of the shape, or the mesh's nodes), then at the leaves the leaf tests FCL runs
// (mesh_shape_collision_traversal_node-inl.h, mesh_collision_traversal_node-inl.h): libccd's
// shape-triangle test, fcl::detail::Intersect's triangle pair test. Depth first, left child
// first, stopping when the request has its contacts, as fcl::collide.

template <class Shape>
std::size_t compactShapeCollide(const Obstacle& ob, const Shape& shape, const fcl::Transform3d& tf2,
                                const fcl::CollisionRequestd& request, fcl::CollisionResultd& result,
                                const ContactRegion* region, std::vector<int>& stack) {
  using Solver = fcl::detail::GJKSolver_libccd<double>;
  Solver solver;
  solver.collision_tolerance = request.gjk_tolerance;
  const detail::AabbBvhView bvh(*ob.aabbTree(), ob.localMesh());
  const fcl::Transform3d& tf1 = ob.pose();
  const fcl::CollisionGeometryd* o1 = ob.collisionObject().collisionGeometry().get();
  fcl::OBBd obb;
  fcl::computeBV(shape, tf2, obb);
  const Iso3 X_OW = tf1.inverse();
  const Mat3 qAxis = X_OW.linear() * obb.axis;
  const Vec3 qCentre = X_OW * obb.To;
  const double pad = circumradius(shape) * (1 + 1e-9) + 1e-9;
  stack.clear();
  stack.push_back(0);
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const Vec3 centre = bvh.centre(i), extent = bvh.extent(i);
    if (region && regionHoldsNode(*region, tf1, centre, extent, pad)) continue;  // as RegionPrunedMeshShapeNode
    if (fcl::obbDisjoint<double>(qAxis, qCentre - centre, extent, obb.extent)) continue;
    if (!bvh.leaf(i)) {
      stack.push_back(bvh.right(i));
      stack.push_back(bvh.left(i));
      continue;
    }
    const int t = bvh.primitive(i);
    const Vec3 &p1 = bvh.vertex(t, 0), &p2 = bvh.vertex(t, 1), &p3 = bvh.vertex(t, 2);
    if (!request.enable_contact) {
      if (solver.shapeTriangleIntersect(shape, tf2, p1, p2, p3, tf1, nullptr, nullptr, nullptr))
        result.addContact(fcl::Contactd(o1, &shape, t, fcl::Contactd::NONE));
    } else {
      double depth;
      Vec3 normal, point;
      if (solver.shapeTriangleIntersect(shape, tf2, p1, p2, p3, tf1, &point, &depth, &normal))
        result.addContact(fcl::Contactd(o1, &shape, t, fcl::Contactd::NONE, point, -normal, depth));
    }
    if (result.numContacts() >= request.num_max_contacts) break;
  }
  return result.numContacts();
}

std::size_t compactMeshCollide(const Obstacle& ob, const fcl::BVHModel<fcl::OBBRSSd>& mesh, const Iso3& X_WM,
                               const fcl::CollisionRequestd& request, fcl::CollisionResultd& result,
                               std::vector<std::pair<int, int>>& stack) {
  const detail::AabbBvhView bvh(*ob.aabbTree(), ob.localMesh());
  if (mesh.num_tris <= 0) return result.numContacts();
  const Iso3& X_WO = ob.pose();
  const fcl::CollisionGeometryd* o1 = ob.collisionObject().collisionGeometry().get();
  const Iso3 X_OM = X_WO.inverse() * X_WM;
  const Mat3& R = X_OM.linear();
  const Vec3& T = X_OM.translation();
  stack.clear();
  stack.emplace_back(0, 0);
  while (!stack.empty()) {
    const auto [o, m] = stack.back();
    stack.pop_back();
    const auto& mn = mesh.getBV(m);
    const fcl::OBBd& mb = mn.bv.obb;
    const Vec3 oCentre = bvh.centre(o), oExtent = bvh.extent(o);
    if (fcl::obbDisjoint<double>(Mat3(R * mb.axis), X_OM * mb.To - oCentre, oExtent, mb.extent)) continue;
    const bool oLeaf = bvh.leaf(o), mLeaf = mn.isLeaf();
    if (oLeaf && mLeaf) {
      const int ot = bvh.primitive(o), mt = mn.primitiveId();
      const fcl::Triangle& mi = mesh.tri_indices[mt];
      const Vec3 &p1 = bvh.vertex(ot, 0), &p2 = bvh.vertex(ot, 1), &p3 = bvh.vertex(ot, 2);
      const Vec3 &q1 = mesh.vertices[mi[0]], &q2 = mesh.vertices[mi[1]], &q3 = mesh.vertices[mi[2]];
      if (!request.enable_contact) {
        if (fcl::detail::Intersect<double>::intersect_Triangle(p1, p2, p3, q1, q2, q3, R, T))
          result.addContact(fcl::Contactd(o1, &mesh, ot, mt));
      } else {
        double depth;
        Vec3 normal, points[2];
        unsigned int n = 0;
        if (fcl::detail::Intersect<double>::intersect_Triangle(p1, p2, p3, q1, q2, q3, R, T, points, &n, &depth,
                                                               &normal)) {
          const std::size_t room = request.num_max_contacts - result.numContacts();
          if (n > room) n = static_cast<unsigned int>(room);
          for (unsigned int k = 0; k < n; ++k)
            result.addContact(fcl::Contactd(o1, &mesh, ot, mt, X_WO * points[k], X_WO.linear() * normal, depth));
        }
      }
      if (result.numContacts() >= request.num_max_contacts) break;
      continue;
    }
    // FCL's rule: descend the obstacle's node unless the mesh's is a leaf's partner or larger.
    if (mLeaf || (!oLeaf && oExtent.squaredNorm() > mb.extent.squaredNorm())) {
      stack.emplace_back(bvh.right(o), m);
      stack.emplace_back(bvh.left(o), m);
    } else {
      stack.emplace_back(o, mn.rightChild());
      stack.emplace_back(o, mn.leftChild());
    }
  }
  return result.numContacts();
}

// Calls shape(s) with the query's geometry as its FCL shape type (box, sphere, cylinder,
// capsule, cone, ellipsoid) or mesh(m) with its triangle BVH; anything else is an InputError
// naming the obstacle (`what`: the kind of query).
template <class ShapeF, class MeshF>
decltype(auto) compactDispatch(const Obstacle& ob, const fcl::CollisionGeometryd& g, const char* what, ShapeF&& shape,
                               MeshF&& mesh) {
  switch (g.getNodeType()) {
    case fcl::GEOM_SPHERE:
      return shape(static_cast<const fcl::Sphered&>(g));
    case fcl::GEOM_BOX:
      return shape(static_cast<const fcl::Boxd&>(g));
    case fcl::GEOM_CYLINDER:
      return shape(static_cast<const fcl::Cylinderd&>(g));
    case fcl::GEOM_CAPSULE:
      return shape(static_cast<const fcl::Capsuled&>(g));
    case fcl::GEOM_CONE:
      return shape(static_cast<const fcl::Coned&>(g));
    case fcl::GEOM_ELLIPSOID:
      return shape(static_cast<const fcl::Ellipsoidd&>(g));
    case fcl::BV_OBBRSS: {
      const auto& m = static_cast<const fcl::BVHModel<fcl::OBBRSSd>&>(g);
      if (m.getModelType() == fcl::BVH_MODEL_TRIANGLES) return mesh(m);
      break;
    }
    default:
      break;
  }
  throw InputError("", ob.name(),
                   std::string(what) + " queries against an obstacle of more than " +
                       std::to_string(kCompactBvhTriangles) +
                       " triangles take boxes, spheres, cylinders, capsules, cones, ellipsoids and triangle meshes "
                       "(FCL node type " +
                       std::to_string(static_cast<int>(g.getNodeType())) + " given)");
}

std::size_t compactCollide(const Obstacle& ob, const fcl::CollisionObjectd& query,
                           const fcl::CollisionRequestd& request, fcl::CollisionResultd& result,
                           const ContactRegion* region, SceneQueryData& data) {
  if (result.numContacts() >= request.num_max_contacts) return result.numContacts();
  const fcl::Transform3d& tf2 = query.getTransform();
  return compactDispatch(
      ob, *query.collisionGeometry(), "collision",
      [&](const auto& shape) { return compactShapeCollide(ob, shape, tf2, request, result, region, data.nodes); },
      [&](const fcl::BVHModel<fcl::OBBRSSd>& mesh) {
        return compactMeshCollide(ob, mesh, tf2, request, result, data.nodePairs);
      });
}

// Distance between a query and a compact obstacle, below `bound`, filling res as
// fcl::distance(obstacle, query) would (point 0 on the obstacle, b1 its triangle). Branch and
// bound, nearer child first; per triangle reached, FCL's own leaf computations: GJK
// (GJKSolver_indep::shapeTriangleDistance) for a shape, TriangleDistance for a mesh's
// triangles. Intersections count as distance 0 and stop the search.
struct DistanceBest {
  double best;
  bool found = false;
  fcl::DistanceResultd* res;
  void offer(double d, int triangle, int primitive, const Vec3& onObstacle, const Vec3& onQuery) {
    const double dd = d <= 0 ? 0.0 : d;
    if (!(dd < best || (d <= 0 && !found))) return;
    best = dd;
    found = true;
    res->min_distance = dd;
    res->nearest_points[0] = onObstacle;
    res->nearest_points[1] = onQuery;
    res->b1 = triangle;
    res->b2 = primitive;
  }
  bool hit() const { return found && best <= 0; }
};

template <class Shape>
void compactShapeDistance(const Obstacle& ob, const Shape& shape, const fcl::Transform3d& tfQ,
                          const fcl::DistanceRequestd& request, DistanceBest& out,
                          std::vector<std::pair<double, int>>& stack) {
  const detail::AabbBvhView bvh(*ob.aabbTree(), ob.localMesh());
  const Iso3& X_WO = ob.pose();
  fcl::detail::GJKSolver_indep<double> solver;
  solver.gjk_tolerance = request.distance_tolerance;
  fcl::OBBd obb;  // the shape's box in O: lower bounds by bounding balls
  fcl::computeBV(shape, tfQ, obb);
  const Vec3 qc = X_WO.inverse() * obb.To;
  const double qr = obb.extent.norm();
  auto lower = [&](int i) { return std::max(0.0, (bvh.centre(i) - qc).norm() - bvh.extent(i).norm() - qr); };
  stack.clear();
  stack.emplace_back(lower(0), 0);
  while (!stack.empty() && !out.hit()) {
    const auto [lb, i] = stack.back();
    stack.pop_back();
    if (lb >= out.best) continue;
    if (!bvh.leaf(i)) {
      const int c1 = bvh.left(i), c2 = bvh.right(i);
      const double b1 = lower(c1), b2 = lower(c2);
      if (b1 <= b2) {
        if (b2 < out.best) stack.emplace_back(b2, c2);
        if (b1 < out.best) stack.emplace_back(b1, c1);
      } else {
        if (b1 < out.best) stack.emplace_back(b1, c1);
        if (b2 < out.best) stack.emplace_back(b2, c2);
      }
      continue;
    }
    const int t = bvh.primitive(i);
    double d = -1;
    Vec3 onShape = Vec3::Zero(), onTriangle = Vec3::Zero();
    solver.shapeTriangleDistance(shape, tfQ, bvh.vertex(t, 0), bvh.vertex(t, 1), bvh.vertex(t, 2), X_WO, &d, &onShape,
                                 &onTriangle);
    // FCL's sphere-triangle distance gives each point in its own object's frame.
    if constexpr (std::is_same_v<Shape, fcl::Sphered>) {
      onShape = tfQ * onShape;
      onTriangle = X_WO * onTriangle;
    }
    out.offer(d, t, fcl::DistanceResultd::NONE, onTriangle, onShape);
  }
}

void compactMeshDistance(const Obstacle& ob, const fcl::BVHModel<fcl::OBBRSSd>& mesh, const Iso3& X_WM,
                         DistanceBest& out, std::vector<std::pair<int, int>>& stack) {
  const detail::AabbBvhView bvh(*ob.aabbTree(), ob.localMesh());
  if (mesh.num_tris <= 0) return;
  const Iso3& X_WO = ob.pose();
  const Iso3 X_OM = X_WO.inverse() * X_WM;
  // Depth first over node pairs whose bounding balls are nearer than the best so far.
  auto lower = [&](int o, int m) {
    const fcl::OBBd& mb = mesh.getBV(m).bv.obb;
    return std::max(0.0, (bvh.centre(o) - X_OM * mb.To).norm() - bvh.extent(o).norm() - mb.extent.norm());
  };
  stack.clear();
  stack.emplace_back(0, 0);
  while (!stack.empty() && !out.hit()) {
    const auto [o, m] = stack.back();
    stack.pop_back();
    if (lower(o, m) >= out.best) continue;
    const auto& mn = mesh.getBV(m);
    const bool oLeaf = bvh.leaf(o), mLeaf = mn.isLeaf();
    if (oLeaf && mLeaf) {
      const int ot = bvh.primitive(o), mt = mn.primitiveId();
      const fcl::Triangle& mi = mesh.tri_indices[mt];
      const Vec3 P[3] = {bvh.vertex(ot, 0), bvh.vertex(ot, 1), bvh.vertex(ot, 2)};
      const Vec3 Q[3] = {X_OM * mesh.vertices[mi[0]], X_OM * mesh.vertices[mi[1]], X_OM * mesh.vertices[mi[2]]};
      Vec3 p, q;
      const double d = fcl::detail::TriangleDistance<double>::triDistance(P, Q, p, q);
      out.offer(d, ot, mt, X_WO * p, X_WO * q);
      continue;
    }
    if (mLeaf || (!oLeaf && bvh.extent(o).squaredNorm() > mn.bv.obb.extent.squaredNorm())) {
      stack.emplace_back(bvh.right(o), m);
      stack.emplace_back(bvh.left(o), m);
    } else {
      stack.emplace_back(o, mn.rightChild());
      stack.emplace_back(o, mn.leftChild());
    }
  }
}

void compactDistance(const Obstacle& ob, const fcl::CollisionObjectd& query, const fcl::DistanceRequestd& request,
                     fcl::DistanceResultd& res, double bound, SceneQueryData& data) {
  DistanceBest out{bound, false, &res};
  const fcl::Transform3d& tf = query.getTransform();
  compactDispatch(
      ob, *query.collisionGeometry(), "distance",
      [&](const auto& shape) { compactShapeDistance(ob, shape, tf, request, out, data.stack); },
      [&](const fcl::BVHModel<fcl::OBBRSSd>& mesh) { compactMeshDistance(ob, mesh, tf, out, data.nodePairs); });
}

}  // namespace

namespace detail {

std::size_t collideObstacle(const Obstacle& ob, const fcl::CollisionObjectd& query,
                            const fcl::CollisionRequestd& request, fcl::CollisionResultd& result,
                            const ContactRegion* region, SceneQueryData& data) {
  if (ob.aabbTree()) return compactCollide(ob, query, request, result, region, data);
  return collideWithFclObstacle(ob.collisionObject(), query, request, result, region);
}

}  // namespace detail

namespace {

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
  if (!c.request->contactPoints && wanted - r.hits.size() == 1) {
    detail::CcdShape shape;
    detail::ShapeBox box;
    const bool primitive = primitiveShape(*c.query->collisionGeometry(), shape, box);
    if (primitive) {
      const int t = detail::withBvh(*obstacle, [&](const auto& bvh) {
        return detail::firstIntersectingTriangle(bvh, obstacle->pose(), shape, c.query->getTransform(), box,
                                                 c.data->nodes);
      });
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
  if (detail::collideObstacle(*obstacle, *c.query, req, res, nullptr, *c.data) == 0) return false;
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
  if (g.getNodeType() == fcl::BV_OBBRSS) {
    const auto& meshBvh = static_cast<const fcl::BVHModel<fcl::OBBRSSd>&>(g);
    detail::withBvh(*obstacle, [&](const auto& obstacleBvh) {
      return detail::meshContacts(
          obstacleBvh, obstacle->pose(), meshBvh, c.query->getTransform(), c.data->nodePairs,
          [&](const Vec3& centre, double radius) { return region.containsBall(centre, radius); },
          [&](int ot, int mt, const Vec3& p) {
            const double o = region.outside(p);
            if (o > 0) report(ot, mt, p, o);
            return o > 0;
          });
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
  if (detail::collideObstacle(*obstacle, *c.query, req, res, &region, *c.data) == 0) return false;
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

using DistanceContext = QueryContext<DistanceRequest, DistanceResult>;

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
  if (obstacle->aabbTree())
    compactDistance(*obstacle, *c.query, req, res, bound, *c.data);
  else {
    fcl::distance(sceneObject, c.query, req, res);
    // FCL's mesh-sphere distance gives each nearest point in its own object's frame.
    if (c.query->collisionGeometry()->getNodeType() == fcl::GEOM_SPHERE && res.min_distance > 0) {
      res.nearest_points[0] = obstacle->pose() * res.nearest_points[0];
      res.nearest_points[1] = c.query->getTransform() * res.nearest_points[1];
    }
  }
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
double pointBoxDistance(const Vec3& p, const Mat3& axis, const Vec3& centre, const Vec3& extent) {
  const Vec3 d = axis.transpose() * (p - centre);
  return (d.cwiseAbs() - extent).cwiseMax(0.0).norm();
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
  const bool coneFilter = request.surface.restricts();
  const double minDot = std::cos(request.surface.maxAngle);
  const Vec3 axis = request.surface.up.normalized();
  for (const auto& [lb, oi] : candidates) {
    if (lb > best) break;
    const Obstacle& o = scene.obstacle(static_cast<std::size_t>(oi));
    const Vec3 p_O = o.pose().inverse() * p_W;
    const int obstacleIndex = oi;  // (a structured binding cannot be captured in C++17)
    detail::withBvh(o, [&](const auto& bvh) {
      stack.clear();
      stack.emplace_back(pointBoxDistance(p_O, bvh.axis(0), bvh.centre(0), bvh.extent(0)), 0);
      while (!stack.empty()) {
        const auto [bound, id] = stack.back();
        stack.pop_back();
        if (bound > best) continue;
        if (bvh.leaf(id)) {
          const int t = bvh.primitive(id);
          if (coneFilter && o.worldNormals()[static_cast<std::size_t>(t)].dot(axis) < minDot) continue;
          const Vec3 q = closestPointOnTriangle(p_O, bvh.vertex(t, 0), bvh.vertex(t, 1), bvh.vertex(t, 2));
          const double d = (q - p_O).norm();
          // Ties go to the lower (obstacle, triangle) so results do not depend on BVH order.
          const bool better =
              d < best || (d == best && (bestObstacle < 0 || std::make_pair(obstacleIndex, t) <
                                                                 std::make_pair(bestObstacle, bestTriangle)));
          if (better) {
            best = d;
            bestObstacle = obstacleIndex;
            bestTriangle = t;
            bestPoint_O = q;
          }
          continue;
        }
        const int c1 = bvh.left(id), c2 = bvh.right(id);
        const double b1 = pointBoxDistance(p_O, bvh.axis(c1), bvh.centre(c1), bvh.extent(c1));
        const double b2 = pointBoxDistance(p_O, bvh.axis(c2), bvh.centre(c2), bvh.extent(c2));
        // Push the farther child first so the nearer one is explored first.
        if (b1 <= b2) {
          if (b2 <= best) stack.emplace_back(b2, c2);
          if (b1 <= best) stack.emplace_back(b1, c1);
        } else {
          if (b1 <= best) stack.emplace_back(b1, c1);
          if (b2 <= best) stack.emplace_back(b2, c2);
        }
      }
      return 0;
    });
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
