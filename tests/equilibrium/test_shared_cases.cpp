// Cross-check against hpp-centroidal-dynamics (../shared/equilibrium/cases.json, 2000 cases):
// verdict == equilibrium_lp on every case, and r = k b0 == clp_LP's robustness within
// 1e-6 relative + 1e-6 absolute, for every backend (the two-point cases included: the
// ClpDual backend must pin the free direction of (11), see clp_solver.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "equilibrium/equilibrium_cases.hpp"

using namespace acyclic;
using acyclic::testing::EqCase;

namespace {

class SharedCases : public ::testing::TestWithParam<EquilibriumBackend> {
 protected:
  void SetUp() override {
    path_ = acyclic::testing::sharedCasesPath();
    if (path_.empty())
      GTEST_SKIP() << "equilibrium/cases.json not found (set ACYCLIC_EXTERNAL_DATA, docs/testing.md): skipped";
    cases_ = acyclic::testing::loadSharedCases(path_);
  }
  std::string path_;
  std::vector<EqCase> cases_;
};

TEST_P(SharedCases, VerdictsAndRobustnessMatchThePeer) {
  ASSERT_EQ(cases_.size(), 2000u) << path_;
  std::map<std::string, int> perGroup;
  int optimal = 0;
  double worst = 0;
  for (const EqCase& c : cases_) {
    StaticEquilibrium eq(c.contacts());
    ASSERT_DOUBLE_EQ(eq.robustnessFactor(), 1.6);
    const EquilibriumResult res = eq.solve(c.request(GetParam()));
    ++perGroup[c.group];
    EXPECT_EQ(res.equilibrium, c.equilibriumLp)
        << "case " << c.id << " (" << c.group << "): status " << toString(res.status) << ", r = " << res.robustness;
    if (c.clpStatus == "OPTIMAL") {
      ASSERT_EQ(res.status, EquilibriumStatus::Optimal) << "case " << c.id << " (" << c.group << ")";
      const double err = std::abs(res.robustness - c.clpRobustness);
      EXPECT_LE(err, 1e-6 * std::abs(c.clpRobustness) + 1e-6)
          << "case " << c.id << " (" << c.group << "): r = " << res.robustness << ", peer " << c.clpRobustness;
      worst = std::max(worst, err / (1.0 + std::abs(c.clpRobustness)));
      ++optimal;
    } else {
      EXPECT_EQ(c.clpStatus, "INFEASIBLE");
      EXPECT_EQ(res.status, EquilibriumStatus::Infeasible) << "case " << c.id << " (" << c.group << ")";
      EXPECT_EQ(res.b0, -std::numeric_limits<double>::infinity());
    }
  }
  EXPECT_EQ(perGroup.size(), 5u);
  EXPECT_EQ(optimal, 1755);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST_P(SharedCases, StaticFeasibilityLp9AgreesWithTheSignOfB0) {
  for (const EqCase& c : cases_) {
    StaticEquilibrium eq(c.contacts());
    const auto req = c.request(GetParam());
    const EquilibriumResult res = eq.solve(req);
    // Far enough from the boundary b0 = 0 for rounding not to decide (1e-7 of the weight).
    if (res.status == EquilibriumStatus::Optimal && std::abs(res.b0) < 1e-7 * c.mass * 9.81) continue;
    EXPECT_EQ(eq.checkStaticEquilibrium(req), res.equilibrium) << "case " << c.id << " b0 = " << res.b0;
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, SharedCases,
                         ::testing::Values(EquilibriumBackend::Dense, EquilibriumBackend::Clp,
                                           EquilibriumBackend::ClpDual),
                         [](const auto& test) { return std::string(toString(test.param)); });

}  // namespace
