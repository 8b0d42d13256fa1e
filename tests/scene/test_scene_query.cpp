#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/detail/traversal/collision/intersect.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <tuple>

#include "acyclic/core/rng.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/scene/scene_query.hpp"
#include "scene/bvh_query.hpp"

using namespace acyclic;

namespace {
// A 4 x 4 x 0.1 floor whose top face is the plane z = 0.
Scene floorScene() {
  Scene s;
  s.add(Obstacle::box("floor", Vec3(4, 4, 0.1), makeIso(Vec3(0, 0, -0.05))));
  return s;
}

fcl::CollisionObjectd boxObject(const Vec3& size, const Iso3& X) {
  fcl::CollisionObjectd o(std::make_shared<fcl::Boxd>(size), X);
  o.computeAABB();
  return o;
}

// A query object that is itself a mesh (robot links loaded from files are BVHs).
fcl::CollisionObjectd meshBoxObject(const Vec3& size, const Iso3& X) {
  Obstacle tmp("tmp", makeBoxMesh(size));
  fcl::CollisionObjectd o(tmp.bvh(), X);
  o.computeAABB();
  return o;
}

// An (n x n)-cell grid terrain over [-half, half]^2 with heights uniform in +-amplitude.
TriangleMesh bumpyTerrain(int n, double half, double amplitude, Rng& rng) {
  TriangleMesh terrain;
  const double h = 2 * half / n;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      terrain.vertices.emplace_back(-half + h * i, -half + h * j, amplitude * rng.uniform(-1, 1));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 1, d = c + 1;
      terrain.triangles.emplace_back(a, c, b);
      terrain.triangles.emplace_back(b, c, d);
    }
  return terrain;
}

// A random box (sides up to 0.3 m, height up to boxHeight), cylinder or sphere: kind % 3.
std::shared_ptr<fcl::CollisionGeometryd> randomPrimitive(int kind, Rng& rng, double boxHeight) {
  switch (kind % 3) {
    case 0:
      return std::make_shared<fcl::Boxd>(rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.3), rng.uniform(0.02, boxHeight));
    case 1:
      return std::make_shared<fcl::Cylinderd>(rng.uniform(0.01, 0.1), rng.uniform(0.02, 0.4));
    default:
      return std::make_shared<fcl::Sphered>(rng.uniform(0.01, 0.15));
  }
}

// Reference: nearest point by scanning every triangle of every obstacle.
double bruteForceNearest(const Scene& s, const Vec3& p, int& obstacle, int& triangle) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const TriangleMesh& m = s.obstacle(i).worldMesh();
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const auto& tri = m.triangles[t];
      const double d =
          (closestPointOnTriangle(p, m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]]) - p).norm();
      if (d < best) {
        best = d;
        obstacle = static_cast<int>(i);
        triangle = static_cast<int>(t);
      }
    }
  }
  return best;
}
}  // namespace

TEST(SceneQuery, BoxAbovePlaneIsFreeAtTheRightDistance) {
  const Scene s = floorScene();
  SceneQueryData data;
  for (const bool mesh : {false, true}) {
    SCOPED_TRACE(mesh ? "mesh query" : "primitive query");
    const Iso3 X = makeIso(Vec3(0.3, -0.2, 0.5));  // bottom face at z = 0.4
    const fcl::CollisionObjectd box = mesh ? meshBoxObject(Vec3(0.2, 0.2, 0.2), X) : boxObject(Vec3(0.2, 0.2, 0.2), X);
    CollisionResult cr;
    EXPECT_FALSE(collide(s, box, CollisionRequest{}, cr, data));
    EXPECT_EQ(cr.obstacle, -1);
    EXPECT_TRUE(cr.hits.empty());

    DistanceResult dr;
    EXPECT_NEAR(distance(s, box, DistanceRequest{}, dr, data), 0.4, 1e-6);
    EXPECT_FALSE(dr.collision);
    EXPECT_EQ(dr.obstacle, 0);
    EXPECT_NEAR(dr.pointScene.z(), 0.0, 1e-6);
    EXPECT_NEAR(dr.pointObject.z(), 0.4, 1e-6);
    // The witness points are in the world frame: the object's point lies under the box.
    EXPECT_NEAR(dr.pointObject.x(), 0.3, 0.1 + 1e-6);
    EXPECT_NEAR(dr.pointObject.y(), -0.2, 0.1 + 1e-6);
    ASSERT_GE(dr.triangle, 0);
    EXPECT_NEAR(s.obstacle("floor").worldNormals()[dr.triangle].z(), 1.0, 1e-9);

    DistanceRequest near;
    near.maxDistance = 0.3;  // nothing within 30 cm
    EXPECT_TRUE(std::isinf(distance(s, box, near, dr, data)));
    EXPECT_EQ(dr.obstacle, -1);
  }
}

