// The conditions of SPEC §5 / Table 7.5, built through the manifest: Ifprob's logistic
// probability, Ifsect's sectors, AlwaysSuccess / AlwaysFailure.
#include "nodes/conditions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "bt/vec2.h"
#include "tests/nodes/node_fixture.h"

namespace swarmbt {
namespace {

using bt::Status;
using bt::Vec2;
using test_support::RobotTree;
using namespace nodes;  // RobotEntry

constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------- Ifprob

struct ProbCase {
  double k, l, s1;
  double p;  // 1/(1+e^{k(l−s1)}), computed independently
};
const ProbCase kProbCases[] = {
    {15, 0.5, 0.0, 0.0005527786369235996},  // the step of Attraction: no neighbour
    {15, 0.5, 1.0, 0.9994472213630764},     // one neighbour
    {15, 0.5, 0.5, 0.5},
    {15, 0.5, 0.4, 0.1824255238063564},
    {15, 0.5, 0.6, 0.8175744761936437},
    {15, 0.5, 3.0, 1.0},
    {15, 0.5, -2.0, 5.175555005801869e-17},
    {-4, 1.0, 0.5, 0.8807970779778823},     // k < 0: the inverted form
    {-0.25, 2.0, 0.0, 0.6224593312018546},  // FixedProbability(2)
    {0, 3.0, 1.0, 0.5},
    {1.5, -2.25, 1.0, 0.9924227587321393},
};

std::string fixed3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

TEST(IfprobTest, ProbabilityIsTheLogistic) {
  RobotTree t;
  bt::Rng rng(1);
  for (const ProbCase& c : kProbCases) {
    const Ifprob node(t.bb().scalarIn(kSn), c.k, c.l, rng);
    EXPECT_NEAR(node.probability(c.s1), c.p, 1e-12) << c.k << " " << c.l << " " << c.s1;
  }
}

TEST(IfprobTest, EmpiricalProbabilityMatchesWithinBinomialError) {
  constexpr int kN = 20000;
  std::uint64_t seed = 100;
  for (const ProbCase& c : kProbCases) {
    RobotTree t(seed++);
    t.scalar(kSn) = c.s1;
    t.root("Ifprob", {"{sn}", fixed3(c.k), fixed3(c.l)});
    int successes = 0;
    for (int n = 0; n < kN; ++n) {
      const Status s = t.tick();
      ASSERT_NE(s, Status::Running);
      successes += (s == Status::Success);
    }
    const double sd = std::sqrt(kN * c.p * (1 - c.p));
    EXPECT_NEAR(successes, kN * c.p, 5 * sd + 1.0) << c.k << " " << c.l << " " << c.s1;
  }
}

TEST(IfprobTest, OneDrawOfTheTreeGeneratorPerTick) {
  constexpr std::uint64_t kSeed = 31;
  RobotTree t(kSeed);
  t.scalar(kSr) = 0.4;
  t.root("Ifprob", {"{sr}", "15.000", "0.500"});
  bt::Rng replica(kSeed);
  const double p = 1.0 / (1.0 + std::exp(15.0 * (0.5 - 0.4)));
  for (int n = 0; n < 500; ++n) {
    const Status expected = replica.uniform() < p ? Status::Success : Status::Failure;
    ASSERT_EQ(t.tick(), expected) << n;
  }
}

TEST(IfprobTest, ReadsTheScalarAtEachTick) {
  RobotTree t(8);
  t.root("Ifprob", {"{sp}", "15.000", "0.500"});
  t.scalar(kSp) = 3;  // p = 1 - 5e-17
  for (int n = 0; n < 200; ++n) ASSERT_EQ(t.tick(), Status::Success);
  t.scalar(kSp) = -2;  // p = 5e-17
  for (int n = 0; n < 200; ++n) ASSERT_EQ(t.tick(), Status::Failure);
}

TEST(IfprobTest, ReadsTheGroupShare) {
  // sg (issue 15) in [0, 1]: Ifprob {sg} 15.875 0.875 succeeds with p = 1/(1 + e^{15.875 (0.875 − sg)}).
  RobotTree t(8);
  t.root("Ifprob", {"{sg}", "15.875", "0.875"});
  t.scalar(kSg) = 0.0;  // p = 9e-7
  for (int n = 0; n < 200; ++n) ASSERT_EQ(t.tick(), Status::Failure);
  t.scalar(kSg) = 1.0;  // p = 0.879
  int successes = 0;
  for (int n = 0; n < 200; ++n) successes += t.tick() == Status::Success ? 1 : 0;
  EXPECT_GT(successes, 150);
  EXPECT_LT(successes, 200);
}

// ---------------------------------------------------------------- Ifsect

Status ifsect(Vec2 v, int i, int j) {
  RobotTree t;
  t.vec(kVprox) = v;
  t.root("Ifsect", {"{vprox}", std::to_string(i), std::to_string(j)});
  const Status s = t.tick();
  EXPECT_NE(s, Status::Running);
  return s;
}
constexpr Status S = Status::Success;
constexpr Status F = Status::Failure;

TEST(IfsectTest, AheadSectorOfExploration) {
  // Ifsect {vprox} 0 127: centre 0, half-width 127π/256 ≈ 1.5585.
  const double w = kPi * 127 / 256;
  EXPECT_EQ(ifsect(Vec2::polar(0.5, 0.0), 0, 127), S);
  EXPECT_EQ(ifsect(Vec2::polar(0.5, w - 1e-6), 0, 127), S);
  EXPECT_EQ(ifsect(Vec2::polar(0.5, -(w - 1e-6)), 0, 127), S);
  EXPECT_EQ(ifsect(Vec2::polar(0.5, w + 1e-6), 0, 127), F);
  EXPECT_EQ(ifsect(Vec2::polar(0.5, -(w + 1e-6)), 0, 127), F);
  EXPECT_EQ(ifsect(Vec2::polar(0.5, kPi / 2), 0, 127), F);
  EXPECT_EQ(ifsect(Vec2::polar(0.5, -kPi), 0, 127), F);
  EXPECT_EQ(ifsect({0, 0}, 0, 127), F);  // no obstacle
}

TEST(IfsectTest, TheBoundaryOfTheSectorIsOutside) {
  // i = 0, j = 64: w = π/4 exactly; (1, 1) lies at atan2(1, 1) = π/4.
  EXPECT_EQ(std::atan2(1.0, 1.0), kPi * 64 / 256);
  EXPECT_EQ(ifsect({1, 1}, 0, 64), F);
  EXPECT_EQ(ifsect({1, -1}, 0, 64), F);
  EXPECT_EQ(ifsect({1, 0.999}, 0, 64), S);
  EXPECT_EQ(ifsect({1, -0.999}, 0, 64), S);
}

TEST(IfsectTest, ANegativeJGivesTheSameSector) {
  for (double a : {-1.0, -0.7, -0.3, 0.0, 0.3, 0.7, 1.0}) {
    EXPECT_EQ(ifsect(Vec2::polar(0.5, a), 0, 64), ifsect(Vec2::polar(0.5, a), 0, -64)) << a;
    EXPECT_EQ(ifsect(Vec2::polar(0.5, a), 0, -64), std::abs(a) < kPi / 4 ? S : F) << a;
  }
}

TEST(IfsectTest, TheVectorMustBeAtLeastOneTenthLong) {
  EXPECT_EQ(ifsect({0.1, 0}, 0, 127), S);  // |s1| = 0.1 exactly: large enough
  EXPECT_EQ(ifsect({0.0999, 0}, 0, 127), F);
  EXPECT_EQ(ifsect(Vec2::polar(0.09, 0.0), 0, 64), F);
  EXPECT_EQ(ifsect(Vec2::polar(100.0, 0.0), 0, 64), S);
}

TEST(IfsectTest, JZeroTestsForAShortVectorInAnyDirection) {
  EXPECT_EQ(ifsect({0, 0}, 0, 0), S);
  EXPECT_EQ(ifsect(Vec2::polar(0.0999, 2.0), 0, 0), S);
  EXPECT_EQ(ifsect(Vec2::polar(0.05, -3.0), 64, 0), S);  // i does not matter
  EXPECT_EQ(ifsect({0.1, 0}, 0, 0), F);
  EXPECT_EQ(ifsect(Vec2::polar(1.0, 0.0), 0, 0), F);
}

TEST(IfsectTest, OffCentreSectors) {
  // i = 64: centre π/2; j = 32: w = π/8.
  EXPECT_EQ(ifsect({0, 1}, 64, 32), S);
  EXPECT_EQ(ifsect(Vec2::polar(1, kPi / 2 + kPi / 8 - 1e-6), 64, 32), S);
  EXPECT_EQ(ifsect(Vec2::polar(1, kPi / 2 + kPi / 8 + 1e-6), 64, 32), F);
  EXPECT_EQ(ifsect({1, 0}, 64, 32), F);
  EXPECT_EQ(ifsect({0, -1}, 64, 32), F);
  EXPECT_EQ(ifsect({0, -1}, -64, 32), S);
}

TEST(IfsectTest, SectorsWrapAcrossPlusMinusPi) {
  // i = -128: centre -π (straight behind), w = π/8.
  EXPECT_EQ(ifsect(Vec2::polar(1, 3.0), -128, 32), S);   // 3.0 - (-π) wraps to -0.14
  EXPECT_EQ(ifsect(Vec2::polar(1, -3.0), -128, 32), S);  // 0.14
  EXPECT_EQ(ifsect({-1, 0}, -128, 32), S);
  EXPECT_EQ(ifsect(Vec2::polar(1, 2.5), -128, 32), F);
  EXPECT_EQ(ifsect(Vec2::polar(1, -2.5), -128, 32), F);
  // i = 127: centre 127π/128 ≈ 3.117; -3.1 is 0.066 past π from it.
  EXPECT_EQ(ifsect(Vec2::polar(1, -3.1), 127, 32), S);
  EXPECT_EQ(ifsect(Vec2::polar(1, -2.7), 127, 32), F);
  // The widest sector, j = -128: w = π/2.
  EXPECT_EQ(ifsect(Vec2::polar(1, kPi / 2 - 1e-6), 0, -128), S);
  EXPECT_EQ(ifsect(Vec2::polar(1, kPi / 2 + 1e-6), 0, -128), F);
}

// ---------------------------------------------------------------- AlwaysSuccess / AlwaysFailure

TEST(ConstantConditionsTest, AlwaysReturnTheirStatus) {
  RobotTree a;
  a.root("AlwaysSuccess");
  RobotTree b;
  b.root("AlwaysFailure");
  for (int n = 0; n < 3; ++n) {
    EXPECT_EQ(a.tick(), S);
    EXPECT_EQ(b.tick(), F);
  }
}

}  // namespace
}  // namespace swarmbt
