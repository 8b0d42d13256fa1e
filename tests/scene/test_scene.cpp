#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <gtest/gtest.h>

#include "scene/obstacle_bvh.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/rng.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/scene/scene.hpp"
#include "acyclic/scene/scene_query.hpp"
#include "support/error_of.hpp"

using namespace acyclic;

namespace {
fcl::CollisionObjectd boxCollisionObject(const Vec3& size, const Iso3& X) {
  fcl::CollisionObjectd o(std::make_shared<fcl::Boxd>(size), X);
  o.computeAABB();
  return o;
}

using acyclic::test::errorOf;  // support/error_of.hpp
}  // namespace

TEST(Obstacle, BoxIsTwelveTrianglesWithOutwardWorldNormals) {
  const Iso3 X = makeIso(Vec3(1, 2, 3), Quat(Eigen::AngleAxisd(0.7, Vec3(1, 1, 0).normalized())));
  const Obstacle o = Obstacle::box("b", Vec3(0.4, 0.6, 0.8), X);
  EXPECT_EQ(o.kind(), ObstacleKind::Box);
  EXPECT_EQ(o.triangleCount(), 12u);
  ASSERT_EQ(o.worldNormals().size(), 12u);
  EXPECT_TRUE(o.primitiveSize().isApprox(Vec3(0.4, 0.6, 0.8)));
  for (std::size_t i = 0; i < 12; ++i) {
    const auto& t = o.worldMesh().triangles[i];
    const Vec3 c = (o.worldMesh().vertices[t[0]] + o.worldMesh().vertices[t[1]] + o.worldMesh().vertices[t[2]]) / 3;
    EXPECT_NEAR(o.worldNormals()[i].norm(), 1.0, 1e-12);
    EXPECT_GT(o.worldNormals()[i].dot(c - X.translation()), 0.1) << "triangle " << i;
    // World mesh = X * local mesh, same indices.
    EXPECT_TRUE(o.worldMesh().vertices[t[0]].isApprox(X * o.localMesh().vertices[t[0]]));
  }
  EXPECT_TRUE(o.bounds().contains(X.translation()));
  EXPECT_TRUE(o.collisionObject().getTransform().isApprox(X));
  EXPECT_EQ(o.bvh()->num_tris, 12);
  EXPECT_FALSE(o.friction().has_value());
  EXPECT_TRUE(o.contact());
}

TEST(Obstacle, CylinderTessellation) {
  const Obstacle o = Obstacle::cylinder("c", 0.1, 2.0);
  EXPECT_EQ(o.triangleCount(), static_cast<std::size_t>(4 * kCylinderFacets));
  EXPECT_TRUE(o.primitiveSize().isApprox(Vec3(0.2, 0.2, 2.0)));
  EXPECT_NEAR(o.bounds().max().z(), 1.0, 1e-12);
  EXPECT_NEAR(o.bounds().max().x(), 0.1, 1e-12);
}