TEST(SceneQuery, BoxThroughPlaneCollidesWithTheTopFace) {
  const Scene s = floorScene();
  SceneQueryData data;
  for (const bool mesh : {false, true}) {
    SCOPED_TRACE(mesh ? "mesh query" : "primitive query");
    // Spans z in [-0.03, 0.07]: crosses the top face only.
    const Iso3 X = makeIso(Vec3(0.5, 0.5, 0.02), Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ())));
    const fcl::CollisionObjectd box = mesh ? meshBoxObject(Vec3(0.1, 0.1, 0.1), X) : boxObject(Vec3(0.1, 0.1, 0.1), X);
    CollisionResult cr;
    ASSERT_TRUE(collide(s, box, CollisionRequest{}, cr, data));
    EXPECT_EQ(cr.obstacle, 0);
    EXPECT_EQ(cr.object, 0);
    ASSERT_EQ(cr.hits.size(), 1u);
    ASSERT_GE(cr.triangle, 0);
    ASSERT_LT(cr.triangle, 12);
    EXPECT_NEAR(s.obstacle(0).worldNormals()[cr.triangle].z(), 1.0, 1e-9) << "hit a face other than the top";
    if (mesh) {
      EXPECT_GE(cr.hits[0].objectPrimitive, 0);
    } else {
      EXPECT_EQ(cr.hits[0].objectPrimitive, -1);
    }

    // More hits when asked: the top face is two triangles, both crossed by a box at the centre.
    CollisionRequest many;
    many.maxContacts = 100;
    const fcl::CollisionObjectd centred = boxObject(Vec3(0.5, 0.5, 0.1), makeIso(Vec3(0, 0, 0.02)));
    ASSERT_TRUE(collide(s, centred, many, cr, data));
    EXPECT_EQ(cr.hits.size(), 2u);
    for (const auto& h : cr.hits) EXPECT_NEAR(s.obstacle(0).worldNormals()[h.triangle].z(), 1.0, 1e-9);

    DistanceResult dr;
    EXPECT_EQ(distance(s, box, DistanceRequest{}, dr, data), 0.0);
    EXPECT_TRUE(dr.collision);
    EXPECT_EQ(dr.obstacle, 0);
  }
}

TEST(SceneQuery, FiltersSelectObstacles) {
  Scene s = floorScene();
  Obstacle wall = Obstacle::box("wall", Vec3(0.1, 4, 2), makeIso(Vec3(1, 0, 1)));
  wall.setContact(false);
  s.add(std::move(wall));
  SceneQueryData data;
  // Touches the wall only.
  const fcl::CollisionObjectd box = boxObject(Vec3(0.2, 0.2, 0.2), makeIso(Vec3(1, 0, 1)));
  CollisionResult cr;
  ASSERT_TRUE(collide(s, box, CollisionRequest{}, cr, data));
  EXPECT_EQ(cr.obstacle, 1);
  CollisionRequest contactOnly;
  contactOnly.filter.contactOnly = true;
  EXPECT_FALSE(collide(s, box, contactOnly, cr, data));
  CollisionRequest floorOnly;
  floorOnly.filter.mask = {true, false};
  EXPECT_FALSE(collide(s, box, floorOnly, cr, data));
  CollisionRequest wallOnly;
  wallOnly.filter.mask = {false, true};
  EXPECT_TRUE(collide(s, box, wallOnly, cr, data));

  // Distance and nearest point skip the filtered wall: the floor is then nearest.
  DistanceRequest dreq;
  dreq.filter.contactOnly = true;
  DistanceResult dr;
  EXPECT_NEAR(distance(s, box, dreq, dr, data), 0.9, 1e-6);
  EXPECT_EQ(dr.obstacle, 0);
  NearestPointRequest nreq;
  nreq.filter.contactOnly = true;
  NearestPointResult nr;
  ASSERT_TRUE(nearestSurfacePoint(s, Vec3(0.9, 0, 1), nreq, nr, data));
  EXPECT_EQ(nr.obstacle, 0);
  EXPECT_NEAR(nr.distance, 1.0, 1e-12);
  ASSERT_TRUE(nearestSurfacePoint(s, Vec3(0.9, 0, 1), NearestPointRequest{}, nr, data));
  EXPECT_EQ(nr.obstacle, 1);
  EXPECT_NEAR(nr.distance, 0.05, 1e-12);
  EXPECT_TRUE(nr.normal.isApprox(Vec3(-1, 0, 0), 1e-12));
}

