// Heap allocations of the scene hot paths, counted through the global operator new of this
// test binary (it only counts; behaviour is unchanged for the other tests).
#include <fcl/geometry/shape/box.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "acyclic/core/rng.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/scene/scene_query.hpp"

#include "support/counting_new.hpp"

using namespace acyclic;

TEST(SceneAllocations, NearestPointAndSetPoseAllocateNothingOnceWarm) {
  Scene s;
  Rng rng(11);
  s.add(Obstacle::box("floor", Vec3(4, 4, 0.1), makeIso(Vec3(0, 0, -0.05))));
  s.add(Obstacle("ball", makeSphereMesh(0.3, 24), makeIso(Vec3(0, -0.8, 0.6))));
  s.add(Obstacle::cylinder("pole", 0.05, 1.0, makeIso(Vec3(-0.6, 0.4, 0.5))));
  std::vector<Vec3> points;
  for (int k = 0; k < 200; ++k) points.emplace_back(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-0.2, 1.2));
  SceneQueryData data;
  NearestPointResult r;
  NearestPointRequest request;
  for (const Vec3& p : points) nearestSurfacePoint(s, p, request, r, data);  // warm the scratch
  const long long before = acyclic::test::heapAllocations();
  int found = 0;
  for (const Vec3& p : points) found += nearestSurfacePoint(s, p, request, r, data) ? 1 : 0;
  for (int k = 0; k < 50; ++k) s.setPose("pole", makeIso(Vec3(rng.uniform(-1, 1), 0.4, 0.5)));
  EXPECT_EQ(acyclic::test::heapAllocations() - before, 0);
  EXPECT_EQ(found, 200);
}

TEST(SceneAllocations, CollisionAllocatesOnlyInsideFcl) {
  // Our part (callbacks, results, hits) reuses its buffers; FCL's narrow phase allocates a
  // few blocks per candidate pair (libccd objects). Bound it so a regression (e.g. a BVH
  // copied per query) shows up.
  Scene s;
  s.add(Obstacle::box("floor", Vec3(4, 4, 0.1), makeIso(Vec3(0, 0, -0.05))));
  fcl::CollisionObjectd box(std::make_shared<fcl::Boxd>(0.1, 0.1, 0.1), makeIso(Vec3(0, 0, 0.02)));
  box.computeAABB();
  SceneQueryData data;
  CollisionResult r;
  CollisionRequest request;
  request.maxContacts = 4;
  collide(s, box, request, r, data);
  const long long before = acyclic::test::heapAllocations();
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(collide(s, box, request, r, data));
  EXPECT_LE(acyclic::test::heapAllocations() - before, 100 * 8);
  DistanceResult d;
  distance(s, box, DistanceRequest{}, d, data);
  const long long beforeDistance = acyclic::test::heapAllocations();
  for (int k = 0; k < 100; ++k) distance(s, box, DistanceRequest{}, d, data);
  EXPECT_LE(acyclic::test::heapAllocations() - beforeDistance, 100 * 8);
}