// A mesh of more than kCompactBvhTriangles gets the compact hierarchy: one leaf per triangle,
// every node's box containing the triangles under it, children counts adding up; and the
// scene's distance query on it equals the brute-force minimum over the triangles.
TEST(Obstacle, LargeMeshBoundingVolumesContainTheirTriangles) {
  TriangleMesh terrain;
  const int n = 182;  // 66 248 triangles, rotated grid: far from axis-aligned triangles
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      terrain.vertices.emplace_back(0.007 * i + 0.002 * j, 0.007 * j - 0.0025 * i, 0.03 * std::sin(0.1 * i + 0.07 * j));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + (n + 1);
      terrain.triangles.emplace_back(a, b, b + 1);
      terrain.triangles.emplace_back(a, b + 1, a + 1);
    }
  const int T = static_cast<int>(terrain.triangles.size());
  ASSERT_GT(terrain.triangles.size(), kCompactBvhTriangles);
  const Obstacle o("terrain", terrain);
  ASSERT_EQ(o.bvh(), nullptr);
  ASSERT_NE(o.aabbTree(), nullptr);
  const auto& nodes = o.aabbTree()->nodes;
  ASSERT_EQ(nodes.size(), 2 * terrain.triangles.size() - 1);
  std::vector<int> leafOf(terrain.triangles.size(), -1);
  std::vector<std::pair<int, int>> stack{{0, -1}};  // (node, parent)
  while (!stack.empty()) {
    const auto [i, parent] = stack.back();
    stack.pop_back();
    const detail::AabbNode& node = nodes[static_cast<std::size_t>(i)];
    if (parent >= 0) {  // inside its parent's box
      const detail::AabbNode& up = nodes[static_cast<std::size_t>(parent)];
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(node.lo[k], up.lo[k]);
        EXPECT_LE(node.hi[k], up.hi[k]);
      }
    }
    if (node.count == 1) {
      ASSERT_GE(node.child, 0);
      ASSERT_LT(node.child, T);
      EXPECT_EQ(leafOf[static_cast<std::size_t>(node.child)], -1) << "triangle in two leaves";
      leafOf[static_cast<std::size_t>(node.child)] = i;
      for (int c = 0; c < 3; ++c) {
        const Vec3& v =
            terrain.vertices[static_cast<std::size_t>(terrain.triangles[static_cast<std::size_t>(node.child)][c])];
        for (int k = 0; k < 3; ++k) {
          EXPECT_LT(node.lo[k], v[k]) << "node " << i;
          EXPECT_GT(node.hi[k], v[k]) << "node " << i;
        }
      }
      continue;
    }
    ASSERT_GT(node.child, i);
    ASSERT_LT(node.child + 1, static_cast<int>(nodes.size()));
    EXPECT_EQ(nodes[static_cast<std::size_t>(node.child)].count + nodes[static_cast<std::size_t>(node.child) + 1].count,
              node.count);
    stack.emplace_back(node.child, i);
    stack.emplace_back(node.child + 1, i);
  }
  EXPECT_EQ(nodes[0].count, T);
  EXPECT_EQ(std::count(leafOf.begin(), leafOf.end(), -1), 0) << "triangles without a leaf";
  Scene scene;
  scene.add(o);
  SceneQueryData data;
  DistanceRequest req;
  DistanceResult res;
  Rng rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 p(rng.uniform(0, 1.2), rng.uniform(-0.3, 1.0), rng.uniform(0.08, 0.3));
    fcl::CollisionObjectd probe(std::make_shared<fcl::Sphered>(0.02), fcl::Transform3d(Eigen::Translation3d(p)));
    probe.computeAABB();
    const double d = distance(scene, probe, req, res, data);
    double brute = HUGE_VAL;
    for (const auto& t : terrain.triangles)
      brute = std::min(
          brute, (closestPointOnTriangle(p, terrain.vertices[t[0]], terrain.vertices[t[1]], terrain.vertices[t[2]]) - p)
                     .norm());
    EXPECT_NEAR(d, brute - 0.02, 1e-6) << "trial " << trial;
  }
}

TEST(Obstacle, RejectsBadInput) {
  EXPECT_EQ(errorOf([] { Obstacle::box("b", Vec3(1, -1, 1)); }), "b: box size must be three positive numbers");
  EXPECT_EQ(errorOf([] { Obstacle::cylinder("c", 0.0, 1.0); }), "c: cylinder radius must be positive");
  EXPECT_EQ(errorOf([] { Obstacle::cylinder("c", 1.0, NAN); }), "c: cylinder length must be positive");
  EXPECT_EQ(errorOf([] { Obstacle("m", TriangleMesh{}); }), "m: obstacle has no triangles");
  EXPECT_EQ(errorOf([] { Obstacle("", makeBoxMesh(Vec3::Ones())); }), "name: obstacle name must not be empty");
  Obstacle o = Obstacle::box("b", Vec3::Ones());
  EXPECT_EQ(errorOf([&] { o.setFriction(-0.1); }), "b: friction must be a finite number >= 0");
  o.setFriction(0.5);
  EXPECT_EQ(*o.friction(), 0.5);
}

TEST(Scene, AddFindRemoveAndCounts) {
  Scene s;
  EXPECT_TRUE(s.empty());
  EXPECT_TRUE(s.bounds().isEmpty());
  s.add(Obstacle::box("a", Vec3::Ones(), makeIso(Vec3(0, 0, 0))));
  s.add(Obstacle::cylinder("b", 0.5, 1.0, makeIso(Vec3(3, 0, 0))));
  s.add(Obstacle::box("c", Vec3::Ones(), makeIso(Vec3(0, 5, 0))));
  EXPECT_EQ(s.size(), 3u);
  EXPECT_EQ(s.triangleCount(), 12u + 4 * kCylinderFacets + 12u);
  EXPECT_TRUE(s.bounds().min().isApprox(Vec3(-0.5, -0.5, -0.5)));
  EXPECT_TRUE(s.bounds().max().isApprox(Vec3(3.5, 5.5, 0.5)));
  EXPECT_EQ(s.obstacle("b").index(), 1);
  EXPECT_EQ(s.broadPhase().size(), 3u);

  EXPECT_EQ(errorOf([&] { s.add(Obstacle::box("a", Vec3::Ones())); }), "obstacles: duplicate obstacle name 'a'");
  EXPECT_EQ(errorOf([&] { s.obstacle("zz"); }), "obstacle: unknown obstacle 'zz' (scene has: a, b, c)");
  EXPECT_EQ(errorOf([&] { s.remove("zz"); }), "obstacle: unknown obstacle 'zz' (scene has: a, b, c)");
  EXPECT_EQ(errorOf([&] { s.setPose("zz", Iso3::Identity()); }),
            "obstacle: unknown obstacle 'zz' (scene has: a, b, c)");

  s.remove("a");
  EXPECT_EQ(s.size(), 2u);
  EXPECT_EQ(s.broadPhase().size(), 2u);
  EXPECT_EQ(s.obstacle("b").index(), 0);
  EXPECT_EQ(s.obstacle("c").index(), 1);
  EXPECT_FALSE(s.contains("a"));
  EXPECT_EQ(s.find("c"), 1);
}

