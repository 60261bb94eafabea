// The actions of SPEC §5 / Table 7.5, built through the manifest: exact values, angle8
// encoding, Movpv's distribution, vector sums, non-finite results.
#include "nodes/actions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "bt/vec2.h"
#include "tests/nodes/node_fixture.h"

namespace swarmbt {
namespace {

using bt::Status;
using bt::Vec2;
using test_support::RobotTree;
using namespace nodes;  // RobotEntry

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-6;

void expectVec(Vec2 actual, Vec2 expected) {
  EXPECT_NEAR(actual.x, expected.x, kTol);
  EXPECT_NEAR(actual.y, expected.y, kTol);
}

// ---------------------------------------------------------------- Movcs

TEST(MovcsTest, SetsTheScalarToTheConstant) {
  for (int i : {-128, -5, 0, 1, 127}) {
    RobotTree t;
    t.scalar(kSscr) = 99;
    t.root("Movcs", {"{sscr}", std::to_string(i)});
    EXPECT_EQ(t.tick(), Status::Success);
    EXPECT_EQ(t.scalar(kSscr), i);
  }
  RobotTree t;
  t.root("Movcs", {"{pvote}", "-128"});
  EXPECT_EQ(t.tick(), Status::Success);
  EXPECT_EQ(t.scalar(kPvote), -128.0);
}

// ---------------------------------------------------------------- Movcv

TEST(MovcvTest, SetsAUnitVectorAtPiTimesIOver128) {
  struct Case {
    int i;
    double angle;
  };
  for (const Case c : {Case{0, 0.0}, Case{64, kPi / 2}, Case{-64, -kPi / 2}, Case{32, kPi / 4},
                       Case{1, kPi / 128}, Case{127, kPi * 127 / 128}, Case{-127, -kPi * 127 / 128}}) {
    RobotTree t;
    t.root("Movcv", {"{vscr}", std::to_string(c.i)});
    EXPECT_EQ(t.tick(), Status::Success);
    const Vec2 v = t.vec(kVscr);
    EXPECT_NEAR(v.length(), 1.0, kTol) << c.i;
    EXPECT_NEAR(v.angle(), c.angle, kTol) << c.i;
    expectVec(v, {std::cos(c.angle), std::sin(c.angle)});
  }
}

TEST(MovcvTest, MinusOneHundredTwentyEightIsMinusPi) {
  RobotTree t;
  t.root("Movcv", {"{vvote}", "-128"});
  EXPECT_EQ(t.tick(), Status::Success);
  const Vec2 v = t.vec(kVvote);
  expectVec(v, {-1, 0});
  EXPECT_NEAR(v.angle(), -kPi, kTol);
  EXPECT_GE(v.angle(), -kPi);
  EXPECT_LT(v.angle(), kPi);
}

// ---------------------------------------------------------------- Movpv

TEST(MovpvTest, DrawsAUnitVectorUniformlyInsideTheSector) {
  RobotTree t(2024);
  t.vec(kVprox) = Vec2::polar(0.5, 1.0);
  t.root("Movpv", {"{vscr}", "{vprox}", "32"});  // w = π/4
  const double w = kPi / 4;
  constexpr int kN = 20000;
  std::vector<int> bins(8, 0);
  double lo = 10, hi = -10, sum = 0;
  for (int n = 0; n < kN; ++n) {
    ASSERT_EQ(t.tick(), Status::Success);
    const Vec2 v = t.vec(kVscr);
    ASSERT_NEAR(v.length(), 1.0, 1e-12);
    const double offset = bt::wrapAngle(v.angle() - 1.0);
    ASSERT_GE(offset, -w - 1e-12);
    ASSERT_LE(offset, w + 1e-12);
    lo = std::min(lo, offset);
    hi = std::max(hi, offset);
    sum += offset;
    ++bins[std::min(7, static_cast<int>((offset + w) / (2 * w) * 8))];
  }
  EXPECT_LT(lo, -w + 0.01);
  EXPECT_GT(hi, w - 0.01);
  EXPECT_NEAR(sum / kN, 0.0, 5 * w / std::sqrt(3.0 * kN));  // sd of U(-w, w) is w/√3
  const double p = 1.0 / 8, sd = std::sqrt(kN * p * (1 - p));
  for (int b : bins) EXPECT_NEAR(b, kN * p, 5 * sd);
}

TEST(MovpvTest, IsExactlyTheAngleOfS1PlusOneDrawOfTheTreeGenerator) {
  constexpr std::uint64_t kSeed = 77;
  RobotTree t(kSeed);
  t.vec(kVattr) = Vec2::polar(2.0, -2.5);
  t.root("Movpv", {"{vvote}", "{vattr}", "-96"});  // w = |π·(-96)/128| = 3π/4
  bt::Rng replica(kSeed);
  const double w = 3 * kPi / 4;
  for (int n = 0; n < 100; ++n) {
    ASSERT_EQ(t.tick(), Status::Success);
    const double expected = bt::wrapAngle(-2.5 + replica.uniform(-w, w));
    ASSERT_NEAR(bt::wrapAngle(t.vec(kVvote).angle() - expected), 0.0, 1e-9) << n;
  }
}

TEST(MovpvTest, IsDeterministicForASeed) {
  auto run = [](std::uint64_t seed) {
    RobotTree t(seed);
    t.vec(kVprox) = Vec2::polar(0.3, 2.0);
    t.root("Movpv", {"{vscr}", "{vprox}", "64"});
    std::vector<double> angles;
    for (int n = 0; n < 50; ++n) {
      t.tick();
      angles.push_back(t.vec(kVscr).angle());
    }
    return angles;
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

TEST(MovpvTest, ZeroWidthGivesTheDirectionOfS1AndAZeroS1GivesCentreZero) {
  RobotTree t;
  t.vec(kVprox) = Vec2::polar(0.2, -1.25);
  t.root("Movpv", {"{vscr}", "{vprox}", "0"});
  for (int n = 0; n < 10; ++n) {
    EXPECT_EQ(t.tick(), Status::Success);
    expectVec(t.vec(kVscr), Vec2::polar(1.0, -1.25));
  }
  RobotTree z;
  z.root("Movpv", {"{vscr}", "{vzero}", "16"});  // centre ∠(0,0) = 0, w = π/8
  for (int n = 0; n < 1000; ++n) {
    z.tick();
    ASSERT_LE(std::abs(z.vec(kVscr).angle()), kPi / 8 + 1e-12);
    ASSERT_NEAR(z.vec(kVscr).length(), 1.0, 1e-12);
  }
}

TEST(MovpvTest, TheSectorWrapsAcrossPlusMinusPi) {
  RobotTree t(3);
  t.vec(kVprox) = Vec2::polar(1.0, 3.0);
  t.root("Movpv", {"{vscr}", "{vprox}", "32"});  // [3 - π/4, 3 + π/4], across π
  bool above = false, below = false;
  for (int n = 0; n < 2000; ++n) {
    t.tick();
    const double a = t.vec(kVscr).angle();
    ASSERT_GE(a, -kPi);
    ASSERT_LT(a, kPi);
    ASSERT_LE(std::abs(bt::wrapAngle(a - 3.0)), kPi / 4 + 1e-12);
    above |= a > 3.0;
    below |= a < 0;  // wrapped past π to the negative side
  }
  EXPECT_TRUE(above);
  EXPECT_TRUE(below);
}

// ---------------------------------------------------------------- Mulas

TEST(MulasTest, ScalesAndAdds) {
  RobotTree t;
  t.scalar(kSn) = 2;
  t.scalar(kSr) = 3;
  t.root("Mulas", {"{sscr}", "{sn}", "-1.5", "{sr}"});
  EXPECT_EQ(t.tick(), Status::Success);
  EXPECT_NEAR(t.scalar(kSscr), 2 - 1.5 * 3, kTol);
}

TEST(MulasTest, ReadsItsOwnOutputForAccumulation) {
  RobotTree t;
  t.scalar(kSp) = 0.25;
  t.root("Mulas", {"{sscr}", "{sscr}", "2", "{sp}"});
  t.tick();
  t.tick();
  t.tick();
  EXPECT_NEAR(t.scalar(kSscr), 1.5, kTol);
}

TEST(MulasTest, AnOverflowIsWrittenAsZero) {
  RobotTree t;
  t.scalar(kSn) = 1e308;
  t.scalar(kSscr) = 5;
  t.root("Mulas", {"{sscr}", "{szero}", "1e308", "{sn}"});  // 1e308 · 1e308 = inf
  EXPECT_EQ(t.tick(), Status::Success);
  EXPECT_EQ(t.scalar(kSscr), 0.0);
  RobotTree u;
  u.scalar(kSn) = 1e308;
  u.scalar(kSr) = 1e308;
  u.root("Mulas", {"{pvote}", "{sn}", "1", "{sr}"});  // 1e308 + 1e308 = inf
  EXPECT_EQ(u.tick(), Status::Success);
  EXPECT_EQ(u.scalar(kPvote), 0.0);
}

// ---------------------------------------------------------------- Mulav

TEST(MulavTest, IsAVectorSumInCartesianCoordinates) {
  RobotTree t;
  t.vec(kVattr) = Vec2::polar(1.0, kPi / 2);   // (0, 1)
  t.vec(kVprox) = Vec2::polar(0.5, 0.0);       // (0.5, 0)
  t.root("Mulav", {"{vscr}", "{vattr}", "-2", "{vprox}"});
  EXPECT_EQ(t.tick(), Status::Success);
  const Vec2 v = t.vec(kVscr);
  expectVec(v, {-1, 1});
  EXPECT_NEAR(v.length(), std::sqrt(2.0), kTol);
  EXPECT_NEAR(v.angle(), 3 * kPi / 4, kTol);
}

TEST(MulavTest, NegatesWithVzeroAndMinusOne) {
  RobotTree t;
  t.vec(kVprox) = Vec2::polar(0.8, 0.3);
  t.root("Mulav", {"{vscr}", "{vzero}", "-1", "{vprox}"});
  t.tick();
  EXPECT_NEAR(t.vec(kVscr).length(), 0.8, kTol);
  EXPECT_NEAR(t.vec(kVscr).angle(), 0.3 - kPi, kTol);
}

TEST(MulavTest, OppositeVectorsCancelToTheZeroVectorOfAngleZero) {
  RobotTree t;
  t.vec(kVhome) = Vec2::polar(2.0, 1.0);
  t.vec(kVlift) = Vec2::polar(1.0, 1.0);
  t.root("Mulav", {"{vvote}", "{vhome}", "-2", "{vlift}"});
  t.tick();
  EXPECT_EQ(t.vec(kVvote), (Vec2{0, 0}));  // 2·cos 1 − 2·cos 1 is exactly 0
  EXPECT_EQ(t.vec(kVvote).angle(), 0.0);
}

TEST(MulavTest, AnOverflowIsWrittenAsTheZeroVector) {
  RobotTree t;
  t.vec(kVprox) = {1e308, 1.0};
  t.vec(kVscr) = {3, 3};
  t.root("Mulav", {"{vscr}", "{vprox}", "10", "{vprox}"});
  EXPECT_EQ(t.tick(), Status::Success);
  EXPECT_EQ(t.vec(kVscr), (Vec2{0, 0}));
}

// ---------------------------------------------------------------- Rotav

TEST(RotavTest, RotatesS2ByPiTimesIOver128AndAddsS1) {
  RobotTree t;
  t.vec(kVattr) = {1, 0};
  t.vec(kVprox) = Vec2::polar(0.5, kPi / 4);
  t.root("Rotav", {"{vscr}", "{vattr}", "64", "{vprox}"});
  EXPECT_EQ(t.tick(), Status::Success);
  expectVec(t.vec(kVscr), Vec2{1, 0} + Vec2::polar(0.5, 3 * kPi / 4));
}

TEST(RotavTest, CopiesARotatedVectorWithVzero) {
  struct Case {
    int i;
    double s2Angle, expected;
  };
  for (const Case c : {Case{-128, 0.5, 0.5 - kPi}, Case{64, 3.0, 3.0 + kPi / 2 - 2 * kPi}, Case{-32, -3.0, -3.0 - kPi / 4 + 2 * kPi},
                       Case{0, 1.0, 1.0}}) {
    RobotTree t;
    t.vec(kVrecr) = Vec2::polar(1.7, c.s2Angle);
    t.root("Rotav", {"{vvote}", "{vzero}", std::to_string(c.i), "{vrecr}"});
    EXPECT_EQ(t.tick(), Status::Success);
    EXPECT_NEAR(t.vec(kVvote).length(), 1.7, kTol) << c.i;
    EXPECT_NEAR(t.vec(kVvote).angle(), c.expected, kTol) << c.i;
  }
}

TEST(RotavTest, AnOverflowIsWrittenAsTheZeroVector) {
  RobotTree t;
  t.vec(kVprox) = {1e308, 0};
  t.vec(kVscr) = {3, 3};
  t.root("Rotav", {"{vscr}", "{vprox}", "0", "{vprox}"});  // 2e308 = inf
  EXPECT_EQ(t.tick(), Status::Success);
  EXPECT_EQ(t.vec(kVscr), (Vec2{0, 0}));
}

// ---------------------------------------------------------------- built directly

TEST(ActionsTest, TheClassesWorkWithoutTheManifestToo) {
  RobotTree t;
  bt::Blackboard& bb = t.bb();
  Movcv movcv(bb.vectorOut(kVscr), 64);
  EXPECT_EQ(movcv.tick(), Status::Success);
  expectVec(bb.vector(kVscr), {0, 1});
  Mulas mulas(bb.scalarOut(kSscr), bb.scalarIn(kSscr), 0.5, bb.scalarIn(kSscr));
  bb.scalar(kSscr) = 2;
  EXPECT_EQ(mulas.tick(), Status::Success);
  EXPECT_EQ(bb.scalar(kSscr), 3.0);
}

}  // namespace
}  // namespace swarmbt