TEST(SceneQuery, SetOfObjectsReportsWhichObject) {
  const Scene s = floorScene();
  SceneQueryData data;
  std::vector<fcl::CollisionObjectd> objects;
  objects.push_back(boxObject(Vec3(0.1, 0.1, 0.1), makeIso(Vec3(0, 0, 1.0))));  // free
  objects.push_back(boxObject(Vec3(0.1, 0.1, 0.1), makeIso(Vec3(0, 0, 0.3))));  // free, nearest
  objects.push_back(boxObject(Vec3(0.1, 0.1, 0.1), makeIso(Vec3(1, 1, 0.0))));  // through the floor
  CollisionResult cr;
  ASSERT_TRUE(collide(s, objects, {}, CollisionRequest{}, cr, data));
  EXPECT_EQ(cr.object, 2);
  EXPECT_FALSE(collide(s, objects, {0, 1}, CollisionRequest{}, cr, data));
  DistanceResult dr;
  EXPECT_NEAR(distance(s, objects, {0, 1}, DistanceRequest{}, dr, data), 0.25, 1e-6);
  EXPECT_EQ(dr.object, 1);
  EXPECT_EQ(distance(s, objects, {}, DistanceRequest{}, dr, data), 0.0);
  EXPECT_EQ(dr.object, 2);
}

TEST(SceneQuery, NearestSurfacePointMatchesBruteForce) {
  Scene s;
  Rng rng(7);
  s.add(Obstacle::box("floor", Vec3(4, 4, 0.1), makeIso(Vec3(0, 0, -0.05))));
  s.add(Obstacle::box("crate", Vec3(0.5, 0.3, 0.4), makeIso(Vec3(0.5, 0.2, 0.2), rng.quaternion())));
  s.add(Obstacle::cylinder("pole", 0.05, 1.0, makeIso(Vec3(-0.6, 0.4, 0.5), rng.quaternion())));
  s.add(Obstacle("ball", makeSphereMesh(0.3, 24), makeIso(Vec3(0, -0.8, 0.6))));
  SceneQueryData data;
  NearestPointResult r;
  for (int k = 0; k < 500; ++k) {
    const Vec3 p(rng.uniform(-2.5, 2.5), rng.uniform(-2.5, 2.5), rng.uniform(-0.5, 1.5));
    int oi = -1, ti = -1;
    const double ref = bruteForceNearest(s, p, oi, ti);
    ASSERT_TRUE(nearestSurfacePoint(s, p, NearestPointRequest{}, r, data));
    ASSERT_NEAR(r.distance, ref, 1e-12) << "point " << p.transpose();
    EXPECT_NEAR((r.point - p).norm(), r.distance, 1e-12);
    // The reported point lies on the reported triangle (its plane, within its bounds).
    const Obstacle& o = s.obstacle(r.obstacle);
    const auto& tri = o.worldMesh().triangles[r.triangle];
    const Vec3& a = o.worldMesh().vertices[tri[0]];
    EXPECT_NEAR(o.worldNormals()[r.triangle].dot(r.point - a), 0.0, 1e-9);
    EXPECT_EQ(r.normal, o.worldNormals()[r.triangle]);
  }
  // "Within epsilon": nothing found beyond the search radius.
  NearestPointRequest eps;
  eps.maxDistance = 0.01;
  EXPECT_FALSE(nearestSurfacePoint(s, Vec3(0, 0, 0.02), eps, r, data));
  EXPECT_EQ(r.obstacle, -1);
  EXPECT_TRUE(nearestSurfacePoint(s, Vec3(1.5, -1.5, 0.005), eps, r, data));
  EXPECT_EQ(r.obstacle, 0);
  EXPECT_TRUE(r.point.isApprox(Vec3(1.5, -1.5, 0), 1e-12));
  EXPECT_TRUE(r.normal.isApprox(Vec3::UnitZ(), 1e-12));
}

TEST(SceneQuery, NearestPointWithinANormalCone) {
  // A crate on the floor: from beside the crate, the nearest surface is its side (normal
  // -x); restricted to upward-facing triangles it is the floor, or the crate's top from above.
  Scene s;
  s.add(Obstacle::box("floor", Vec3(4, 4, 0.1), makeIso(Vec3(0, 0, -0.05))));
  s.add(Obstacle::box("crate", Vec3(0.4, 0.4, 0.4), makeIso(Vec3(0.5, 0, 0.2))));
  SceneQueryData data;
  NearestPointResult r;
  NearestPointRequest up;
  up.surface.maxAngle = 0.5;
  ASSERT_TRUE(nearestSurfacePoint(s, Vec3(0.25, 0, 0.1), NearestPointRequest{}, r, data));
  EXPECT_EQ(r.obstacle, 1);
  EXPECT_TRUE(r.normal.isApprox(-Vec3::UnitX(), 1e-12));
  ASSERT_TRUE(nearestSurfacePoint(s, Vec3(0.25, 0, 0.1), up, r, data));
  EXPECT_EQ(r.obstacle, 0);
  EXPECT_NEAR(r.distance, 0.1, 1e-12);
  ASSERT_TRUE(nearestSurfacePoint(s, Vec3(0.45, 0, 0.5), up, r, data));
  EXPECT_EQ(r.obstacle, 1);
  EXPECT_NEAR(r.distance, 0.1, 1e-12);
  // Against brute force over the accepted triangles, tilted obstacles included.
  Rng rng(3);
  s.add(Obstacle::box("ramp", Vec3(1, 1, 0.1), makeIso(Vec3(-1, 0, 0.3), Quat(Eigen::AngleAxisd(0.3, Vec3::UnitY())))));
  s.add(Obstacle("ball", makeSphereMesh(0.3, 24), makeIso(Vec3(0, -1, 0.6))));
  const double minDot = std::cos(up.surface.maxAngle);
  for (int k = 0; k < 300; ++k) {
    const Vec3 p(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-0.2, 1.5));
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < s.size(); ++i) {
      const Obstacle& o = s.obstacle(i);
      for (std::size_t t = 0; t < o.triangleCount(); ++t) {
        if (o.worldNormals()[t].z() < minDot) continue;
        const auto& tri = o.worldMesh().triangles[t];
        const auto& v = o.worldMesh().vertices;
        best = std::min(best, (closestPointOnTriangle(p, v[tri[0]], v[tri[1]], v[tri[2]]) - p).norm());
      }
    }
    ASSERT_TRUE(nearestSurfacePoint(s, p, up, r, data));
    ASSERT_NEAR(r.distance, best, 1e-12) << p.transpose();
    EXPECT_GE(r.normal.z(), minDot);
  }
}

