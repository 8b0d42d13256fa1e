// The proof-only GJK of the sampling check: it never calls apart what FCL finds touching, and
// it calls apart nearly everything FCL finds apart; the edge walk of a hull's support finds the
// same extreme value as a scan of every vertex.
#include <gtest/gtest.h>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include <memory>

#include "acyclic/core/rng.hpp"
#include "acyclic/core/se3.hpp"
#include "reachability/convex_gjk.hpp"

using namespace acyclic;

namespace {
// A random blob: points on a squashed sphere with noise, so that its hull has many vertices.
std::vector<Vec3> blob(Rng& rng, int n) {
  const Vec3 axes(0.05 + 0.1 * rng.uniform(), 0.05 + 0.1 * rng.uniform(), 0.05 + 0.2 * rng.uniform());
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) {
    Vec3 d(rng.normal(), rng.normal(), rng.normal());
    p.push_back(d.normalized().cwiseProduct(axes) * (0.9 + 0.1 * rng.uniform()));
  }
  return p;
}

std::shared_ptr<fcl::CollisionGeometryd> fclConvex(const ConvexPolytope& hull) {
  auto v = std::make_shared<std::vector<fcl::Vector3d>>(hull.mesh.vertices.begin(), hull.mesh.vertices.end());
  auto f = std::make_shared<std::vector<int>>();
  for (const auto& t : hull.mesh.triangles) f->insert(f->end(), {3, t[0], t[1], t[2]});
  return std::make_shared<fcl::Convexd>(v, static_cast<int>(hull.mesh.triangles.size()), f, false);
}

Iso3 randomPlacement(Rng& rng, double spread) {
  Iso3 X = Iso3::Identity();
  X.linear() = Quat(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized().toRotationMatrix();
  X.translation() = spread * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  return X;
}

struct Shape {
  ConvexSupport support;
  std::shared_ptr<fcl::CollisionGeometryd> fcl;
};

Shape randomShape(Rng& rng, int kind) {
  switch (kind % 4) {
    case 0: {
      const ConvexPolytope hull = convexHull(blob(rng, 400));
      return {ConvexSupport::polytope(hull), fclConvex(hull)};
    }
    case 1: {
      const Vec3 h(0.02 + 0.1 * rng.uniform(), 0.02 + 0.1 * rng.uniform(), 0.02 + 0.1 * rng.uniform());
      return {ConvexSupport::box(h), std::make_shared<fcl::Boxd>(2 * h)};
    }
    case 2: {
      const double r = 0.02 + 0.1 * rng.uniform();
      return {ConvexSupport::sphere(r), std::make_shared<fcl::Sphered>(r)};
    }
    default: {
      const double r = 0.02 + 0.08 * rng.uniform(), h = 0.02 + 0.1 * rng.uniform();
      return {ConvexSupport::cylinder(r, h), std::make_shared<fcl::Cylinderd>(r, 2 * h)};
    }
  }
}
}  // namespace

TEST(ConvexGjk, EdgeWalkFindsTheExtremeVertex) {
  Rng rng(3);
  for (int shape = 0; shape < 5; ++shape) {
    const ConvexPolytope hull = convexHull(blob(rng, 2000));
    ASSERT_GT(hull.vertexCount(), 100);
    const ConvexSupport s = ConvexSupport::polytope(hull);
    int hint = 0;
    for (int i = 0; i < 2000; ++i) {
      const Vec3 d(rng.normal(), rng.normal(), rng.normal());
      double best = -1e300;
      for (const auto& v : hull.mesh.vertices) best = std::max(best, v.dot(d));
      EXPECT_DOUBLE_EQ(s.support(d, hint).dot(d), best) << "shape " << shape << " direction " << i;
    }
  }
}

TEST(ConvexGjk, ApartOnlyWhenFclMeasuresADistanceAndNearlyAlwaysThen) {
  Rng rng(11);
  fcl::DistanceRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  int apart = 0, provedApart = 0, touching = 0;
  for (int trial = 0; trial < 1200; ++trial) {
    const Shape a = randomShape(rng, trial), b = randomShape(rng, trial / 4);
    const Iso3 Xa = randomPlacement(rng, 0.15), Xb = randomPlacement(rng, 0.15);
    int ha = 0, hb = 0;
    const bool may = gjkMayIntersect(a.support, Xa, ha, b.support, Xb, hb);
    fcl::DistanceResultd result;
    fcl::distance(a.fcl.get(), Xa, b.fcl.get(), Xb, request, result);
    if (result.min_distance > 1e-6) {
      ++apart;
      provedApart += may ? 0 : 1;
    } else if (result.min_distance <= 0) {
      ++touching;
      EXPECT_TRUE(may) << "trial " << trial << ": proved apart, FCL distance " << result.min_distance;
    }
  }
  EXPECT_GT(apart, 200);
  EXPECT_GT(touching, 200);
  EXPECT_GE(provedApart, apart * 99 / 100) << provedApart << " of " << apart;
}

TEST(ConvexGjk, DeepAndGrazingContactsAreNeverProvedApart) {
  Rng rng(5);
  const ConvexPolytope hull = convexHull(blob(rng, 500));
  const ConvexSupport s = ConvexSupport::polytope(hull);
  const ConvexSupport box = ConvexSupport::box(Vec3(0.1, 0.1, 0.1));
  int ha = 0, hb = 0;
  // The same shape at the same place, and a box whose face just reaches the hull's extreme vertex.
  EXPECT_TRUE(gjkMayIntersect(s, Iso3::Identity(), ha, s, Iso3::Identity(), hb));
  double top = -1e300;
  for (const auto& v : hull.mesh.vertices) top = std::max(top, v.z());
  Iso3 X = Iso3::Identity();
  X.translation() = Vec3(0, 0, top + 0.1);  // the box's bottom face at z = top
  EXPECT_TRUE(gjkMayIntersect(s, Iso3::Identity(), ha, box, X, hb));
  X.translation().z() += 1e-3;
  EXPECT_FALSE(gjkMayIntersect(s, Iso3::Identity(), ha, box, X, hb));
}
