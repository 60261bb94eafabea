// bt::Rng: the fully specified xoshiro256** / SplitMix64 generator. Reproducible draws are
// what makes a simulation seed mean the same on every machine, so the first outputs are
// pinned to values computed from the published reference algorithms.
#include "bt/random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <vector>

namespace swarmbt {
namespace {

using bt::Rng;

TEST(RngTest, MatchesTheReferenceXoshiro256StarStarSeededBySplitMix64) {
  Rng zero(0);
  EXPECT_EQ(zero.next(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(zero.next(), 0xbf6e1f784956452aULL);
  EXPECT_EQ(zero.next(), 0x1a5f849d4933e6e0ULL);
  EXPECT_EQ(zero.next(), 0x6aa594f1262d2d2cULL);
  Rng answer(42);
  EXPECT_EQ(answer.next(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(answer.next(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(answer.next(), 0xae17533239e499a1ULL);
  EXPECT_EQ(answer.next(), 0xecb8ad4703b360a1ULL);
}

TEST(RngTest, ASeedGivesTheSameDrawsAndReseedStartsOver) {
  Rng a(123), b(123), c(124);
  std::vector<std::uint64_t> first;
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a.next();
    first.push_back(x);
    ASSERT_EQ(x, b.next());
    differs |= (x != c.next());
  }
  EXPECT_TRUE(differs);
  a.reseed(123);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next(), first[i]);
}

TEST(RngTest, UniformIsInTheHalfOpenUnitIntervalWithTheRightMean) {
  Rng rng(7);
  constexpr int kN = 200000;
  double sum = 0, lo = 1, hi = 0;
  for (int i = 0; i < kN; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  // Mean 1/2, standard deviation of the mean sqrt(1/12/N); 5 sigma.
  EXPECT_NEAR(sum / kN, 0.5, 5 * std::sqrt(1.0 / 12 / kN));
  EXPECT_LT(lo, 1e-4);
  EXPECT_GT(hi, 1 - 1e-4);
}

TEST(RngTest, UniformIsTheTop53BitsOfNext) {
  Rng a(9), b(9);
  for (int i = 0; i < 100; ++i)
    ASSERT_EQ(a.uniform(), static_cast<double>(b.next() >> 11) / 9007199254740992.0);
}

TEST(RngTest, UniformInARangeStaysInIt) {
  Rng a(11), b(11);
  for (int i = 0; i < 10000; ++i) {
    const double x = a.uniform(-2.5, 0.5);
    ASSERT_GE(x, -2.5);
    ASSERT_LT(x, 0.5);
    ASSERT_EQ(x, -2.5 + 3.0 * b.uniform());
  }
}

TEST(RngTest, UniformIntHitsEveryValueOfTheClosedRangeEvenly) {
  Rng rng(5);
  std::array<int, 7> counts{};
  constexpr int kN = 70000;
  for (int i = 0; i < kN; ++i) {
    const std::int64_t x = rng.uniformInt(-3, 3);
    ASSERT_GE(x, -3);
    ASSERT_LE(x, 3);
    ++counts[static_cast<std::size_t>(x + 3)];
  }
  const double p = 1.0 / 7, sd = std::sqrt(kN * p * (1 - p));
  for (int c : counts) EXPECT_NEAR(c, kN * p, 5 * sd);
}

TEST(RngTest, UniformIntOfOneValueAndOfTheExtremeRanges) {
  Rng rng(3);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(rng.uniformInt(5, 5), 5);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(rng.uniformInt(-128, -128), -128);
  constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  bool negative = false, positive = false;
  for (int i = 0; i < 100; ++i) {
    const std::int64_t x = rng.uniformInt(kMin, kMax);  // the full range
    negative |= x < 0;
    positive |= x > 0;
  }
  EXPECT_TRUE(negative);
  EXPECT_TRUE(positive);
  for (int i = 0; i < 1000; ++i) {
    const std::int64_t x = rng.uniformInt(kMin, kMin + 1);
    ASSERT_TRUE(x == kMin || x == kMin + 1);
    const std::int64_t y = rng.uniformInt(kMax - 1, kMax);
    ASSERT_TRUE(y == kMax || y == kMax - 1);
    const std::int64_t z = rng.uniformInt(kMin, kMax - 1);  // span 2^64 - 1
    ASSERT_LT(z, kMax);
  }
}

TEST(RngTest, BernoulliFollowsItsProbability) {
  Rng rng(17);
  constexpr int kN = 40000;
  int hits = 0;
  for (int i = 0; i < kN; ++i) hits += rng.bernoulli(0.3);
  EXPECT_NEAR(hits, 0.3 * kN, 5 * std::sqrt(kN * 0.3 * 0.7));
  for (int i = 0; i < 100; ++i) {
    ASSERT_FALSE(rng.bernoulli(0.0));
    ASSERT_TRUE(rng.bernoulli(1.0));
  }
}

TEST(RngTest, DeriveIsDeterministicAndSeparatesStreams) {
  EXPECT_EQ(Rng::derive(7, 0), 0xec779c3693f88501ULL);
  EXPECT_EQ(Rng::derive(7, 1), 0x9cebe8a6d050dd01ULL);
  EXPECT_EQ(Rng::derive(7, 3), Rng::derive(7, 3));
  std::set<std::uint64_t> seeds;
  for (std::uint64_t base = 0; base < 10; ++base)
    for (std::uint64_t stream = 0; stream < 100; ++stream) seeds.insert(Rng::derive(base, stream));
  EXPECT_EQ(seeds.size(), 1000u);
  // Streams derived from one base draw different sequences.
  Rng a(Rng::derive(1, 0)), b(Rng::derive(1, 1));
  EXPECT_NE(a.next(), b.next());
}

}  // namespace
}  // namespace swarmbt