TEST(SceneQuery, NearestPointOfAnEmptySceneIsNotFound) {
  const Scene s;
  SceneQueryData data;
  NearestPointResult r;
  EXPECT_FALSE(nearestSurfacePoint(s, Vec3::Zero(), NearestPointRequest{}, r, data));
  EXPECT_TRUE(std::isinf(r.distance));
  CollisionResult cr;
  EXPECT_FALSE(collide(s, boxObject(Vec3::Ones(), Iso3::Identity()), CollisionRequest{}, cr, data));
}

TEST(ClosestPointOnTriangle, CoversEveryRegion) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(closestPointOnTriangle(Vec3(0.2, 0.2, 3), a, b, c).isApprox(Vec3(0.2, 0.2, 0)));  // face
  EXPECT_TRUE(closestPointOnTriangle(Vec3(-1, -1, 1), a, b, c).isApprox(a));                    // vertex a
  EXPECT_TRUE(closestPointOnTriangle(Vec3(2, -0.5, 0), a, b, c).isApprox(b));                   // vertex b
  EXPECT_TRUE(closestPointOnTriangle(Vec3(-0.5, 2, 0), a, b, c).isApprox(c));                   // vertex c
  EXPECT_TRUE(closestPointOnTriangle(Vec3(0.5, -1, 0), a, b, c).isApprox(Vec3(0.5, 0, 0)));     // edge ab
  EXPECT_TRUE(closestPointOnTriangle(Vec3(-1, 0.5, 0), a, b, c).isApprox(Vec3(0, 0.5, 0)));     // edge ac
  EXPECT_TRUE(closestPointOnTriangle(Vec3(1, 1, 0), a, b, c).isApprox(Vec3(0.5, 0.5, 0)));      // edge bc
  // Degenerate: all three on a line; the nearest point of the segment.
  const Vec3 q = closestPointOnTriangle(Vec3(0.5, 1, 0), a, b, Vec3(2, 0, 0));
  EXPECT_TRUE(q.isApprox(Vec3(0.5, 0, 0))) << q.transpose();
  EXPECT_TRUE(closestPointOnTriangle(Vec3(3, 3, 3), a, a, a).isApprox(a));
}

// Boxes, cylinders and spheres against mesh obstacles go through the project's BVH traversal
// (scene/bvh_query.hpp) instead of fcl::collide: the same yes/no as FCL's libccd solver on a
// bumpy terrain, over random shapes and placements, and a hit names a triangle the shape
// really touches (FCL's own test of that one triangle agrees).
TEST(SceneQuery, PrimitivesAgainstAMeshAgreeWithFcl) {
  Rng rng(9);
  const TriangleMesh terrain = bumpyTerrain(24, 1.2, 0.05, rng);
  Scene s;
  s.add(Obstacle("terrain", terrain));
  const fcl::CollisionObjectd& ob = s.obstacle(0).collisionObject();
  SceneQueryData data;
  CollisionRequest req;
  fcl::CollisionRequestd fr;
  int hits = 0, free = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const std::shared_ptr<fcl::CollisionGeometryd> g = randomPrimitive(trial, rng, 0.3);
    Iso3 X = Iso3::Identity();
    X.linear() = Quat(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized().toRotationMatrix();
    X.translation() = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.15, 0.25));
    fcl::CollisionObjectd o(g, X);
    o.computeAABB();
    CollisionResult r;
    const bool ours = collide(s, o, req, r, data);
    fcl::CollisionResultd res;
    const bool theirs = fcl::collide(&ob, &o, fr, res) > 0;
    EXPECT_EQ(ours, theirs) << "trial " << trial;
    if (ours) {
      ++hits;
      ASSERT_GE(r.triangle, 0);
      const auto& t = terrain.triangles[static_cast<std::size_t>(r.triangle)];
      TriangleMesh single;
      single.vertices = {terrain.vertices[t[0]], terrain.vertices[t[1]], terrain.vertices[t[2]]};
      single.triangles.emplace_back(0, 1, 2);
      const Obstacle one("triangle", single);
      fcl::CollisionResultd oneRes;
      EXPECT_GT(fcl::collide(&one.collisionObject(), &o, fr, oneRes), 0u) << "trial " << trial;
    } else {
      ++free;
    }
  }
  EXPECT_GT(hits, 300);
  EXPECT_GT(free, 300);
}

