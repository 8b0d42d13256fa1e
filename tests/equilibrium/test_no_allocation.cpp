// "Hot loops allocate nothing" (DESIGN.md): counts global operator new calls around repeated
// dense queries on a reused workspace and result.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "equilibrium/equilibrium_cases.hpp"

#include "support/counting_new.hpp"

using namespace acyclic;

namespace {

TEST(NoAllocation, RepeatedDenseQueriesAllocateNothing) {
  Rng rng(3);
  for (const auto& group : acyclic::testing::randomGroups()) {
    const auto c = acyclic::testing::randomCase(rng, group);
    StaticEquilibrium eq(c.contacts());
    EquilibriumResult result;
    auto req = c.request(EquilibriumBackend::Dense);
    req.wantPrimal = true;
    eq.solve(req, result);  // first call sizes result.beta
    Rng comRng(5);
    const long before = acyclic::test::heapAllocations();
    int optimal = 0;
    for (int i = 0; i < 200; ++i) {
      req.com = c.com + Vec3(comRng.uniform(-0.1, 0.1), comRng.uniform(-0.1, 0.1), 0);
      eq.solve(req, result);
      optimal += result.status == EquilibriumStatus::Optimal;
      (void)eq.checkStaticEquilibrium(req);
    }
    EXPECT_EQ(acyclic::test::heapAllocations() - before, 0) << group;
    // One or two point contacts cannot hold a COM off their line: those groups have no optimal
    // answer to expect, only the allocation count above; every other group must solve some.
    if (group != "point1" && group != "point2") {
      EXPECT_GT(optimal, 0) << group;
    }
  }
}

// Terrain stances take the dense simplex's rarer paths: set-aside columns, poor pivots and the
// tableau rebuilt from G (about 15 stances in these 2000). Each stance is solved once to size
// the result, then again with the allocations counted.
TEST(NoAllocation, DenseTerrainStancesAllocateNothing) {
  Rng rng(3);
  StaticEquilibrium eq;
  EquilibriumResult result;
  long allocations = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto c = acyclic::testing::terrainStanceCase(rng);
    eq.setContacts(c.contacts());
    auto req = c.request(EquilibriumBackend::Dense);
    req.wantPrimal = true;
    eq.solve(req, result);
    const long before = acyclic::test::heapAllocations();
    eq.solve(req, result);
    (void)eq.checkStaticEquilibrium(req);
    allocations += acyclic::test::heapAllocations() - before;
  }
  EXPECT_EQ(allocations, 0);
}

}  // namespace
