#include <gtest/gtest.h>

#include <set>

#include "refinery/rng.h"

namespace refinery {
namespace {

TEST(Rng, SameSeedGivesTheSameStream) {
  Rng a(7);
  Rng b(7);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(a.next(), b.next());
    EXPECT_EQ(a.uniform01(), b.uniform01());
    EXPECT_EQ(a.normal(), b.normal());
  }
}

TEST(Rng, DifferentSeedsDiffer) {
  Rng a(7);
  Rng b(8);
  int same = 0;
  for (int i = 0; i < 100; ++i) same += a.next() == b.next() ? 1 : 0;
  EXPECT_EQ(same, 0);
}

TEST(Rng, KnownFirstValuesPinTheStream) {
  // Runs must reproduce across builds: the stream of seed 1 is fixed by mt19937_64 and the
  // splitmix64 seeding, both fully specified. Recomputed here from the definitions.
  std::mt19937_64 reference(mixSeed(1));
  Rng rng(1);
  EXPECT_EQ(rng.next(), reference());
  EXPECT_EQ(rng.uniform01(), static_cast<double>(reference() >> 11U) * 0x1.0p-53);
}

TEST(Rng, Uniform01StaysInTheHalfOpenInterval) {
  Rng rng(3);
  double low = 1.0;
  double high = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    low = std::min(low, u);
    high = std::max(high, u);
  }
  EXPECT_LT(low, 1e-3);
  EXPECT_GT(high, 1.0 - 1e-3);
}

TEST(Rng, IndexCoversItsRangeEvenly) {
  Rng rng(4);
  std::vector<int> counts(5, 0);
  const int n = 50000;
  for (int i = 0; i < n; ++i) {
    const auto k = rng.index(5);
    ASSERT_LT(k, 5U);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, n / 5, 5 * std::sqrt(n * 0.2 * 0.8));
  EXPECT_EQ(rng.index(1), 0U);
  EXPECT_EQ(rng.index(0), 0U);
}

TEST(Rng, NormalHasUnitMomentsWithinSampling) {
  Rng rng(5);
  const int n = 100000;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = rng.normal();
    sum += z;
    sum_sq += z * z;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sum_sq / n - mean * mean, 1.0, 0.02);
}

TEST(Rng, ForkDependsOnlyOnSeedAndStream) {
  Rng a(9);
  Rng b(9);
  b.next();  // drawing from the parent does not change its children
  EXPECT_EQ(a.fork(3).next(), b.fork(3).next());
  EXPECT_EQ(a.fork("grasp").next(), b.fork("grasp").next());
  EXPECT_NE(a.fork(3).next(), a.fork(4).next());
  EXPECT_NE(a.fork("grasp").next(), a.fork("putdown").next());
  EXPECT_NE(a.fork(3).next(), Rng(10).fork(3).next());
}

}  // namespace
}  // namespace refinery
