// The sense stage against hand-computed values: distance sensors (ray casts), body cameras,
// nest markers, the platform camera, the heading, and the SPEC §4 vectors built from them.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/constants.h"
#include "sim/world.h"
#include "tests/sim/sim_test_util.h"

namespace swarmbt::sim {
namespace {

using testing::arenaWith;
using testing::kPi;

// Box2D casts rays in single precision.
constexpr double kRayTolerance = 2e-6;
constexpr double kTolerance = 1e-9;

Scenario emptyArena() { return arenaWith({{2, -1.5, 1.5, 0.0}}); }  // a load far from the tests' robots

// Distance from a ray's start o along unit u to a circle (centre c, radius r); +inf if missed.
double rayToCircle(bt::Vec2 o, bt::Vec2 u, bt::Vec2 c, double r) {
  const bt::Vec2 d = c - o;
  const double along = d.x * u.x + d.y * u.y;
  const double across2 = d.x * d.x + d.y * d.y - along * along;
  if (across2 > r * r) return INFINITY;
  const double t = along - std::sqrt(r * r - across2);
  return t >= 0 ? t : INFINITY;  // the start is outside the circle: t < 0 means it lies behind
}

double reading(double distance) { return distance >= kProxRange_m ? 0.0 : 1.0 - distance / kProxRange_m; }

bt::Vec2 sumOfReadings(const Percept& p) {
  bt::Vec2 v;
  for (int j = 0; j < kProxSensors; ++j) v = v + bt::Vec2::polar(p.proximity[j], kPi * j / 8);
  return v;
}

void expectVec(bt::Vec2 actual, bt::Vec2 expected, double tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
}

TEST(Sensing, DistanceSensorsAgainstTheEastWall) {
  World world(emptyArena(), {{2.25, 0.0, 0.0}});
  world.sense();
  const Percept& p = world.percept(0);
  // Sensor 0 looks east: the body edge is at 2.375, the wall at 2.5.
  const double side = 0.25 / std::cos(kPi / 8) - 0.125;  // sensors 1 and 15, at ±π/8
  for (int j = 0; j < kProxSensors; ++j) {
    const double expected = j == 0 ? reading(0.125) : (j == 1 || j == 15) ? reading(side) : 0.0;
    EXPECT_NEAR(p.proximity[j], expected, kRayTolerance) << "sensor " << j;
  }
  EXPECT_NEAR(p.proximity[0], 1.0 / 6.0, kRayTolerance);
  // vprox: Σ (P_j, ∠q_j), body frame = heading frame for a still robot with θ = 0.
  expectVec(p.vprox, {1.0 / 6.0 + 2 * reading(side) * std::cos(kPi / 8), 0.0}, kRayTolerance);
}

TEST(Sensing, DistanceSensorsTurnWithTheCompassOrientation) {
  // θ = π/2: sensor 12 (at 3π/2 in the body frame) looks east.
  World world(emptyArena(), {{2.25, 0.0, kPi / 2}});
  world.sense();
  const Percept& p = world.percept(0);
  const double side = 0.25 / std::cos(kPi / 8) - 0.125;
  for (int j = 0; j < kProxSensors; ++j) {
    const double expected = j == 12 ? reading(0.125) : (j == 11 || j == 13) ? reading(side) : 0.0;
    EXPECT_NEAR(p.proximity[j], expected, kRayTolerance) << "sensor " << j;
  }
  // Still robot: ϕ = θ, so the heading frame is the body frame: the wall is to the right.
  expectVec(p.vprox, {0.0, -(1.0 / 6.0 + 2 * reading(side) * std::cos(kPi / 8))}, kRayTolerance);
}

TEST(Sensing, DistanceSensorsAgainstAnotherRobot) {
  World world(emptyArena(), {{0.0, 0.0, 0.0}, {0.3, 0.0, 1.0}});  // 0.05 m between the bodies
  world.sense();
  const Percept& p = world.percept(0);
  for (int j = 0; j < kProxSensors; ++j) {
    const bt::Vec2 u = bt::Vec2::polar(1.0, kPi * j / 8);
    const double d = rayToCircle(kRobotRadius_m * u, u, {0.3, 0.0}, kRobotRadius_m);
    EXPECT_NEAR(p.proximity[j], std::isfinite(d) ? reading(d) : 0.0, kRayTolerance) << "sensor " << j;
  }
  EXPECT_NEAR(p.proximity[0], 2.0 / 3.0, kRayTolerance);
  EXPECT_GT(p.proximity[1], 0.0);  // sensors ±π/8 hit the other body too
  EXPECT_GT(p.proximity[15], 0.0);
  EXPECT_EQ(p.proximity[2], 0.0);
  expectVec(p.vprox, sumOfReadings(p), 1e-12);
  // The other robot (θ = 1) sees robot 0 with its sensors nearest to west (q ≈ π − 1).
  const Percept& q = world.percept(1);
  for (int j = 0; j < kProxSensors; ++j) {
    const bt::Vec2 u = bt::Vec2::polar(1.0, 1.0 + kPi * j / 8);
    const double d = rayToCircle(bt::Vec2{0.3, 0.0} + kRobotRadius_m * u, u, {0.0, 0.0}, kRobotRadius_m);
    EXPECT_NEAR(q.proximity[j], std::isfinite(d) ? reading(d) : 0.0, kRayTolerance) << "sensor " << j;
  }
}

TEST(Sensing, NothingInRangeReadsZero) {
  World world(emptyArena(), {{0.0, 0.0, 0.7}, {0.5, 0.0, 0.0}});  // 0.25 m between the bodies
  world.sense();
  for (int j = 0; j < kProxSensors; ++j) EXPECT_EQ(world.percept(0).proximity[j], 0.0);
  EXPECT_EQ(world.percept(0).vprox, (bt::Vec2{0.0, 0.0}));
}

TEST(Sensing, LoadsAreInvisibleToRaysWithThePlatformDown) {
  World world(arenaWith({{2, 0.0, 0.0, 0.0}}), {{0.0, 0.325, 0.0}, {-0.3, 0.0, 0.0}});
  world.sense();
  for (int j = 0; j < kProxSensors; ++j) EXPECT_EQ(world.percept(0).proximity[j], 0.0);
}

TEST(Sensing, NeighboursGiveAttraction) {
  // Robot 0 with θ = 0.3 (still, so ϕ = 0.3); neighbours at 0.5 m east and 0.75 m south; one
  // robot farther than the body cameras' 1 m from everybody.
  World world(emptyArena(), {{0.0, 0.0, 0.3}, {0.5, 0.0, 0.0}, {0.0, -0.75, 0.0}, {1.25, 1.2, 0.0}});
  world.sense();
  const Percept& p = world.percept(0);
  EXPECT_EQ(p.neighbours, 2);
  const bt::Vec2 global = bt::Vec2{1.0 / 1.5, 0.0} + bt::Vec2{0.0, -1.0 / 1.75};
  expectVec(p.vattr, global.rotated(-0.3), kTolerance);
  // No message has been received yet: no recruiter, no porter.
  EXPECT_EQ(p.recruiters, 0);
  EXPECT_EQ(p.vrecr, (bt::Vec2{1.0, 0.0}));
  EXPECT_EQ(p.porters, 0);
  // Robot 3 sees nobody: (1, 0).
  EXPECT_EQ(world.percept(3).neighbours, 0);
  EXPECT_EQ(world.percept(3).vattr, (bt::Vec2{1.0, 0.0}));
}

TEST(Sensing, NestMarkers) {
  World world(emptyArena(), {{1.75, 0.25, 0.5}, {2.0, -1.4, 0.0}, {1.0, 0.0, -2.0}});
  world.sense();
  // Robot 0: nearest marker (2.5, 0) at sqrt(0.625) m; d_nest = r_h − 1 + 2R + 0.1.
  const Percept& p = world.percept(0);
  const double rh = std::sqrt(0.75 * 0.75 + 0.25 * 0.25);
  EXPECT_TRUE(p.nest_seen);
  EXPECT_NEAR(p.nest_range_m, rh, 1e-7);
  const bt::Vec2 dir{0.75 / rh, -0.25 / rh};
  expectVec(p.vhome, ((rh - 0.65) * dir).rotated(-0.5), 1e-7);
  // Robot 1: marker (2.5, −1) at sqrt(0.41) < 0.65 m: d_nest = 0, at the nest.
  EXPECT_TRUE(world.percept(1).nest_seen);
  EXPECT_NEAR(world.percept(1).nest_range_m, std::sqrt(0.41), 1e-7);
  EXPECT_EQ(world.percept(1).vhome, (bt::Vec2{0.0, 0.0}));
  // Robot 2: no marker within 1 m: east, (1, −θ) in its heading frame (still: ϕ = θ = −2).
  EXPECT_FALSE(world.percept(2).nest_seen);
  expectVec(world.percept(2).vhome, bt::Vec2{1.0, 0.0}.rotated(2.0), kTolerance);
}

TEST(Sensing, PlatformCameraSeesLiftingPointsAndGuidingMarkers) {
  // Lifting points of a 2-porter load at angle 0: (x, y ∓ 0.325).
  const Scenario s = arenaWith({{2, 0.0, 0.0, 0.0}, {2, -1.5, 0.0, 0.0}, {2, 1.5, 0.0, 0.0}});
  World world(s, {{0.03, 0.325, 0.0},               // 0: marker 2 of load 1, 0.03 m west of the centre
                  {0.045, -0.325, 0.0},             // 1: marker 1 of load 1 just touches the square's edge
                  {-1.5 + 0.055, 0.325, 0.0},       // 2: marker 0.015 m outside the square: guiding markers
                  {-1.5 + 0.055, -0.325, kPi / 4},  // 3: the same offset, square turned by 45°: marker
                  {1.7, 0.1, 0.0},                  // 4: over the east edge of load 3: guiding markers
                  {2.0, -1.5, 0.0}});               // 5: no load above
  world.sense();
  const Percept& p0 = world.percept(0);
  EXPECT_TRUE(p0.load_seen);
  EXPECT_EQ(p0.load_id, 1);
  EXPECT_EQ(p0.multiplicity, 2);
  EXPECT_EQ(p0.lifting_point, 1);
  EXPECT_NEAR(p0.lift_range_m, 0.03, 1e-7);
  expectVec(p0.vlift, {-(0.03 + 0.05), 0.0}, 1e-7);  // d_lift = r_c − w/2 + 0.1
  EXPECT_EQ(world.robot(0).load_seen, 1);

  const Percept& p1 = world.percept(1);
  EXPECT_EQ(p1.load_id, 1);
  EXPECT_EQ(p1.lifting_point, 0);
  expectVec(p1.vlift, {-0.095, 0.0}, 1e-7);

  const Percept& p2 = world.percept(2);
  EXPECT_TRUE(p2.load_seen);
  EXPECT_EQ(p2.load_id, 0);  // guiding markers carry no id
  EXPECT_EQ(p2.multiplicity, 0);
  EXPECT_EQ(p2.seen_load, 1);
  EXPECT_EQ(p2.lifting_point, -1);
  expectVec(p2.vlift, {-0.105, 0.0}, 1e-7);
  EXPECT_EQ(world.robot(2).load_seen, 0);

  const Percept& p3 = world.percept(3);
  EXPECT_EQ(p3.load_id, 2);
  EXPECT_EQ(p3.lifting_point, 0);
  expectVec(p3.vlift, bt::Vec2{-0.105, 0.0}.rotated(-kPi / 4), 1e-7);  // heading frame: ϕ = θ = π/4

  const Percept& p4 = world.percept(4);
  EXPECT_EQ(p4.load_id, 0);
  EXPECT_EQ(p4.seen_load, 2);
  const bt::Vec2 toPoint = bt::Vec2{1.5, 0.325} - bt::Vec2{1.7, 0.1};
  EXPECT_NEAR(p4.lift_range_m, toPoint.length(), 1e-7);
  expectVec(p4.vlift, ((toPoint.length() + 0.05) / toPoint.length()) * toPoint, 1e-7);

  const Percept& p5 = world.percept(5);
  EXPECT_FALSE(p5.load_seen);
  EXPECT_EQ(p5.load_id, 0);
  EXPECT_EQ(p5.vlift, (bt::Vec2{1.0, 0.0}));
}

TEST(Sensing, RecruitersAndPortersComeFromLastStepsMessages) {
  const Scenario s = arenaWith({{2, 0.0, 0.0, 0.0}, {2, -1.5, 0.0, 0.0}});
  World world(s, {{0.0, 0.325, 0.0},          // 0, 1: both lifting points of load 1
                  {0.0, -0.325, 0.0},
                  {-1.5, 0.325, 0.0},         // 2: lifting point of load 2, alone: a recruiter
                  {-1.5 + 0.3, -0.25, 0.0}});  // 3: near robot 2, under load 2's guiding markers
  world.sense();
  world.communicate();
  EXPECT_EQ(world.robot(0).group, 1);
  EXPECT_EQ(world.robot(1).group, 1);
  EXPECT_EQ(world.robot(2).group, 0);
  EXPECT_EQ(world.robot(3).group, 0);
  world.sense();  // no physics in between: the same places
  EXPECT_EQ(world.percept(0).porters, 1);
  EXPECT_EQ(world.percept(1).porters, 1);
  EXPECT_EQ(world.percept(2).porters, 0);
  // Robot 3 hears robot 2 (l = 2, g = 0): one recruiter at distance |d|.
  const Percept& p3 = world.percept(3);
  EXPECT_EQ(p3.recruiters, 1);
  const bt::Vec2 d = bt::Vec2{-1.5, 0.325} - bt::Vec2{-1.2, -0.25};
  expectVec(p3.vrecr, (1.0 / (1.0 + d.length()) / d.length()) * d, 1e-7);
  // Robots 0 and 1 are in a group: no recruiters for anybody; robot 2 hears nobody with l != 0.
  EXPECT_EQ(world.percept(2).recruiters, 0);
  EXPECT_EQ(world.percept(2).vrecr, (bt::Vec2{1.0, 0.0}));
}

TEST(Sensing, HeadingFollowsTheVelocityAndIsKeptWhenStill) {
  World world(emptyArena(), {{0.0, 0.0, 0.3}});
  world.sense();
  EXPECT_EQ(world.robot(0).heading_rad, 0.3);  // at start ϕ = θ
  for (int k = 0; k < 10; ++k) testing::scriptedStep(world, {{0.0, {0.0, 1.0}}});  // north
  world.sense();
  EXPECT_NEAR(world.robot(0).heading_rad, kPi / 2, 1e-6);
  // The nest vector of a robot moving north: east is to its right.
  EXPECT_NEAR(world.percept(0).vhome.angle(), -kPi / 2, 1e-6);
  for (int k = 0; k < 40; ++k) testing::scriptedStep(world, {});
  world.sense();
  EXPECT_LT(world.robot(0).velocity_mps.length(), kStillSpeed_mps);
  EXPECT_NEAR(world.robot(0).heading_rad, kPi / 2, 1e-6);
}

}  // namespace
}  // namespace swarmbt::sim