namespace {
double pointTriangleDistance(const Vec3& p, const Vec3 (&t)[3]) {
  return (closestPointOnTriangle(p, t[0], t[1], t[2]) - p).norm();
}
Vec3 randomPoint(Rng& rng, double r) { return Vec3(rng.uniform(-r, r), rng.uniform(-r, r), rng.uniform(-r, r)); }

// A ball of acceptable contact points.
struct BallRegion final : ContactRegion {
  Vec3 centre;
  double radius;
  BallRegion(const Vec3& c, double r) : centre(c), radius(r) {}
  double outside(const Vec3& p) const override { return std::max(0.0, (p - centre).norm() - radius); }
  bool containsBall(const Vec3& c, double r) const override { return (c - centre).norm() + r <= radius; }
};
}  // namespace

// The common points of two triangles (the contact-zone rule's touch points): each one lies on
// both triangles, there are none exactly when FCL's triangle test finds no intersection (on
// generic random pairs), and a coplanar overlap gives the overlap polygon.
TEST(TriangleIntersection, PointsLieOnBothTrianglesAndAgreeWithFcl) {
  Rng rng(21);
  int intersecting = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Vec3 P[3], Q[3];
    for (auto& v : P) v = randomPoint(rng, 1.0);
    const Vec3 shift = randomPoint(rng, 0.6);
    for (auto& v : Q) v = shift + randomPoint(rng, 0.8);
    Vec3 out[6];
    const int n = detail::triangleIntersection(P, Q, out);
    Vec3 c[2];
    unsigned int nc = 0;
    double depth = 0;
    Vec3 normal;
    const bool fcl =
        fcl::detail::Intersect<double>::intersect_Triangle(P[0], P[1], P[2], Q[0], Q[1], Q[2], c, &nc, &depth, &normal);
    EXPECT_EQ(n > 0, fcl) << "trial " << trial;
    intersecting += n > 0;
    for (int k = 0; k < n; ++k) {
      EXPECT_LT(pointTriangleDistance(out[k], P), 1e-9) << "trial " << trial;
      EXPECT_LT(pointTriangleDistance(out[k], Q), 1e-9) << "trial " << trial;
    }
  }
  EXPECT_GT(intersecting, 2000);
  EXPECT_LT(intersecting, 18000);

  // Coplanar: two overlapping triangles in z = 0; the overlap is the square [0, 1]^2 cut by
  // the diagonal, here the triangle (0,0) (1,0) (0,1) clipped by x <= 0.5.
  const Vec3 P[3] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  const Vec3 Q[3] = {Vec3(-1, -1, 0), Vec3(0.5, -1, 0), Vec3(0.5, 2, 0)};
  Vec3 out[6];
  const int n = detail::triangleIntersection(P, Q, out);
  ASSERT_GE(n, 3);
  double maxX = -1;
  for (int k = 0; k < n; ++k) {
    EXPECT_NEAR(out[k].z(), 0, 1e-12);
    EXPECT_LE(out[k].x(), 0.5 + 1e-12);
    maxX = std::max(maxX, out[k].x());
  }
  EXPECT_NEAR(maxX, 0.5, 1e-12);
  // Apart in the plane: nothing.
  const Vec3 R[3] = {Vec3(2, 2, 0), Vec3(3, 2, 0), Vec3(2, 3, 0)};
  EXPECT_EQ(detail::triangleIntersection(P, R, out), 0);
}

