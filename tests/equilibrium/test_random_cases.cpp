// 12000 seeded random stances (6 groups, several mu and cone sizes): every backend against the
// others, and every answer against an independent certificate: the primal beta satisfies
// G beta = w and beta >= b0, the dual v of LP (11) satisfies G'v >= 0, (G 1)'v = 1 and
// w'v = b0 (weak duality: together they prove b0 optimal).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "equilibrium/equilibrium_cases.hpp"
#include "equilibrium/equilibrium_checks.hpp"

using namespace acyclic;
using acyclic::testing::certify;

namespace {

TEST(RandomCases, BackendsAgreeAndCertificatesHold) {
  Rng rng(20260314);
  const EquilibriumBackend backends[] = {EquilibriumBackend::Dense, EquilibriumBackend::Clp,
                                         EquilibriumBackend::ClpDual};
  std::map<std::string, std::map<std::string, int>> verdicts;
  StaticEquilibrium eq;  // reused across cases: exercises setContacts with changing sizes
  const int n = 12000;
  for (int i = 0; i < n; ++i) {
    const std::string& group = acyclic::testing::randomGroups()[i % 6];
    const double mu = (i % 7 == 0) ? rng.uniform(0.2, 1.2) : 0.5;
    auto c = acyclic::testing::randomCase(rng, group, mu);
    if (i % 11 == 0) c.generators = 6 + 2 * (i % 2);
    eq.setContacts(c.contacts());
    EquilibriumResult ref;
    for (auto be : backends) {
      auto req = c.request(be);
      req.wantPrimal = true;
      const EquilibriumResult res = eq.solve(req);
      const std::string what = "case " + std::to_string(i) + " (" + group + ", mu " + std::to_string(mu) + ", " +
                               std::to_string(c.generators) + " gen) " + toString(be) + " status " +
                               toString(res.status) + " b0 " + std::to_string(res.b0);
      if (be == EquilibriumBackend::Dense) {
        ref = res;
        verdicts[group][toString(res.status) + std::string(res.equilibrium ? "+eq" : "")]++;
      } else {
        ASSERT_EQ(res.status, ref.status) << what << " vs dense " << ref.b0;
        EXPECT_EQ(res.equilibrium, ref.equilibrium) << what;
        if (res.status == EquilibriumStatus::Optimal) {
          EXPECT_NEAR(res.b0, ref.b0, acyclic::testing::b0Tolerance(ref.b0)) << what;
        }
      }
      if (res.status == EquilibriumStatus::Optimal && res.b0 > 0) certify(eq, req, res, what);
      if (res.status == EquilibriumStatus::Optimal && i % 5 == 0 && std::abs(res.b0) > 1e-6 * c.mass * 9.81) {
        EXPECT_EQ(eq.checkStaticEquilibrium(req), res.equilibrium) << what;
      }
    }
  }
  // Both verdicts occur in every group, so the comparison above means something.
  for (const auto& [group, counts] : verdicts) {
    int eqCount = 0, total = 0;
    for (const auto& [k, v] : counts) total += v, eqCount += (k.find("+eq") != std::string::npos) ? v : 0;
    EXPECT_GT(eqCount, total / 20) << group;
    EXPECT_LT(eqCount, total - total / 20) << group;
  }
}

}  // namespace
