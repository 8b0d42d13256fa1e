#include <gtest/gtest.h>

#include <cmath>

#include "acyclic/core/error.hpp"
#include "acyclic/equilibrium/static_equilibrium.hpp"

using namespace acyclic;

namespace {

const EquilibriumBackend kBackends[] = {EquilibriumBackend::Dense, EquilibriumBackend::Clp,
                                        EquilibriumBackend::ClpDual};
constexpr double kInf = std::numeric_limits<double>::infinity();

EquilibriumRequest request(const Vec3& com, double mass, EquilibriumBackend backend) {
  EquilibriumRequest r;
  r.com = com, r.mass = mass, r.backend = backend, r.wantPrimal = true;
  return r;
}

ContactSet square(double half, double mu) {
  ContactSet cs;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) cs.addPoint(Vec3(sx * half, sy * half, 0), Vec3::UnitZ(), mu);
  return cs;
}

TEST(StaticEquilibrium, SymmetricSquareSharesTheWeightEqually) {
  // By symmetry every generator carries the same beta; the normal parts sum to m g.
  const double m = 50, mu = 0.5, g = 9.81;
  StaticEquilibrium eq(square(0.3, mu));
  for (auto be : kBackends) {
    const auto res = eq.solve(request(Vec3(0, 0, 0.8), m, be));
    ASSERT_EQ(res.status, EquilibriumStatus::Optimal) << toString(be);
    const double expected = m * g * std::sqrt(1 + mu * mu) / 16;
    EXPECT_NEAR(res.b0, expected, 1e-9 * expected) << toString(be);
    EXPECT_NEAR(res.robustness, 1.6 * res.b0, 1e-12 * expected);
    EXPECT_TRUE(res.equilibrium);
    ASSERT_EQ(res.beta.size(), 16);
    EXPECT_NEAR(res.beta.minCoeff(), expected, 1e-8 * expected);
    EXPECT_TRUE(robustEnough(res, 20.0));
    EXPECT_FALSE(robustEnough(res, res.robustness * 1.001));
  }
}

TEST(StaticEquilibrium, ComOutsideTheSupportIsNotInEquilibrium) {
  StaticEquilibrium eq(square(0.3, 0.5));
  for (auto be : kBackends) {
    const auto res = eq.solve(request(Vec3(0.5, 0, 0.8), 50, be));
    ASSERT_EQ(res.status, EquilibriumStatus::Optimal) << toString(be);
    EXPECT_LT(res.b0, 0.0);
    EXPECT_FALSE(res.equilibrium);
    EXPECT_FALSE(robustEnough(res, 2.0));
    EXPECT_FALSE(robustEnough(res, -1e9)) << "not in equilibrium whatever the threshold";
    EXPECT_FALSE(eq.checkStaticEquilibrium(request(Vec3(0.5, 0, 0.8), 50, be)));
    EXPECT_TRUE(eq.checkStaticEquilibrium(request(Vec3(0.1, 0.1, 0.8), 50, be)));
  }
}

TEST(StaticEquilibrium, NoContactsIsInfeasible) {
  StaticEquilibrium eq{ContactSet()};
  for (auto be : kBackends) {
    const auto res = eq.solve(request(Vec3(0, 0, 1), 10, be));
    EXPECT_EQ(res.status, EquilibriumStatus::Infeasible);
    EXPECT_EQ(res.b0, -kInf);
    EXPECT_EQ(res.robustness, -kInf);
    EXPECT_FALSE(res.equilibrium);
    EXPECT_EQ(res.beta.size(), 0);
    EXPECT_FALSE(eq.checkStaticEquilibrium(request(Vec3(0, 0, 1), 10, be)));
  }
  StaticEquilibrium defaulted;
  EXPECT_EQ(defaulted.solve(request(Vec3(0, 0, 1), 10, EquilibriumBackend::Dense)).status,
            EquilibriumStatus::Infeasible);
}

TEST(StaticEquilibrium, OnePointHoldsOnlyTheComRightAboveIt) {
  ContactSet cs;
  cs.addPoint(Vec3(0.2, -0.1, 0.05), Vec3::UnitZ(), 0.5);
  StaticEquilibrium eq(cs);
  for (auto be : kBackends) {
    const auto above = eq.solve(request(Vec3(0.2, -0.1, 1.0), 20, be));
    ASSERT_EQ(above.status, EquilibriumStatus::Optimal) << toString(be);
    EXPECT_NEAR(above.b0, 20 * 9.81 * std::sqrt(1.25) / 4, 1e-7) << toString(be);
    const auto off = eq.solve(request(Vec3(0.25, -0.1, 1.0), 20, be));
    EXPECT_EQ(off.status, EquilibriumStatus::Infeasible) << toString(be);
    EXPECT_FALSE(off.equilibrium);
  }
}

TEST(StaticEquilibrium, CollinearPointsNeedTheComInTheirVerticalPlane) {
  ContactSet cs;
  for (double x : {-0.4, 0.1, 0.4}) cs.addPoint(Vec3(x, 0.0, 0.0), Vec3::UnitZ(), 0.6);
  StaticEquilibrium eq(cs);
  for (auto be : kBackends) {
    const auto in = eq.solve(request(Vec3(0.05, 0.0, 0.7), 30, be));
    ASSERT_EQ(in.status, EquilibriumStatus::Optimal) << toString(be);
    EXPECT_GT(in.b0, 0.0);
    EXPECT_TRUE(in.equilibrium);
    const auto off = eq.solve(request(Vec3(0.05, 0.02, 0.7), 30, be));
    EXPECT_EQ(off.status, EquilibriumStatus::Infeasible) << toString(be);
    EXPECT_EQ(off.b0, -kInf);
  }
}