// A mesh foot (a box) 1 mm into a floor made of two large triangles: it touches the floor only
// along its footprint, so a ball zone about the footprint accepts it; a zone smaller than the
// footprint is left, at a floor point of the footprint's outline.
TEST(SceneQuery, MeshContactsOutsideAZoneAreTheCommonPoints) {
  TriangleMesh floor;
  floor.vertices = {Vec3(-2, -2, 0), Vec3(2, -2, 0), Vec3(2, 2, 0), Vec3(-2, 2, 0)};
  floor.triangles = {{0, 1, 2}, {0, 2, 3}};
  Scene s;
  s.add(Obstacle("floor", floor));
  const fcl::CollisionObjectd foot = meshBoxObject(Vec3(0.04, 0.04, 0.04), makeIso(Vec3(0.3, 0.1, 0.019)));
  SceneQueryData data;
  ContactOutsideRequest req;
  SceneHit hit;
  double outside = -1;
  EXPECT_FALSE(firstContactOutside(s, foot, req, BallRegion(Vec3(0.3, 0.1, 0), 0.04), hit, outside, data));
  ASSERT_TRUE(firstContactOutside(s, foot, req, BallRegion(Vec3(0.3, 0.1, 0), 0.01), hit, outside, data));
  EXPECT_EQ(hit.obstacle, 0);
  EXPECT_GE(hit.triangle, 0);
  EXPECT_GE(hit.objectPrimitive, 0);
  EXPECT_GT(outside, 0);
  EXPECT_LE(outside, std::sqrt(2.0) * 0.02 - 0.01 + 1e-9);
  EXPECT_NEAR(hit.point.z(), 0, 1e-9);
  EXPECT_LE(std::abs(hit.point.x() - 0.3), 0.02 + 1e-9);
  EXPECT_LE(std::abs(hit.point.y() - 0.1), 0.02 + 1e-9);
  // Lifted clear of the floor: nothing touches.
  const fcl::CollisionObjectd lifted = meshBoxObject(Vec3(0.04, 0.04, 0.04), makeIso(Vec3(0.3, 0.1, 0.021)));
  EXPECT_FALSE(firstContactOutside(s, lifted, req, BallRegion(Vec3(0.3, 0.1, 0), 0.001), hit, outside, data));
  // A filter that excludes the floor: nothing either.
  req.filter.mask = {false};
  EXPECT_FALSE(firstContactOutside(s, foot, req, BallRegion(Vec3(0.3, 0.1, 0), 0.01), hit, outside, data));
}

// The traversal that skips the zone's nodes finds a point outside exactly when brute force
// over every triangle pair does, on a bumpy terrain and random mesh boxes.
namespace {

// firstContactOutside's verdict on `o` against the reference verdict (a point of contact outside
// the zone or not), and the outside amount of the point it reports; counts each verdict.
void expectZoneVerdict(const Scene& s, const fcl::CollisionObjectd& o, const ContactOutsideRequest& req,
                       const BallRegion& zone, bool reference, SceneQueryData& data, int trial, int& outsideCount,
                       int& insideCount) {
  SceneHit hit;
  double outside = 0;
  const bool ours = firstContactOutside(s, o, req, zone, hit, outside, data);
  EXPECT_EQ(ours, reference) << "trial " << trial;
  if (ours) {
    EXPECT_NEAR(zone.outside(hit.point), outside, 1e-12);
  }
  (ours ? outsideCount : insideCount)++;
}

}  // namespace

TEST(SceneQuery, MeshContactsOutsideAZoneMatchBruteForce) {
  Rng rng(5);
  const TriangleMesh terrain = bumpyTerrain(12, 0.6, 0.04, rng);
  Scene s;
  s.add(Obstacle("terrain", terrain));
  SceneQueryData data;
  ContactOutsideRequest req;
  const TriangleMesh box = makeBoxMesh(Vec3(0.12, 0.05, 0.08));
  int outsideCount = 0, insideCount = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Iso3 X = Iso3::Identity();
    X.linear() = Quat(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized().toRotationMatrix();
    X.translation() = Vec3(rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4), rng.uniform(-0.05, 0.08));
    const fcl::CollisionObjectd o = meshBoxObject(Vec3(0.12, 0.05, 0.08), X);
    const BallRegion zone(X.translation() + Vec3(rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), -0.04),
                          rng.uniform(0.02, 0.12));
    bool brute = false;
    for (const auto& bt : box.triangles)
      for (const auto& tt : terrain.triangles) {
        const Vec3 P[3] = {terrain.vertices[tt[0]], terrain.vertices[tt[1]], terrain.vertices[tt[2]]};
        const Vec3 Q[3] = {X * box.vertices[bt[0]], X * box.vertices[bt[1]], X * box.vertices[bt[2]]};
        Vec3 out[6];
        const int k = detail::triangleIntersection(P, Q, out);
        for (int i = 0; i < k; ++i) brute = brute || zone.outside(out[i]) > 0;
      }
    expectZoneVerdict(s, o, req, zone, brute, data, trial, outsideCount, insideCount);
  }
  EXPECT_GT(outsideCount, 40);
  EXPECT_GT(insideCount, 40);
}

