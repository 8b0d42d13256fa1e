// Counts heap allocations through operator new to check that a reachability check with a
// reused checker and result allocates nothing (the hot path of the guide planner).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "acyclic/core/rng.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/reachability/reachability_checker.hpp"
#include "acyclic/reachability/rom_builder.hpp"

#include "support/counting_new.hpp"

using namespace acyclic;

TEST(ReachabilityAllocation, CheckAllocatesNothingOnceWarm) {
  const RobotDescription d = loadRobotDescription(ACYCLIC_DATA_DIR "/robots/hrp2/hrp2.yaml");
  RomParameters p;
  p.samples = 5000;
  std::vector<ConvexPolytope> roms;
  for (int k = 0; k < static_cast<int>(d.limbs.size()); ++k) roms.push_back(buildRom(d, k, p).rom);
  const ReachabilityVolumes volumes(d, std::move(roms));
  Scene scene;
  scene.add(Obstacle::box("floor", Vec3(6, 4, 0.1), makeIso(Vec3(0, 0, -0.05))));
  scene.add(Obstacle::box("step", Vec3(0.3, 1, 0.3), makeIso(Vec3(0.5, 0, 0.15))));
  scene.add(Obstacle::cylinder("rail", 0.02, 1.0, makeIso(Vec3(0.5, -0.5, 1.0))));
  ReachabilityChecker checker(volumes, scene);
  ReachabilityRequest request;
  request.requiredLimbs = {0, 1};
  const SurfaceFilter legs{0.785398};
  request.filters = {legs, legs, {}, {}};
  ReachabilityResult result;
  Rng rng(1);
  std::vector<RootConfiguration> qs;
  for (int i = 0; i < 500; ++i) {
    RootConfiguration q(Vec3(rng.uniform(-1, 1.5), rng.uniform(-1, 1), rng.uniform(0.2, 1.5)), rng.quaternion());
    q.extraJoints = ExtraRootJoints::Constant(2, 0.1);
    qs.push_back(q);
  }
  ReachabilityRequest exhaustive = request;
  exhaustive.exhaustive = true;
  // Warm-up: the filtered surfaces of each filter are built on first use, stacks grow.
  for (const auto& q : qs) checker.check(q, exhaustive, result);
  const long before = acyclic::test::heapAllocations();
  int valid = 0;
  for (const auto& q : qs) valid += checker.check(q, request, result);
  for (const auto& q : qs) checker.check(q, exhaustive, result);
  EXPECT_EQ(acyclic::test::heapAllocations() - before, 0);
  EXPECT_GT(valid, 0);
}