TEST(Scene, EditsUpdateTheBroadPhase) {
  Scene s;
  s.add(Obstacle::box("floor", Vec3(4, 4, 0.1), makeIso(Vec3(0, 0, -0.05))));
  SceneQueryData data;
  CollisionResult r;
  const fcl::CollisionObjectd probe = boxCollisionObject(Vec3(0.2, 0.2, 0.2), makeIso(Vec3(5, 0, 0)));
  EXPECT_FALSE(collide(s, probe, CollisionRequest{}, r, data));

  // Added after construction: found without any rebuild call.
  s.add(Obstacle::box("step", Vec3(0.4, 0.4, 0.15), makeIso(Vec3(5, 0, 0.05))));
  ASSERT_TRUE(collide(s, probe, CollisionRequest{}, r, data));
  EXPECT_EQ(r.obstacle, 1);

  // Moved away: the broad phase follows, and so do the world mesh and normals.
  const Iso3 X = makeIso(Vec3(-5, 0, 0.075), Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX())));
  s.setPose("step", X);
  EXPECT_FALSE(collide(s, probe, CollisionRequest{}, r, data));
  const fcl::CollisionObjectd probe2 = boxCollisionObject(Vec3(0.2, 0.2, 0.2), makeIso(Vec3(-5, 0, 0.1)));
  ASSERT_TRUE(collide(s, probe2, CollisionRequest{}, r, data));
  EXPECT_EQ(r.obstacle, 1);
  const Obstacle& step = s.obstacle("step");
  EXPECT_TRUE(step.pose().isApprox(X));
  EXPECT_TRUE(step.bounds().center().isApprox(Vec3(-5, 0, 0.075), 1e-12));
  EXPECT_TRUE(step.worldMesh().vertices[0].isApprox(X * step.localMesh().vertices[0]));
  EXPECT_TRUE(step.worldNormals()[0].isApprox(X.linear() * makeBoxMesh(Vec3(0.4, 0.4, 0.15)).faceNormal(0)));
  NearestPointResult n;
  ASSERT_TRUE(nearestSurfacePoint(s, Vec3(-5, 0, 0.5), NearestPointRequest{}, n, data));
  EXPECT_EQ(n.obstacle, 1);
  EXPECT_NEAR(n.distance, 0.5 - 0.275, 1e-12);  // rotated: the 0.4 side is now vertical

  EXPECT_EQ(errorOf([&] {
              Iso3 bad = Iso3::Identity();
              bad.translation().x() = NAN;
              s.setPose("step", bad);
            }),
            "step: obstacle pose is not finite");

  // Removed: gone from the broad phase.
  s.remove("step");
  EXPECT_FALSE(collide(s, probe2, CollisionRequest{}, r, data));
  EXPECT_EQ(s.triangleCount(), 12u);
}

TEST(Scene, CloneIsIndependent) {
  Scene s;
  s.add(Obstacle::box("a", Vec3::Ones()));
  Scene c = s.clone();
  c.setPose("a", makeIso(Vec3(10, 0, 0)));
  c.add(Obstacle::box("b", Vec3::Ones()));
  EXPECT_EQ(s.size(), 1u);
  EXPECT_TRUE(s.obstacle("a").pose().isApprox(Iso3::Identity()));
  EXPECT_EQ(s.obstacle("a").bvh(), c.obstacle("a").bvh());  // immutable BVH shared
  SceneQueryData data;
  CollisionResult r;
  EXPECT_TRUE(
      collide(c, boxCollisionObject(Vec3::Constant(0.1), makeIso(Vec3(10.5, 0, 0))), CollisionRequest{}, r, data));
  EXPECT_FALSE(
      collide(s, boxCollisionObject(Vec3::Constant(0.1), makeIso(Vec3(10.5, 0, 0))), CollisionRequest{}, r, data));
}

TEST(Scene, CollisionIsSurfaceBased) {
  // Documented behaviour: obstacles are triangle surfaces, an object strictly inside a
  // closed obstacle does not touch any triangle.
  Scene s;
  s.add(Obstacle::box("big", Vec3::Ones()));
  SceneQueryData data;
  CollisionResult r;
  EXPECT_FALSE(collide(s, boxCollisionObject(Vec3::Constant(0.1), Iso3::Identity()), CollisionRequest{}, r, data));
  NearestPointResult n;
  ASSERT_TRUE(nearestSurfacePoint(s, Vec3::Zero(), NearestPointRequest{}, n, data));
  EXPECT_NEAR(n.distance, 0.5, 1e-12);
}