namespace {

// Where zone trials place their primitive (translation in [lo, hi]) and their ball zone (centre
// shifted by up to `shift` in x and y and `drop` down from it, radius in [rMin, rMax]).
struct ZoneTrials {
  Vec3 lo, hi;
  double boxHeight, shift, drop, rMin, rMax;
};

// Random boxes, cylinders and spheres (half of them rotated) under a random zone against the
// scene's obstacle 0: firstContactOutside finds a point outside the zone exactly when FCL's own
// collide() with contact points has one (what `acyclic verify` reads). Counts each verdict.
void expectZoneVerdictsAgreeWithFcl(const Scene& s, Rng& rng, int trials, const ZoneTrials& z, int& outsideCount,
                                    int& insideCount) {
  const fcl::CollisionObjectd& ob = s.obstacle(0).collisionObject();
  SceneQueryData data;
  ContactOutsideRequest req;
  for (int trial = 0; trial < trials; ++trial) {
    const std::shared_ptr<fcl::CollisionGeometryd> g = randomPrimitive(trial, rng, z.boxHeight);
    Iso3 X = Iso3::Identity();
    if (trial % 2)
      X.linear() = Quat(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized().toRotationMatrix();
    X.translation() =
        Vec3(rng.uniform(z.lo.x(), z.hi.x()), rng.uniform(z.lo.y(), z.hi.y()), rng.uniform(z.lo.z(), z.hi.z()));
    fcl::CollisionObjectd o(g, X);
    o.computeAABB();
    const BallRegion zone(
        X.translation() + Vec3(rng.uniform(-z.shift, z.shift), rng.uniform(-z.shift, z.shift), -z.drop),
        rng.uniform(z.rMin, z.rMax));
    fcl::CollisionRequestd fr(512, true);
    fcl::CollisionResultd res;
    bool theirs = false;
    if (fcl::collide(&ob, &o, fr, res) > 0)
      for (std::size_t k = 0; k < res.numContacts(); ++k) theirs = theirs || zone.outside(res.getContact(k).pos) > 0;
    ASSERT_LT(res.numContacts(), 512u) << "trial " << trial << ": FCL's contacts are not all known";
    expectZoneVerdict(s, o, req, zone, theirs, data, trial, outsideCount, insideCount);
  }
}

}  // namespace

// Primitives on a box obstacle (12 triangles).
TEST(SceneQuery, PrimitiveContactsOutsideAZoneAgreeWithFcl) {
  Scene s;
  s.add(Obstacle::box("step", Vec3(0.3, 1.0, 0.3), makeIso(Vec3(1.45, 0, 0.15))));
  Rng rng(17);
  int outsideCount = 0, insideCount = 0;
  expectZoneVerdictsAgreeWithFcl(s, rng, 3000,
                                 {Vec3(1.2, -0.6, 0.25), Vec3(1.7, 0.6, 0.35), 0.1, 0.05, 0.03, 0.02, 0.2},
                                 outsideCount, insideCount);
  EXPECT_GT(outsideCount, 100);
  EXPECT_GT(insideCount, 100);
}

// The same on a fine terrain (7 200 triangles, 2 cm cells), where most of the terrain's nodes
// under a primitive lie inside the zone and are not descended (meshShapeCollide's region
// pruning): the verdict is still FCL's.
TEST(SceneQuery, PrimitiveContactsOutsideAZoneAgreeWithFclOnAFineTerrain) {
  Rng rng(23);
  const TriangleMesh terrain = bumpyTerrain(60, 0.6, 0.01, rng);
  Scene s;
  s.add(Obstacle("terrain", terrain));
  int outsideCount = 0, insideCount = 0;
  expectZoneVerdictsAgreeWithFcl(s, rng, 600,
                                 {Vec3(-0.2, -0.2, 0.0), Vec3(0.2, 0.2, 0.04), 0.05, 0.02, 0.02, 0.03, 0.12},
                                 outsideCount, insideCount);
  EXPECT_GT(outsideCount, 60);
  EXPECT_GT(insideCount, 60);
}

// Every scene query on an obstacle stored with the compact hierarchy (obstacle_bvh.hpp) answers
// as on the same obstacle stored with FCL's: whether and where boxes, cylinders, spheres,
// capsules and meshes collide (all triangles, contact points), their distance, the nearest
// surface point, and the contact-zone verdict. The obstacle is placed off the origin and rotated.
TEST(SceneQuery, CompactHierarchyAnswersAsFcl) {
  Rng rng(31);
  const TriangleMesh terrain = bumpyTerrain(40, 1.0, 0.05, rng);
  const Iso3 X_WO = makeIso(Vec3(0.3, -0.2, 0.1), Quat(Eigen::AngleAxisd(0.4, Vec3(0.1, 0.2, 1).normalized())));
  Scene fclScene, compactScene;
  fclScene.add(Obstacle("terrain", terrain, X_WO, ObstacleKind::Mesh, BvhLayout::Fcl));
  compactScene.add(Obstacle("terrain", terrain, X_WO, ObstacleKind::Mesh, BvhLayout::Compact));
  ASSERT_NE(fclScene.obstacle(0).bvh(), nullptr);
  ASSERT_NE(compactScene.obstacle(0).aabbTree(), nullptr);
  SceneQueryData fd, cd;
  using Hit = std::tuple<int, int, double, double, double>;  // triangle, object triangle, point
  auto hitsOf = [](const CollisionResult& r) {
    std::vector<Hit> v;
    for (const SceneHit& h : r.hits)
      v.emplace_back(h.triangle, h.objectPrimitive, h.point.x(), h.point.y(), h.point.z());
    std::sort(v.begin(), v.end());
    return v;
  };
  int collisions = 0, free = 0, outside = 0;
  for (int trial = 0; trial < 1200; ++trial) {
    std::shared_ptr<fcl::CollisionGeometryd> g;
    const int kind = trial % 5;
    Iso3 X = Iso3::Identity();
    X.linear() = Quat(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized().toRotationMatrix();
    X.translation() = X_WO * Vec3(rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9), rng.uniform(-0.12, 0.2));
    fcl::CollisionObjectd o = meshBoxObject(Vec3(0.12, 0.05, 0.08), X);
    if (kind == 3) {
      o = fcl::CollisionObjectd(std::make_shared<fcl::Capsuled>(rng.uniform(0.01, 0.08), rng.uniform(0.02, 0.3)), X);
    } else if (kind < 3) {
      o = fcl::CollisionObjectd(randomPrimitive(kind, rng, 0.3), X);
    }
    o.computeAABB();
    const std::string at = "trial " + std::to_string(trial) + " kind " + std::to_string(kind);
    CollisionRequest first;
    CollisionResult fr, cr;
    const bool hit = collide(fclScene, o, first, fr, fd);
    EXPECT_EQ(collide(compactScene, o, first, cr, cd), hit) << at;
    (hit ? collisions : free)++;
    CollisionRequest all;
    all.maxContacts = 100000;
    for (const bool points : {false, true}) {
      all.contactPoints = points;
      collide(fclScene, o, all, fr, fd);
      collide(compactScene, o, all, cr, cd);
      const std::vector<Hit> a = hitsOf(fr), b = hitsOf(cr);
      ASSERT_EQ(a.size(), b.size()) << at << (points ? " with points" : "");
      for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(std::get<0>(a[k]), std::get<0>(b[k])) << at;
        EXPECT_EQ(std::get<1>(a[k]), std::get<1>(b[k])) << at;
        EXPECT_NEAR(std::get<2>(a[k]), std::get<2>(b[k]), 1e-9) << at;
        EXPECT_NEAR(std::get<3>(a[k]), std::get<3>(b[k]), 1e-9) << at;
        EXPECT_NEAR(std::get<4>(a[k]), std::get<4>(b[k]), 1e-9) << at;
      }
    }
    DistanceRequest dr;
    DistanceResult fdr, cdr;
    const double df = distance(fclScene, o, dr, fdr, fd), dc = distance(compactScene, o, dr, cdr, cd);
    // An intersection is distance 0 (FCL's distance misses a sphere cutting a triangle: its
    // sphere-triangle distance leaves the leaf's value unset).
    EXPECT_EQ(cdr.collision, hit) << at;
    if (hit) {
      EXPECT_EQ(dc, 0.0) << at;
    } else {
      EXPECT_NEAR(df, dc, 1e-6) << at;
      EXPECT_FALSE(fdr.collision) << at;
      EXPECT_NEAR((cdr.pointScene - cdr.pointObject).norm(), dc, 1e-6) << at;
      EXPECT_NEAR((fdr.pointScene - fdr.pointObject).norm(), df, 1e-6) << at;
      EXPECT_NEAR((fdr.pointScene - cdr.pointScene).norm(), 0.0, 1e-5) << at;
    }
    const Vec3 p = X.translation() + randomPoint(rng, 0.1);
    NearestPointRequest nr;
    NearestPointResult fn, cn;
    ASSERT_TRUE(nearestSurfacePoint(fclScene, p, nr, fn, fd));
    ASSERT_TRUE(nearestSurfacePoint(compactScene, p, nr, cn, cd));
    EXPECT_EQ(fn.distance, cn.distance) << at;
    // Ties go to the lower triangle; FCL's fitted boxes can exceed a tied triangle's distance by
    // a rounding error and hide it, the compact boxes are rounded outwards.
    EXPECT_LE(cn.triangle, fn.triangle) << at;
    const BallRegion zone(X.translation() + Vec3(0, 0, -0.03), rng.uniform(0.02, 0.15));
    ContactOutsideRequest zr;
    SceneHit fh, ch;
    double fo = 0, co = 0;
    const bool fOut = firstContactOutside(fclScene, o, zr, zone, fh, fo, fd);
    EXPECT_EQ(firstContactOutside(compactScene, o, zr, zone, ch, co, cd), fOut) << at;
    outside += fOut ? 1 : 0;
  }
  EXPECT_GT(collisions, 200);
  EXPECT_GT(free, 200);
  EXPECT_GT(outside, 50);
}
