// Regression guard for Debian 12's CLP 1.17.6, whose ClpModel::addRows(CoinBuild&) throws
// CoinError ("Bad new rownum (less than current)") when a model is rebuilt with rows again, as
// the peer did for every query. The CLP backends reload one ClpSimplex per workspace with
// loadProblem; this solves many problems of growing and shrinking sizes on one workspace and
// requires every one to succeed with the dense solver's answer.
#include <gtest/gtest.h>

#include "equilibrium/equilibrium_cases.hpp"

using namespace acyclic;

namespace {

TEST(ClpBackend, ReusedWorkspaceSolvesChangingProblems) {
  Rng rng(7);
  StaticEquilibrium eq;
  const char* groups[] = {"point4", "hum_hand", "point1", "point3", "hum_feet", "point2"};
  int optimal = 0;
  for (int i = 0; i < 300; ++i) {
    const auto c = acyclic::testing::randomCase(rng, groups[i % 6]);
    eq.setContacts(c.contacts());
    for (int rep = 0; rep < 2; ++rep) {  // same contacts twice: a reload of the same size
      for (auto be : {EquilibriumBackend::Clp, EquilibriumBackend::ClpDual}) {
        const auto res = eq.solve(c.request(be));
        const auto ref = eq.solve(c.request(EquilibriumBackend::Dense));
        ASSERT_NE(res.status, EquilibriumStatus::NumericalFailure) << "case " << i << " " << toString(be);
        ASSERT_EQ(res.status, ref.status) << "case " << i << " " << toString(be);
        if (res.status == EquilibriumStatus::Optimal) {
          EXPECT_NEAR(res.b0, ref.b0, 1e-6 * std::abs(ref.b0) + 1e-6) << "case " << i;
          ++optimal;
        }
      }
      // LP (9) on CLP reuses the same model with another shape.
      EXPECT_EQ(eq.checkStaticEquilibrium(c.request(EquilibriumBackend::Clp)),
                eq.checkStaticEquilibrium(c.request(EquilibriumBackend::Dense)))
          << "case " << i;
    }
  }
  EXPECT_GT(optimal, 300);
}

}  // namespace
