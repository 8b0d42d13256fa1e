#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "acyclic/core/rng.hpp"

using acyclic::Rng;

TEST(Rng, SameSeedSameStream) {
  Rng a(7), b(7), c(8);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differs |= (x != c.next());
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, KnownFirstValuesArePlatformIndependent) {
  // Pinned so that a change of generator (which would change every plan) is deliberate.
  Rng r(0);
  EXPECT_EQ(r.next(), 0x99ec5f36cb75f2b4ULL);
}

namespace {
// Mean and variance of n draws of `draw`, each first checked by `check`.
template <class Draw, class Check>
std::pair<double, double> moments(int n, Draw&& draw, Check&& check) {
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = draw();
    check(x);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  return {mean, sum2 / n - mean * mean};
}
}  // namespace

TEST(Rng, UniformInRangeWithPlausibleMoments) {
  Rng r(1);
  const auto [mean, var] = moments(
      100000, [&] { return r.uniform(-2.0, 3.0); },
      [](double u) {
        ASSERT_GE(u, -2.0);
        ASSERT_LT(u, 3.0);
      });
  EXPECT_NEAR(mean, 0.5, 0.02);
  EXPECT_NEAR(var, 25.0 / 12.0, 0.03);
}

TEST(Rng, IndexCoversRangeOnly) {
  Rng r(3);
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 1000; ++i) {
    const auto k = r.index(7);
    ASSERT_LT(k, 7u);
    seen.insert(k);
  }
  EXPECT_EQ(seen.size(), 7u);
}

TEST(Rng, NormalMoments) {
  Rng r(5);
  const auto [mean, var] = moments(
      100000, [&] { return r.normal(); }, [](double) {});
  EXPECT_NEAR(mean, 0.0, 0.02);
  EXPECT_NEAR(var + mean * mean, 1.0, 0.02);  // the second moment
}

TEST(Rng, QuaternionsAreUnitAndSpread) {
  Rng r(9);
  double meanW = 0;
  for (int i = 0; i < 10000; ++i) {
    const auto q = r.quaternion();
    ASSERT_NEAR(q.norm(), 1.0, 1e-12);
    meanW += std::abs(q.w());
  }
  // E|w| for a uniform unit quaternion is 4/(3 pi) ~ 0.4244
  EXPECT_NEAR(meanW / 10000, 4.0 / (3.0 * M_PI), 0.01);
}

TEST(Rng, SplitIsIndependentOfParentDraws) {
  Rng a(11), b(11);
  for (int i = 0; i < 10; ++i) b.next();
  Rng sa = a.split(3), sb = b.split(3), sc = a.split(4);
  EXPECT_EQ(sa.next(), sb.next());
  EXPECT_NE(a.split(3).next(), sc.next());
}
