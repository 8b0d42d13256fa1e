#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "acyclic/core/error.hpp"
#include "acyclic/core/rng.hpp"
#include "acyclic/reachability/convex_hull.hpp"

using namespace acyclic;

namespace {
std::vector<Vec3> ballPoints(std::uint64_t seed, int n, const Vec3& centre = Vec3::Zero(), double r = 0.5) {
  Rng rng(seed);
  std::vector<Vec3> pts;
  while (static_cast<int>(pts.size()) < n) {
    const Vec3 p(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (p.norm() <= 1) pts.push_back(centre + r * p);
  }
  return pts;
}

// Every triangle's normal points away from the vertex centroid, and the mesh is closed
// (each undirected edge used by exactly two triangles, in opposite directions).
void expectClosedOutward(const ConvexPolytope& h) {
  Vec3 c = Vec3::Zero();
  for (const auto& v : h.mesh.vertices) c += v;
  c /= static_cast<double>(h.mesh.vertices.size());
  std::set<std::pair<int, int>> directed;
  for (std::size_t i = 0; i < h.mesh.triangles.size(); ++i) {
    const auto& t = h.mesh.triangles[i];
    EXPECT_GT(h.mesh.faceNormal(i).dot(h.mesh.vertices[t[0]] - c), 0) << "triangle " << i;
    EXPECT_NEAR(h.mesh.faceNormal(i).dot(h.planes[i].head<3>()), 1.0, 1e-9);
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(directed.emplace(t[k], t[(k + 1) % 3]).second);
  }
  for (const auto& e : directed) EXPECT_TRUE(directed.count({e.second, e.first})) << e.first << "-" << e.second;
}
}  // namespace

TEST(ConvexHull, CubeHasEightVerticesTwelveTrianglesUnitVolume) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  pts.emplace_back(0.5, 0.5, 0.5);  // interior
  pts.emplace_back(0.5, 0.5, 1.0);  // on a face
  const ConvexPolytope h = convexHull(pts);
  EXPECT_EQ(h.vertexCount(), 8);
  EXPECT_EQ(h.faceCount(), 12);
  EXPECT_NEAR(h.volume(), 1.0, 1e-12);
  expectClosedOutward(h);
  EXPECT_TRUE(h.contains(Vec3(0.5, 0.5, 0.5)));
  EXPECT_TRUE(h.contains(Vec3(1.0, 1.0, 1.0)));
  EXPECT_FALSE(h.contains(Vec3(1.0 + 1e-6, 0.5, 0.5)));
  EXPECT_NEAR(h.signedPlaneDistance(Vec3(2, 0.5, 0.5)), 1.0, 1e-12);
}

TEST(ConvexHull, EveryInputPointInsideTheHull) {
  const auto pts = ballPoints(3, 20000, Vec3(0.3, -0.2, -0.6));
  const ConvexPolytope h = convexHull(pts);
  for (const auto& p : pts) ASSERT_TRUE(h.contains(p, 1e-9));
  expectClosedOutward(h);
  // Close to the ball volume 4/3 pi r^3 from below.
  EXPECT_LT(h.volume(), 4.0 / 3.0 * M_PI * 0.125);
  EXPECT_GT(h.volume(), 0.95 * 4.0 / 3.0 * M_PI * 0.125);
}

TEST(ConvexHull, DegenerateInputIsAnErrorWithReason) {
  std::vector<Vec3> flat;
  for (int i = 0; i < 10; ++i) flat.emplace_back(i, i * i, 0.0);
  try {
    convexHull(flat);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("are they all in a plane"), std::string::npos) << e.what();
  }
  try {
    convexHull({Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("3 points given, at least 4 needed"), std::string::npos) << e.what();
  }
}

TEST(ConvexHullSimplification, ConservativeBoundedAndDeterministic) {
  const auto pts = ballPoints(11, 50000);
  const ConvexPolytope full = convexHull(pts);
  ASSERT_GT(full.faceCount(), 200);
  for (int faces : {4, 5, 12, 38, 100}) {
    SCOPED_TRACE(faces);
    const ConvexPolytope s = simplifyConvexHull(full, {faces});
    EXPECT_LE(s.faceCount(), faces);
    EXPECT_GE(s.faceCount(), 4);
    expectClosedOutward(s);
    // Vertices are a subset of the hull's vertices: the simplified volume lies inside.
    for (const auto& v : s.mesh.vertices) {
      bool found = false;
      for (const auto& w : full.mesh.vertices) found |= (v == w);
      EXPECT_TRUE(found);
      EXPECT_TRUE(full.contains(v, 1e-9));
    }
    EXPECT_LE(s.volume(), full.volume() + 1e-12);
    const ConvexPolytope again = simplifyConvexHull(full, {faces});
    ASSERT_EQ(again.mesh.vertices.size(), s.mesh.vertices.size());
    for (std::size_t i = 0; i < s.mesh.vertices.size(); ++i) EXPECT_EQ(again.mesh.vertices[i], s.mesh.vertices[i]);
  }
  // With the paper's 38 faces the simplified ball keeps most of the volume.
  const ConvexPolytope s38 = simplifyConvexHull(full, {38});
  EXPECT_EQ(s38.faceCount(), 38);
  EXPECT_GT(s38.volume(), 0.6 * full.volume());
}

TEST(ConvexHullSimplification, FewerThanFourFacesIsAnInputError) {
  const ConvexPolytope full = convexHull(ballPoints(1, 100));
  try {
    simplifyConvexHull(full, {3});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "faces");
    EXPECT_NE(e.message().find("at least 4 faces"), std::string::npos);
  }
}

TEST(ConvexHullSimplification, SmallHullUnchanged) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const ConvexPolytope h = convexHull(pts);
  EXPECT_EQ(simplifyConvexHull(h, {12}).faceCount(), 12);
  EXPECT_NEAR(simplifyConvexHull(h, {38}).volume(), 1.0, 1e-12);
  const ConvexPolytope h10 = simplifyConvexHull(h, {10});
  EXPECT_LE(h10.faceCount(), 10);
  EXPECT_GT(h10.volume(), 0.3);
}