TEST(StaticEquilibrium, SqueezingBetweenTwoWallsIsUnbounded) {
  // Opposing contacts: internal forces of any size are possible, so b0 has no upper bound.
  ContactSet cs;
  cs.addPoint(Vec3(0.5, 0, 1), Vec3(-1, 0, 0), 0.5);
  cs.addPoint(Vec3(-0.5, 0, 1), Vec3(1, 0, 0), 0.5);
  StaticEquilibrium eq(cs);
  for (auto be : kBackends) {
    const auto res = eq.solve(request(Vec3(0, 0, 1), 10, be));
    EXPECT_EQ(res.status, EquilibriumStatus::Unbounded) << toString(be);
    EXPECT_EQ(res.b0, kInf);
    EXPECT_TRUE(res.equilibrium);
    EXPECT_TRUE(robustEnough(res, 20.0));
  }
}

TEST(StaticEquilibrium, FarFromTheOriginGivesTheSameAnswer) {
  // The LP is solved about the contacts' centroid: translating everything changes nothing.
  const Vec3 shift(1000, -2000, 50);
  ContactSet a = square(0.3, 0.5), b;
  for (const auto& c : a.points()) b.addPoint(c.p + shift, c.n, c.mu);
  StaticEquilibrium ea(a), eb(b);
  for (auto be : kBackends) {
    const auto ra = ea.solve(request(Vec3(0.1, -0.05, 0.8), 40, be));
    const auto rb = eb.solve(request(Vec3(0.1, -0.05, 0.8) + shift, 40, be));
    EXPECT_NEAR(ra.b0, rb.b0, 1e-8 * std::abs(ra.b0)) << toString(be);
  }
}

TEST(StaticEquilibrium, DualIsAboutTheWorldOrigin) {
  ContactSet cs = square(0.3, 0.5);
  cs.addPoint(Vec3(0.5, 0, 0.9), Vec3(-1, 0, 0.2), 0.5);
  StaticEquilibrium eq(cs);
  for (auto be : kBackends) {
    const auto req = request(Vec3(0.35, 0.1, 0.8), 40, be);
    const auto res = eq.solve(req);
    ASSERT_EQ(res.status, EquilibriumStatus::Optimal);
    const Vec6 w = StaticEquilibrium::requiredWrench(req);
    const Mat6X& G = eq.generators();
    EXPECT_NEAR(w.dot(res.dual), res.b0, 1e-9 * (1 + std::abs(res.b0))) << toString(be);
    EXPECT_GE((G.transpose() * res.dual).minCoeff(), -1e-10) << toString(be);
    EXPECT_NEAR(G.rowwise().sum().dot(res.dual), 1.0, 1e-10) << toString(be);
  }
}

TEST(StaticEquilibrium, BadRequestsThrowNamingTheField) {
  StaticEquilibrium eq(square(0.3, 0.5));
  auto message = [&](EquilibriumRequest r) -> std::string {
    try {
      eq.solve(r);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EquilibriumRequest r = request(Vec3(0, 0, 1), 10, EquilibriumBackend::Dense);
  r.com.x() = std::nan("");
  EXPECT_EQ(message(r), "com: centre of mass must be 3 finite numbers");
  r = request(Vec3(0, 0, 1), 0.0, EquilibriumBackend::Dense);
  EXPECT_EQ(message(r), "mass: mass must be finite and > 0, got 0.000000");
  r = request(Vec3(0, 0, 1), 10, EquilibriumBackend::Dense);
  r.gravity.setZero();
  EXPECT_EQ(message(r), "gravity: gravity must be 3 finite numbers, not zero");
  r.gravity = Vec3(0, std::numeric_limits<double>::infinity(), -9.81);
  EXPECT_EQ(message(r), "gravity: gravity must be 3 finite numbers, not zero");
  EXPECT_THROW(eq.checkStaticEquilibrium(r), InputError);
}

TEST(StaticEquilibrium, BackendNames) {
  EXPECT_EQ(backendFromString("dense"), EquilibriumBackend::Dense);
  EXPECT_EQ(backendFromString("clp"), EquilibriumBackend::Clp);
  EXPECT_EQ(backendFromString("clp_dual"), EquilibriumBackend::ClpDual);
  try {
    backendFromString("qpoases");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "backend: expected 'dense', 'clp' or 'clp_dual', got 'qpoases'");
  }
  EXPECT_STREQ(toString(EquilibriumStatus::Unbounded), "unbounded");
}

TEST(StaticEquilibrium, RobustnessFactorFollowsTheGenerators) {
  ContactSet cs(8);
  cs.addPoint(Vec3::Zero(), Vec3::UnitZ(), 0.5);
  cs.addPoint(Vec3(1, 0, 0), Vec3::UnitZ(), 0.8);
  StaticEquilibrium eq(cs);
  EXPECT_DOUBLE_EQ(eq.robustnessFactor(), std::min(8 * 0.5 / 1.25, 8 * 0.8 / 1.64));
  EXPECT_EQ(eq.numGenerators(), 16);
}

}  // namespace
