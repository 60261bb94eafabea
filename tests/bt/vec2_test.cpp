// Angles and blackboard vectors (SPEC §1): wrapping to [-π, π), the zero vector's angle,
// polar construction, the rotation operator of eq 7.10, Cartesian sums.
#include "bt/vec2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace swarmbt {
namespace {

using bt::Vec2;
using bt::wrapAngle;
constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-12;

TEST(WrapAngleTest, KeepsAnglesAlreadyInRange) {
  EXPECT_EQ(wrapAngle(0.0), 0.0);
  EXPECT_EQ(wrapAngle(1.0), 1.0);
  EXPECT_EQ(wrapAngle(-1.0), -1.0);
  EXPECT_EQ(wrapAngle(-kPi), -kPi);
  const double justBelowPi = std::nextafter(kPi, 0.0);
  EXPECT_EQ(wrapAngle(justBelowPi), justBelowPi);
}

TEST(WrapAngleTest, PiMapsToMinusPi) {
  EXPECT_EQ(wrapAngle(kPi), -kPi);
  EXPECT_EQ(wrapAngle(3 * kPi), -kPi);
  EXPECT_EQ(wrapAngle(-3 * kPi), -kPi);
}

TEST(WrapAngleTest, WrapsByWholeTurns) {
  EXPECT_NEAR(wrapAngle(2 * kPi), 0.0, kTol);
  EXPECT_NEAR(wrapAngle(-2 * kPi), 0.0, kTol);
  EXPECT_NEAR(wrapAngle(1.5 * kPi), -0.5 * kPi, kTol);
  EXPECT_NEAR(wrapAngle(-1.5 * kPi), 0.5 * kPi, kTol);
  EXPECT_NEAR(wrapAngle(4.0), 4.0 - 2 * kPi, kTol);
  EXPECT_NEAR(wrapAngle(-4.0), -4.0 + 2 * kPi, kTol);
  EXPECT_NEAR(wrapAngle(100.0), 100.0 - 32 * kPi, 1e-11);
  EXPECT_NEAR(wrapAngle(-100.0), -100.0 + 32 * kPi, 1e-11);
}

TEST(WrapAngleTest, ResultIsAlwaysInTheHalfOpenRange) {
  for (int i = -20000; i <= 20000; ++i) {
    const double a = i * 0.001 * kPi;  // hits ±kPi·k exactly for many i
    const double w = wrapAngle(a);
    ASSERT_GE(w, -kPi) << a;
    ASSERT_LT(w, kPi) << a;
    // Same direction as the input.
    ASSERT_NEAR(std::cos(w), std::cos(a), 1e-9) << a;
    ASSERT_NEAR(std::sin(w), std::sin(a), 1e-9) << a;
  }
  const double justBelowMinusPi = std::nextafter(-kPi, -4.0);
  EXPECT_LT(wrapAngle(justBelowMinusPi), kPi);
  EXPECT_GE(wrapAngle(justBelowMinusPi), -kPi);
}

TEST(Vec2Test, AngleOfTheZeroVectorIsZero) {
  EXPECT_EQ((Vec2{0, 0}).angle(), 0.0);
  EXPECT_EQ((Vec2{-0.0, 0.0}).angle(), 0.0);
  EXPECT_EQ((Vec2{0.0, -0.0}).angle(), 0.0);
  EXPECT_EQ((Vec2{-0.0, -0.0}).angle(), 0.0);
  EXPECT_EQ((Vec2{}).length(), 0.0);
}

TEST(Vec2Test, AngleIsInRangeAndPointsBackwardsAsMinusPi) {
  EXPECT_EQ((Vec2{-1, 0}).angle(), -kPi);
  EXPECT_EQ((Vec2{-1, -0.0}).angle(), -kPi);
  EXPECT_EQ((Vec2{-2, 1e-300}).angle(), -kPi);  // atan2 rounds to π, which wraps
  EXPECT_NEAR((Vec2{0, 1}).angle(), kPi / 2, kTol);
  EXPECT_NEAR((Vec2{0, -1}).angle(), -kPi / 2, kTol);
  EXPECT_NEAR((Vec2{1, 1}).angle(), kPi / 4, kTol);
  EXPECT_NEAR((Vec2{-1, -1}).angle(), -3 * kPi / 4, kTol);
}

TEST(Vec2Test, PolarConstructionAndLength) {
  const Vec2 v = Vec2::polar(2.0, kPi / 3);
  EXPECT_NEAR(v.x, 1.0, kTol);
  EXPECT_NEAR(v.y, std::sqrt(3.0), kTol);
  EXPECT_NEAR(v.length(), 2.0, kTol);
  EXPECT_NEAR(v.angle(), kPi / 3, kTol);
  // An angle out of range gives the same vector as the wrapped one.
  const Vec2 w = Vec2::polar(1.0, kPi / 3 + 2 * kPi);
  EXPECT_NEAR(w.angle(), kPi / 3, 1e-9);
  EXPECT_EQ((Vec2{3, 4}).length(), 5.0);
  // r < 0: a scaled vector, pointing the other way.
  const Vec2 n = Vec2::polar(-1.0, 0.0);
  EXPECT_NEAR(n.angle(), -kPi, kTol);
  EXPECT_NEAR(n.length(), 1.0, kTol);
}

TEST(Vec2Test, RotationKeepsTheLengthAndAddsTheAngle) {
  const Vec2 r = Vec2{1, 0}.rotated(kPi / 2);
  EXPECT_NEAR(r.x, 0.0, kTol);
  EXPECT_NEAR(r.y, 1.0, kTol);
  const Vec2 v = Vec2::polar(0.7, 3.0);
  const Vec2 w = v.rotated(1.0);
  EXPECT_NEAR(w.length(), 0.7, kTol);
  EXPECT_NEAR(w.angle(), 4.0 - 2 * kPi, kTol);  // wrapped across ±π
  const Vec2 back = v.rotated(-1.5);
  EXPECT_NEAR(back.angle(), 1.5, kTol);
  EXPECT_EQ((Vec2{}).rotated(1.0), (Vec2{}));
}

TEST(Vec2Test, ArithmeticIsCartesian) {
  const Vec2 a{1, 2}, b{-3, 0.5};
  EXPECT_EQ(a + b, (Vec2{-2, 2.5}));
  EXPECT_EQ(a - b, (Vec2{4, 1.5}));
  EXPECT_EQ(-2.0 * a, (Vec2{-2, -4}));
  // (1, 0) + (1, π/2) = (√2, π/4): polar vectors are summed in Cartesian form.
  const Vec2 s = Vec2::polar(1, 0) + Vec2::polar(1, kPi / 2);
  EXPECT_NEAR(s.length(), std::sqrt(2.0), kTol);
  EXPECT_NEAR(s.angle(), kPi / 4, kTol);
  EXPECT_TRUE((Vec2{1, 2}) == (Vec2{1, 2}));
  EXPECT_FALSE((Vec2{1, 2}) == (Vec2{1, 3}));
}

// shorterThan decides |v| < r as std::hypot does: on vectors a few ulps either side of the
// circle of radius 0.1 (Ifsect's threshold) in every direction, at the extremes of the doubles,
// and for non-finite components.
TEST(Vec2Test, ShorterThanDecidesAsHypotDoes) {
  const double r = 0.1;
  int checked = 0, inside = 0;
  const auto expectSame = [&](Vec2 v) {
    const bool expected = std::hypot(v.x, v.y) < r;
    EXPECT_EQ(bt::shorterThan(v, r), expected) << v.x << ", " << v.y;
    ++checked;
    inside += expected;
  };
  for (int k = 0; k < 3600; ++k) {
    const double a = 2 * kPi * k / 3600;
    Vec2 v{r * std::cos(a), r * std::sin(a)};
    for (int step = 0; step < 6; ++step) {  // walk outwards over the boundary, ulp by ulp
      expectSame(v);
      v = {std::nextafter(v.x, 2 * v.x), std::nextafter(v.y, 2 * v.y)};
    }
    Vec2 w{r * std::cos(a), r * std::sin(a)};
    for (int step = 0; step < 6; ++step) {  // and inwards
      w = {std::nextafter(w.x, 0.0), std::nextafter(w.y, 0.0)};
      expectSame(w);
    }
    expectSame({0.5 * std::cos(a), 0.5 * std::sin(a)});
    expectSame({0.09 * std::cos(a), 0.09 * std::sin(a)});
  }
  EXPECT_GT(inside, 3600);            // both sides are covered
  EXPECT_LT(inside, checked - 3600);
  const double big = std::numeric_limits<double>::max(), tiny = std::numeric_limits<double>::denorm_min();
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  for (const Vec2 v : {Vec2{big, big}, Vec2{-big, 0}, Vec2{tiny, tiny}, Vec2{0, 0}, Vec2{-0.0, 0.0}, Vec2{1e-160, 1e-160},
                       Vec2{1e160, 0}, Vec2{inf, 0}, Vec2{0, -inf}, Vec2{nan, 0}, Vec2{0, nan}, Vec2{inf, nan}})
    expectSame(v);
}

}  // namespace
}  // namespace swarmbt
