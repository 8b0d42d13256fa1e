#include <gtest/gtest.h>

#include <cmath>

#include "acyclic/core/error.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/equilibrium/contact_set.hpp"
#include "support/error_of.hpp"

using namespace acyclic;

namespace {

using acyclic::test::errorOf;  // support/error_of.hpp

TEST(ContactSet, FourUnitGeneratorsOnThePyramidEdges) {
  ContactSet cs;
  const Vec3 n = Vec3(0.1, -0.2, 1.0).normalized();
  cs.addPoint(Vec3(1, 2, 3), n, 0.5);
  const Mat3X U = cs.generatorDirections(0);
  ASSERT_EQ(U.cols(), 4);
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(U.col(j).norm(), 1.0, 1e-14);
    // On the friction cone's boundary: tangential / normal = mu.
    const double cn = U.col(j).dot(n);
    EXPECT_NEAR((U.col(j) - cn * n).norm() / cn, 0.5, 1e-12);
  }
  // Opposite pairs: u0 + u2 and u1 + u3 are along n.
  EXPECT_NEAR((U.col(0) + U.col(2)).normalized().dot(n), 1.0, 1e-12);
  EXPECT_NEAR((U.col(1) + U.col(3)).normalized().dot(n), 1.0, 1e-12);
  EXPECT_NEAR(U.col(0).dot(U.col(1)), U.col(1).dot(U.col(2)), 1e-12);  // evenly spread
  EXPECT_DOUBLE_EQ(cs.robustnessFactor(), 1.6);
}

TEST(ContactSet, TangentFallbackForNormalAlongY) {
  ContactSet cs(6);
  cs.addPoint(Vec3::Zero(), Vec3::UnitY(), 1.0);
  const Mat3X U = cs.generatorDirections(0);
  ASSERT_EQ(U.cols(), 6);
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(U.col(j).dot(Vec3::UnitY()), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(cs.robustnessFactor(), 6 * 1.0 / 2.0);
}

TEST(ContactSet, GeneratorMatrixIsForceAndMomentAboutTheOrigin) {
  ContactSet cs;
  cs.addPoint(Vec3(1, 0, 0), Vec3::UnitZ(), 0.3);
  cs.addPoint(Vec3(0, 1, 0), Vec3::UnitZ(), 0.3);
  const Mat6X G = cs.generatorMatrix();
  ASSERT_EQ(G.cols(), 8);
  for (int j = 0; j < 8; ++j) {
    const Vec3 p = j < 4 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    const Vec3 moment = G.col(j).tail<3>(), force = G.col(j).head<3>();
    EXPECT_TRUE(moment.isApprox(p.cross(force)));
  }
  const Vec3 o(0.5, 0.5, 2);
  const Mat6X Go = cs.generatorMatrix(o);
  const Vec3 moment = Go.col(5).tail<3>(), force = Go.col(5).head<3>();
  EXPECT_TRUE(moment.isApprox((Vec3(0, 1, 0) - o).cross(force)));
}

TEST(ContactSet, NonUnitNormalsAreNormalised) {
  ContactSet a, b;
  a.addPoint(Vec3::Zero(), Vec3(0, 0, 5), 0.5);
  b.addPoint(Vec3::Zero(), Vec3(0, 0, 1), 0.5);
  EXPECT_NEAR(a.points()[0].n.norm(), 1.0, 1e-15);
  EXPECT_TRUE(a.generatorMatrix().isApprox(b.generatorMatrix()));
}

TEST(ContactSet, SurfaceExpandsToFourCorners) {
  ContactSet cs;
  const Iso3 X_WC = makeIso(Vec3(1, 2, 0.1), Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX())));
  cs.addSurface(X_WC, 0.12, 0.07, 0.5);
  ASSERT_EQ(cs.size(), 4u);
  EXPECT_EQ(cs.numGenerators(), 16);
  Vec3 centre = Vec3::Zero();
  for (const auto& c : cs.points()) {
    EXPECT_TRUE(c.n.isApprox(X_WC.linear().col(2)));
    const Vec3 local = X_WC.inverse() * c.p;
    EXPECT_NEAR(std::abs(local.x()), 0.12, 1e-12);
    EXPECT_NEAR(std::abs(local.y()), 0.07, 1e-12);
    EXPECT_NEAR(local.z(), 0.0, 1e-12);
    centre += c.p / 4;
  }
  EXPECT_TRUE(centre.isApprox(X_WC.translation()));
}

TEST(ContactSet, BadInputIsRejectedWithTheField) {
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(errorOf([] { ContactSet cs(2); }), "generators_per_contact: expected an integer in [3, 64], got 2");
  ContactSet cs;
  EXPECT_EQ(errorOf([&] { cs.addPoint(Vec3(nan, 0, 0), Vec3::UnitZ(), 0.5); }),
            "p: contact point must be 3 finite numbers");
  EXPECT_EQ(errorOf([&] { cs.addPoint(Vec3::Zero(), Vec3(0, inf, 1), 0.5); }),
            "n: contact normal must be 3 finite numbers");
  EXPECT_EQ(errorOf([&] { cs.addPoint(Vec3::Zero(), Vec3::Zero(), 0.5); }), "n: contact normal has zero length");
  EXPECT_EQ(errorOf([&] { cs.addPoint(Vec3::Zero(), Vec3::UnitZ(), 0.0); }),
            "mu: friction coefficient must be finite and > 0, got 0.000000");
  EXPECT_EQ(errorOf([&] { cs.addPoint(Vec3::Zero(), Vec3::UnitZ(), -1.0); }),
            "mu: friction coefficient must be finite and > 0, got -1.000000");
  EXPECT_NE(errorOf([&] { cs.addPoint(Vec3::Zero(), Vec3::UnitZ(), nan); }).find("mu: friction coefficient"),
            std::string::npos);
  Iso3 bad = Iso3::Identity();
  bad.linear() *= 2.0;
  EXPECT_EQ(errorOf([&] { cs.addSurface(bad, 0.1, 0.1, 0.5); }),
            "placement: surface placement rotation is not a rotation matrix");
  EXPECT_EQ(errorOf([&] { cs.addSurface(Iso3::Identity(), 0.0, 0.1, 0.5); }),
            "half_size: sole half sizes must be finite and > 0");
  EXPECT_TRUE(cs.empty()) << "a rejected contact must not be added";
}

}  // namespace
