// Legged stances on uneven terrain (terrainStanceCase: 2-4 feet on flat, slightly rounded or
// tilted patches, the COM inside, near or outside the support): the dense backend against CLP
// on 24000 seeded stances, and one such stance, met by a planner run, that the dense simplex
// once answered wrongly.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "equilibrium/equilibrium_cases.hpp"
#include "equilibrium/equilibrium_checks.hpp"

using namespace acyclic;
using acyclic::testing::b0Tolerance;
using acyclic::testing::certify;

namespace {

// HyQ on the DARPA terrain: one foot on flat ground (normal off +z by 5e-8), two on the same
// 15 deg slope, the COM outside their triangle. The dense simplex returned b0 = +396 N
// ("in equilibrium"): a degenerate pivot on a 1.4e-7 element, then one on rounding noise.
TEST(TerrainStances, HyqComOutsideItsTriangleIsNotInEquilibrium) {
  ContactSet cs;
  cs.addPoint(Vec3(0.752412684083563, 0.6634799838066101, 0.20000003278255463),
              Vec3(-2.7755575615628914e-17, -4.967054029192397e-08, 0.9999999999999989), 0.5);
  cs.addPoint(Vec3(0.9856005840503402, -0.4264782663450303, 0.16576084867518975),
              Vec3(0.25882053230044233, -1.1102230246251565e-16, 0.9659254277943592), 0.5);
  cs.addPoint(Vec3(0.594345368624939, -0.23897000179899763, 0.18671187919723065),
              Vec3(0.2588197375683498, -6.85400684263815e-08, 0.96592564074314), 0.5);
  StaticEquilibrium eq(cs);
  EquilibriumRequest req;
  req.com = Vec3(0.9355304612639056, 0.138058118704727, 0.6324456249795462);
  req.mass = 86.774;
  req.wantPrimal = true;
  const double expected = -49.03836386;  // CLP, primal and dual LP
  for (auto be : {EquilibriumBackend::Dense, EquilibriumBackend::Clp, EquilibriumBackend::ClpDual}) {
    req.backend = be;
    const EquilibriumResult res = eq.solve(req);
    ASSERT_EQ(res.status, EquilibriumStatus::Optimal) << toString(be);
    EXPECT_NEAR(res.b0, expected, b0Tolerance(expected)) << toString(be);
    EXPECT_FALSE(res.equilibrium) << toString(be);
    EXPECT_FALSE(eq.checkStaticEquilibrium(req)) << toString(be);
    certify(eq, req, res, toString(be));
  }
}

// Whether the dense answer is CLP's: the same status, b0 within b0Tolerance, and the same
// verdict unless b0 is within that tolerance of 0.
bool sameAnswer(const EquilibriumResult& dense, const EquilibriumResult& clp) {
  if (dense.status != clp.status) return false;
  if (dense.status != EquilibriumStatus::Optimal) return true;
  const double tol = b0Tolerance(clp.b0);
  return std::abs(dense.b0 - clp.b0) <= tol && (dense.equilibrium == clp.equilibrium || std::abs(clp.b0) <= tol);
}

TEST(TerrainStances, DenseAgreesWithClp) {
  Rng rng(20261215);
  StaticEquilibrium eq;
  const int n = 24000;
  int disagreements = 0;
  int verdicts[5][3] = {};  // per number of feet: infeasible, optimal not in equilibrium, optimal in equilibrium
  std::ostringstream first;
  for (int i = 0; i < n; ++i) {
    auto c = acyclic::testing::terrainStanceCase(rng);
    if (i % 10 == 0) c.generators = 6 + 2 * (i / 10 % 2);
    eq.setContacts(c.contacts());
    auto req = c.request(EquilibriumBackend::Dense);
    req.wantPrimal = true;
    const EquilibriumResult dense = eq.solve(req);
    const EquilibriumResult clp = eq.solve(c.request(EquilibriumBackend::Clp));
    const int feet = static_cast<int>(c.p.size());
    verdicts[feet][clp.status != EquilibriumStatus::Optimal ? 0 : clp.equilibrium ? 2 : 1]++;
    std::ostringstream what;
    what << "case " << i << " (" << feet << " feet, mu " << c.mu << ", " << c.generators << " gen): dense "
         << toString(dense.status) << " b0 " << dense.b0 << ", clp " << toString(clp.status) << " b0 " << clp.b0;
    if (!sameAnswer(dense, clp)) {
      if (++disagreements <= 5) first << "\n  " << what.str();
      continue;
    }
    if (dense.status == EquilibriumStatus::Optimal) certify(eq, req, dense, what.str());
  }
  EXPECT_EQ(disagreements, 0) << "dense != clp on " << disagreements << " of " << n
                              << " stances, first:" << first.str();
  // Every number of feet meets both verdicts (and two feet, the infeasible LP), so the
  // comparison covers the supports' boundaries.
  for (int feet = 2; feet <= 4; ++feet) {
    EXPECT_GT(verdicts[feet][1], n / 60) << feet << " feet";
    EXPECT_GT(verdicts[feet][2], n / 60) << feet << " feet";
  }
  EXPECT_GT(verdicts[2][0], n / 60);
}

}  // namespace
