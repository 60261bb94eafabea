// Actuation, and a 2-porter lift, carry and delivery scripted step by step.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/constants.h"
#include "sim/evaluation.h"
#include "sim/kinematics.h"
#include "sim/world.h"
#include "tests/sim/sim_test_util.h"

namespace swarmbt::sim {
namespace {

using testing::arenaWith;
using testing::kPi;
using testing::scriptedStep;
using testing::Vote;

TEST(Kinematics, WheelSpeedsOfEquation62) {
  const auto w = wheelSpeeds({0.1, 0.05}, 0.5);
  const double s = std::sin(kPi / 3), c = std::cos(kPi / 3);
  EXPECT_NEAR(w[0], -s * 0.1 + c * 0.05 + 0.12 * 0.5, 1e-15);
  EXPECT_NEAR(w[1], -0.05 + 0.12 * 0.5, 1e-15);
  EXPECT_NEAR(w[2], s * 0.1 + c * 0.05 + 0.12 * 0.5, 1e-15);
  const bt::Vec2 back = bodyVelocity(wheelSpeeds({0.1, -0.07}));
  EXPECT_NEAR(back.x, 0.1, 1e-15);
  EXPECT_NEAR(back.y, -0.07, 1e-15);
}

TEST(Kinematics, WheelLimitScalesTheVelocityUniformly) {
  // (0.2, 0): wheels ∓0.2·sin(π/3) = ∓0.1732 > 0.17, scaled by 0.17/0.1732.
  const bt::Vec2 v = limitByWheels({0.2, 0.0});
  EXPECT_NEAR(v.x, 0.17 / std::sin(kPi / 3), 1e-12);
  EXPECT_NEAR(v.y, 0.0, 1e-15);
  // (0, 0.2): wheel 2 at −0.2: scaled to 0.17 m/s.
  EXPECT_NEAR(limitByWheels({0.0, 0.2}).y, 0.17, 1e-12);
  // Slow enough: unchanged.
  EXPECT_EQ(limitByWheels({0.1, 0.0}), (bt::Vec2{0.1, 0.0}));
  // Goal vectors are saturated to 1, times V_max, through the body frame of θ.
  const bt::Vec2 t = targetVelocity({5.0, 0.0}, kPi / 2);  // east = body −y: wheel 2 limits
  EXPECT_NEAR(t.x, 0.17, 1e-12);
  EXPECT_NEAR(t.y, 0.0, 1e-12);
  const bt::Vec2 half = targetVelocity({0.5, 0.0}, 0.0);
  EXPECT_NEAR(half.x, 0.1, 1e-12);
}

TEST(Actuation, ARobotReachesItsTargetVelocity) {
  World world(arenaWith({{2, -1.5, 1.5, 0.0}}), {{-1.0, -1.0, 0.0}, {-1.0, 1.0, kPi / 6}});
  for (int k = 0; k < 30; ++k) scriptedStep(world, {{0.0, {1.0, 0.0}}, {0.0, {1.0, 0.0}}});
  EXPECT_NEAR(world.robot(0).velocity_mps.x, 0.17 / std::sin(kPi / 3), 1e-4);
  EXPECT_NEAR(world.robot(0).velocity_mps.y, 0.0, 1e-6);
  EXPECT_NEAR(world.robot(1).velocity_mps.x, 0.17, 1e-4);  // θ = π/6: east is body −π/6, wheel 1 limits
  EXPECT_NEAR(world.robot(1).velocity_mps.y, 0.0, 1e-6);
  EXPECT_NEAR(world.robot(0).heading_rad, 0.0, 1e-6);
}

// Offsets of the porters from the load's centre, global frame.
std::vector<bt::Vec2> offsets(const World& world, std::size_t load) {
  std::vector<bt::Vec2> out;
  for (int p : world.load(load).porters)
    out.push_back(world.robot(static_cast<std::size_t>(p)).position_m - world.load(load).position_m);
  return out;
}

TEST(Transport, TwoPortersLiftCarryAndDeliver) {
  World world(arenaWith({{2, 0.0, 0.0, 0.0}}), {{0.0, 0.325, 0.0}, {0.0, -0.325, 0.0}, {0.0, 1.2, 0.0}});
  world.beginScoring();
  // Step 1: both porters under their points, both vote to lift: the group forms and lifts.
  scriptedStep(world, {{127.0, {}}, {127.0, {}}});
  EXPECT_EQ(world.robot(0).group, 1);
  EXPECT_EQ(world.robot(1).group, 1);
  EXPECT_TRUE(world.robot(0).platform_up);
  EXPECT_TRUE(world.robot(1).platform_up);
  EXPECT_FALSE(world.robot(2).platform_up);
  EXPECT_EQ(world.load(0).status, LoadStatus::Carried);
  EXPECT_TRUE(world.load(0).lifted);
  const std::vector<bt::Vec2> start = offsets(world, 0);
  ASSERT_EQ(start.size(), 2u);
  EXPECT_NEAR(start[0].y, 0.325, 1e-6);
  EXPECT_NEAR(start[1].y, -0.325, 1e-6);

  // Step 2: camera off, l = 0, g kept: state {1, 0, 1}; sp still counts the partner.
  world.sense();
  EXPECT_FALSE(world.percept(0).load_seen);
  EXPECT_EQ(world.percept(0).vlift, (bt::Vec2{1.0, 0.0}));
  EXPECT_EQ(world.robot(0).load_seen, 0);
  EXPECT_EQ(world.percept(0).porters, 1);
  world.communicate();
  EXPECT_EQ(world.robot(0).group, 1);
  world.act();
  world.physics();

  // Carry east: both vote east; the load follows, the porters keep their offsets.
  int steps = 0;
  while (world.robot(0).position_m.x < 1.6 && steps < 200) {
    scriptedStep(world, {{0.0, {1.0, 0.0}}, {0.0, {1.0, 0.0}}});
    ++steps;
    const std::vector<bt::Vec2> now = offsets(world, 0);
    for (std::size_t k = 0; k < now.size(); ++k)
      ASSERT_LT((now[k] - start[k]).length(), 0.01) << "step " << steps << " porter " << k;
    ASSERT_NEAR(world.load(0).angle_rad, 0.0, 1e-3);
    EXPECT_EQ(world.load(0).status, LoadStatus::Carried);
  }
  ASSERT_LT(steps, 200);
  // Both porters have θ = 0: they move at the same speed, 0.17/sin(π/3) m/s once started.
  const double before = world.load(0).position_m.x;
  scriptedStep(world, {{0.0, {1.0, 0.0}}, {0.0, {1.0, 0.0}}});
  EXPECT_NEAR(world.load(0).position_m.x - before, 0.1 * 0.17 / std::sin(kPi / 3), 2e-4);
  EXPECT_NEAR(world.load(0).position_m.y, 0.0, 1e-4);

  // A porter within r_nest of a marker votes to lower: the load is delivered.
  const double deliveredX = world.load(0).position_m.x;
  const double controllerTime = world.scoredTime_s();
  scriptedStep(world, {{-128.0, {}}, {0.0, {1.0, 0.0}}});
  EXPECT_EQ(world.load(0).status, LoadStatus::Delivered);
  EXPECT_FALSE(world.robot(0).platform_up);
  EXPECT_FALSE(world.robot(1).platform_up);
  EXPECT_EQ(world.robot(0).carrying, -1);
  EXPECT_NEAR(world.load(0).delivered_at_s, controllerTime + 0.1, 1e-9);
  EXPECT_NEAR(world.load(0).position_m.x, deliveredX, 1e-3);  // no motion while p_goal != 0
  EXPECT_TRUE(world.allDelivered());
  // The load is gone: the cameras see nothing, the group breaks.
  scriptedStep(world, {});
  EXPECT_EQ(world.robot(0).load_seen, 0);
  EXPECT_EQ(world.robot(0).group, 0);
  EXPECT_EQ(world.robot(1).group, 0);

  // Fitness: f1 = ΔX / (t_life V_max), f2 = 0, f3 = 1 (both points covered all its life).
  const Evaluation e = fitnessOf(world, 7);
  ASSERT_EQ(e.loads.size(), 1u);
  const LoadResult& l = e.loads[0];
  EXPECT_TRUE(l.delivered);
  EXPECT_NEAR(l.delivered_at_s, controllerTime + 0.1, 1e-9);
  EXPECT_NEAR(l.t_life_s, l.delivered_at_s, 1e-12);
  EXPECT_NEAR(l.f1, l.x_final_m / (l.t_life_s * 0.2), 1e-12);
  EXPECT_GT(l.f1, 0.5);
  EXPECT_EQ(l.f2, 0.0);
  EXPECT_NEAR(l.f3, 1.0, 1e-9);
  EXPECT_NEAR(e.fitness, l.f1 + 1.0, 1e-9);
  EXPECT_NEAR(e.normalised, (e.fitness + 1.0) / 3.0, 1e-12);
  EXPECT_EQ(e.lifted, 1);
  EXPECT_EQ(e.delivered, 1);
}

TEST(Transport, LoweringAwayFromTheNestLeavesTheLoadAndTheGroup) {
  World world(arenaWith({{2, 0.0, 0.0, 0.0}}), {{0.0, 0.325, 0.0}, {0.0, -0.325, 0.0}});
  scriptedStep(world, {{1.0, {}}, {1.0, {}}});
  ASSERT_EQ(world.load(0).status, LoadStatus::Carried);
  for (int k = 0; k < 20; ++k) scriptedStep(world, {{0.0, {0.0, 1.0}}, {0.0, {0.0, 1.0}}});  // north
  const double y = world.load(0).position_m.y;
  EXPECT_GT(y, 0.3);
  scriptedStep(world, {{-1.0, {}}, {-1.0, {}}});
  EXPECT_EQ(world.load(0).status, LoadStatus::Resting);
  EXPECT_FALSE(world.robot(0).platform_up);
  // The porters are still under their markers: the next step keeps the group, and the load
  // stays where it was put down.
  scriptedStep(world, {});
  EXPECT_EQ(world.robot(0).load_seen, 1);
  EXPECT_EQ(world.robot(0).group, 1);
  EXPECT_EQ(world.robot(1).group, 1);
  for (int k = 0; k < 10; ++k) scriptedStep(world, {});
  EXPECT_NEAR(world.load(0).position_m.y, y, 1e-6);
  // And it can be lifted again.
  scriptedStep(world, {{1.0, {}}, {0.0, {}}});
  EXPECT_EQ(world.load(0).status, LoadStatus::Carried);
}

TEST(Transport, RaysSeeOtherLoadsOnlyWithThePlatformUp) {
  // Load 2's west edge is 0.14 m east of the porters' bodies.
  const Scenario s = arenaWith({{2, 0.0, 0.0, 0.0}, {2, 0.125 + 0.14 + 0.5 / 2.7, 0.0, 0.0}});
  World world(s, {{0.0, 0.325, 0.0}, {0.0, -0.325, 0.0}});
  world.sense();
  EXPECT_EQ(world.percept(0).proximity[0], 0.0);
  testing::setVotes(world, {{1.0, {}}, {1.0, {}}});
  world.communicate();
  world.act();
  ASSERT_TRUE(world.robot(0).platform_up);
  world.sense();  // no physics: the same places
  EXPECT_NEAR(world.percept(0).proximity[0], 1.0 - 0.14 / 0.15, 2e-6);
  EXPECT_NEAR(world.percept(1).proximity[0], 1.0 - 0.14 / 0.15, 2e-6);
  // The carried load itself is not seen: nothing to the west, north or south.
  EXPECT_EQ(world.percept(0).proximity[8], 0.0);
  EXPECT_EQ(world.percept(0).proximity[12], 0.0);
}

TEST(Transport, CarriedLoadsStopAtTheWalls) {
  // A 2-porter load carried south against the south wall: the load (it collides with walls)
  // stops there and the porters with it.
  World world(arenaWith({{2, 0.0, -1.5, 0.0}}), {{0.0, -1.175, 0.0}, {0.0, -1.825, 0.0}});
  scriptedStep(world, {{1.0, {}}, {1.0, {}}});
  ASSERT_EQ(world.load(0).status, LoadStatus::Carried);
  for (int k = 0; k < 150; ++k) scriptedStep(world, {{0.0, {0.0, -1.0}}, {0.0, {0.0, -1.0}}});
  // The load's south edge (0.45 m from its centre) rests on the wall at y = −2.5.
  EXPECT_NEAR(world.load(0).position_m.y, -2.5 + 0.45, 0.02);
  EXPECT_GT(world.robot(1).position_m.y, -2.5 + kRobotRadius_m);
}

}  // namespace
}  // namespace swarmbt::sim
