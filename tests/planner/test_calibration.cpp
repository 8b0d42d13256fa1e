// Calibration of s (planner/calibration.hpp, paper Table I): counts add up, C_reach(s) shrinks
// as s grows, seeded, bad options rejected.
#include "acyclic/planner/calibration.hpp"

#include <gtest/gtest.h>

#include "acyclic/core/error.hpp"
#include "planner/scenario_problems.hpp"

using namespace acyclic;

namespace {
CalibrationResult run(std::uint64_t seed, int samples, std::vector<double> scales = {1.0, 1.1, 1.2, 1.5}) {
  CalibrationOptions o;
  o.samples = samples;
  o.seed = seed;
  o.scales = std::move(scales);
  return calibrate(test::stairsProblem(0), o);
}
}  // namespace

TEST(Calibration, CountsAddUpAndReachShrinksWithS) {
  const CalibrationResult r = run(3, 400);
  ASSERT_EQ(r.rows.size(), 4u);
  EXPECT_EQ(r.samples, 400);
  // The scene has both kinds: some configurations get contacts, most in the air do not.
  EXPECT_GT(r.generated, 20);
  EXPECT_LT(r.generated, 380);
  EXPECT_LE(r.inEquilibrium, r.generated);
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const CalibrationRow& row = r.rows[i];
    SCOPED_TRACE("s = " + std::to_string(row.scale));
    EXPECT_EQ(row.inReach + row.outOfReach, 400);
    // Every generated configuration is counted once, inside or outside C_reach(s).
    EXPECT_EQ(row.generatedInReach + (row.outOfReach - row.noneOutOfReach), r.generated);
    EXPECT_EQ(row.generatedTrunkCollision + row.generatedNoLimbTouch, row.outOfReach - row.noneOutOfReach);
    // Every configuration inside C_reach(s) but not generated has one reason.
    EXPECT_EQ(row.missedTrunkCollision + row.missed.total(), row.inReach - row.generatedInReach);
    EXPECT_EQ(row.missed.success, 0);
    EXPECT_EQ(row.missed.equilibrium, 0);
    EXPECT_GE(row.sensitivity(), 0.0);
    EXPECT_LE(row.sensitivity(), 1.0);
    if (i > 0) {
      // W0 scaled by a larger s contains the smaller one: C_reach can only shrink, and the
      // configurations it loses go outside, so "generated outside" can only grow.
      const CalibrationRow& prev = r.rows[i - 1];
      EXPECT_LE(row.inReach, prev.inReach);
      EXPECT_LE(row.generatedInReach, prev.generatedInReach);
      EXPECT_GE(row.outOfReach - row.noneOutOfReach, prev.outOfReach - prev.noneOutOfReach);
      // A configuration whose limbs miss stays outside whatever s; it may only be counted as a
      // W0 collision first once W0 grows.
      EXPECT_LE(row.generatedNoLimbTouch, prev.generatedNoLimbTouch);
    }
  }
  // s = 1.5 is strictly more selective than s = 1 on this sample (the stairs and the rail).
  EXPECT_LT(r.rows.back().inReach, r.rows.front().inReach);
}

TEST(Calibration, SeededAndScaleIndependentGroundTruth) {
  const CalibrationResult a = run(5, 200), b = run(5, 200), c = run(6, 200);
  EXPECT_EQ(a.generated, b.generated);
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(a.rows[i].inReach, b.rows[i].inReach);
    EXPECT_EQ(a.rows[i].generatedInReach, b.rows[i].generatedInReach);
  }
  bool differs = a.generated != c.generated;
  for (std::size_t i = 0; i < a.rows.size(); ++i) differs = differs || a.rows[i].inReach != c.rows[i].inReach;
  EXPECT_TRUE(differs);
  // The ground truth does not depend on the scales asked for.
  const CalibrationResult one = run(5, 200, {1.2});
  EXPECT_EQ(one.generated, a.generated);
  EXPECT_EQ(one.rows[0].inReach, a.rows[2].inReach);
}

TEST(Calibration, RejectsBadOptions) {
  CalibrationOptions o;
  o.samples = 10;
  o.scales = {0.9};
  EXPECT_THROW(calibrate(test::stairsProblem(0), o), InputError);
  o.scales = {1.0};
  o.samples = 0;
  EXPECT_THROW(calibrate(test::stairsProblem(0), o), InputError);
  o.samples = 10;
  o.scales = {};
  EXPECT_THROW(calibrate(test::stairsProblem(0), o), InputError);
}
