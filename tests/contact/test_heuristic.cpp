// Heuristics: manipulability (eq. 15), EFORT (eq. 14) with the actual motion direction, and
// closeness to the reference posture; selection by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "acyclic/contact/heuristic.hpp"
#include "acyclic/core/error.hpp"
#include "contact/contact_test_utils.hpp"

using namespace acyclic;

namespace {
std::vector<int> ranking(const Heuristic& h, const LimbSampleDatabase& db, const HeuristicContext& c, int n) {
  std::vector<int> idx(static_cast<std::size_t>(n));
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return h.score(db, a, c) > h.score(db, b, c); });
  return idx;
}
}  // namespace

TEST(Heuristic, UnknownNameIsAnInputErrorListingTheNames) {
  try {
    makeHeuristic("fastest", LimbVector(), "hrp2.yaml", "limbs[0].heuristic");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "hrp2.yaml: limbs[0].heuristic: unknown heuristic 'fastest', expected one of: manipulability, "
                 "efort, reference");
  }
  for (const std::string& n : heuristicNames()) EXPECT_EQ(makeHeuristic(n, LimbVector())->name(), n);
}

TEST(Heuristic, ManipulabilityIsTheStoredValue) {
  const LimbSampleDatabase& db = test::database(test::hrp2(), "rleg");
  ManipulabilityHeuristic h;
  for (int i = 0; i < 50; ++i) EXPECT_EQ(h.score(db, i, HeuristicContext()), db.manipulability(i));
}

TEST(Heuristic, EfortFollowsEquation14AndTheMotionDirection) {
  const LimbSampleDatabase& db = test::database(test::hrp2(), "rarm");
  EfortHeuristic h;
  HeuristicContext c;
  c.normal = Vec3(-1, 0, 0);  // a wall in front (+x) of the arm
  c.mu = 0.8;
  c.motion = Vec3(1, 0, 0);
  // rho = -d = -x: h = [rho' J J' rho]^(-1/2) * mu n' rho.
  for (int i = 0; i < 20; ++i) {
    const Vec3 rho(-1, 0, 0);
    EXPECT_NEAR(h.score(db, i, c), 0.8 * c.normal.dot(rho) / std::sqrt(rho.dot(db.jjt(i) * rho)), 1e-12);
  }
  const std::vector<int> forward = ranking(h, db, c, 500);
  HeuristicContext back = c;
  back.motion = Vec3(-1, 0, 0);
  const std::vector<int> backward = ranking(h, db, back, 500);
  EXPECT_NE(forward.front(), backward.front());
  EXPECT_NE(forward, backward);
  // A sideways motion ranks differently again (not a fixed (0, 0, 1) direction).
  HeuristicContext side = c;
  side.motion = Vec3(1, 0, 1).normalized();
  HeuristicContext side2 = c;
  side2.motion = Vec3(1, 1, 0).normalized();
  EXPECT_NE(ranking(h, db, side, 500), ranking(h, db, side2, 500));
}

TEST(Heuristic, ReferencePrefersTheReferencePosture) {
  const RobotDescription& d = test::hrp2();
  const LimbSampleDatabase& db = test::database(d, "lleg");
  LimbVector ref;
  db.joints(10, ref);
  ReferencePostureHeuristic h(ref);
  EXPECT_EQ(h.score(db, 10, HeuristicContext()), 0.0);
  for (int i = 0; i < 100; ++i) {
    if (i != 10) {
      EXPECT_LT(h.score(db, i, HeuristicContext()), 0.0);
    }
  }
}
