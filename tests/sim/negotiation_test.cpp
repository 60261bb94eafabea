// Messages, group ids (Table 7.3), negotiation (eq 7.17/7.18) and the platform rules.
#include <gtest/gtest.h>

#include "sim/world.h"
#include "tests/sim/sim_test_util.h"

namespace swarmbt::sim {
namespace {

using testing::arenaWith;
using testing::kPi;
using testing::scriptedStep;
using testing::setVotes;
using testing::Vote;

// A 2-porter load at the origin: lifting points (0, −0.325) and (0, 0.325).
Scenario twoPorterLoad() { return arenaWith({{2, 0.0, 0.0, 0.0}}); }

// A 3-porter load at the origin; its lifting points, for placing robots on them.
Scenario threePorterLoad() { return arenaWith({{3, 0.0, 0.0, 0.0}}); }
std::vector<bt::Vec2> liftingPoints(int porters) {
  std::vector<bt::Vec2> points = loadGeometry(porters).lifting_points;
  return points;
}

TEST(Groups, OneRobotUnderATwoPorterLoadFormsNoGroup) {
  World world(twoPorterLoad(), {{0.0, 0.325, 0.0}, {0.4, 0.0, 0.0}});
  world.sense();
  world.communicate();
  EXPECT_EQ(world.robot(0).load_seen, 1);
  EXPECT_EQ(world.robot(0).group, 0);  // {0, 1, 0}: waiting for other porters
  EXPECT_EQ(world.robot(1).load_seen, 0);
  EXPECT_EQ(world.robot(1).group, 0);
}

TEST(Groups, BothPortersUnderTheirPointsFormTheGroup) {
  World world(twoPorterLoad(), {{0.0, 0.325, 0.0}, {0.01, -0.325, 1.0}, {0.4, 0.0, 0.0}});
  world.sense();
  world.communicate();
  EXPECT_EQ(world.robot(0).group, 1);  // {0, 1, 1}: ready to carry
  EXPECT_EQ(world.robot(1).group, 1);
  EXPECT_EQ(world.robot(2).group, 0);  // a bystander under the load's guiding markers
  world.sense();
  EXPECT_EQ(world.percept(0).porters, 1);  // sp
  EXPECT_EQ(world.percept(1).porters, 1);
  EXPECT_EQ(world.percept(2).porters, 0);
}

TEST(Groups, ThreePorterLoadNeedsAllThree) {
  const auto points = liftingPoints(3);
  {
    World world(threePorterLoad(), {{points[0].x, points[0].y, 0.0}, {points[1].x, points[1].y, 0.0}});
    world.sense();
    world.communicate();
    EXPECT_EQ(world.robot(0).load_seen, 1);
    EXPECT_EQ(world.robot(1).load_seen, 1);
    EXPECT_EQ(world.robot(0).group, 0);
    EXPECT_EQ(world.robot(1).group, 0);
  }
  World world(threePorterLoad(), {{points[0].x, points[0].y, 0.0},
                                  {points[1].x, points[1].y, 2.0},
                                  {points[2].x, points[2].y, -1.0}});
  world.sense();
  world.communicate();
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(world.robot(i).group, 1) << "robot " << i;
  world.sense();
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(world.percept(i).porters, 2) << "robot " << i;
}

TEST(Groups, AGroupMovesTogetherAndBreaksWhenItLeavesThePoints) {
  World world(twoPorterLoad(), {{0.0, 0.325, 0.0}, {0.0, -0.325, 0.0}});
  scriptedStep(world, {});
  EXPECT_EQ(world.robot(0).group, 1);
  EXPECT_EQ(world.robot(1).group, 1);
  // Robot 1 votes south, robot 0 nothing: the group's sum moves both, in step.
  int steps = 0;
  while (world.robot(1).group == 1 && steps < 50) {
    scriptedStep(world, {{}, {0.0, {0.0, -1.0}}});
    ++steps;
    if (world.robot(1).group == 1) {
      EXPECT_NEAR(world.robot(0).position_m.y - world.robot(1).position_m.y, 0.65, 1e-5);
    }
  }
  ASSERT_LT(steps, 50);
  // Robot 0's camera lost its marker first (it moved towards the load's centre): the group is
  // broken for both, although robot 1 still sees its marker.
  EXPECT_EQ(world.robot(0).load_seen, 0);
  EXPECT_EQ(world.robot(0).group, 0);
  EXPECT_EQ(world.robot(1).group, 0);
  EXPECT_EQ(world.load(0).status, LoadStatus::Resting);
}

TEST(Platform, NoLiftWithoutAGroup) {
  World world(twoPorterLoad(), {{0.0, 0.325, 0.0}});
  for (int k = 0; k < 10; ++k) {
    scriptedStep(world, {{127.0, {}}});
    EXPECT_EQ(world.robot(0).group, 0);
    EXPECT_EQ(world.robot(0).pgoal, 127.0);
    EXPECT_EQ(world.robot(0).vgoal, (bt::Vec2{0.0, 0.0}));  // no motion while p_goal != 0
    EXPECT_FALSE(world.robot(0).platform_up);
    EXPECT_EQ(world.load(0).status, LoadStatus::Resting);
  }
}

TEST(Platform, AGroupLiftsOnTheSumOfItsVotes) {
  World world(twoPorterLoad(), {{0.0, 0.325, 0.0}, {0.0, -0.325, 0.0}});
  world.sense();
  // Only robot 0 votes to lift; the group's p_goal is the sum, 127 for both.
  setVotes(world, {{127.0, {}}, {0.0, {0.3, 0.0}}});
  world.communicate();
  EXPECT_EQ(world.robot(0).pgoal, 127.0);
  EXPECT_EQ(world.robot(1).pgoal, 127.0);
  EXPECT_EQ(world.robot(1).vgoal, (bt::Vec2{0.0, 0.0}));
  world.act();
  EXPECT_TRUE(world.robot(0).platform_up);
  EXPECT_TRUE(world.robot(1).platform_up);
  EXPECT_EQ(world.load(0).status, LoadStatus::Carried);
  EXPECT_EQ(world.load(0).porters, (std::vector<int>{0, 1}));
  EXPECT_EQ(world.robot(0).carrying, 0);
}

TEST(Platform, OpposedVotesCancel) {
  World world(twoPorterLoad(), {{0.0, 0.325, 0.0}, {0.0, -0.325, 0.0}});
  world.sense();
  setVotes(world, {{1.0, {}}, {-1.0, {}}});
  world.communicate();
  EXPECT_EQ(world.robot(0).pgoal, 0.0);
  world.act();
  EXPECT_FALSE(world.robot(0).platform_up);
  EXPECT_EQ(world.load(0).status, LoadStatus::Resting);
  // A negative p_goal with the platform down does nothing either.
  world.sense();
  setVotes(world, {{-1.0, {}}, {-1.0, {}}});
  world.communicate();
  EXPECT_EQ(world.robot(0).pgoal, -2.0);
  world.act();
  EXPECT_FALSE(world.robot(0).platform_up);
}

TEST(Negotiation, GroupMembersSumTheirVelocityVotes) {
  // Robots 0, 1: a group; robot 2 (under the guiding markers, within 1 m) is not in it.
  World world(twoPorterLoad(), {{0.0, 0.325, 0.0}, {0.0, -0.325, kPi / 3}, {0.4, 0.0, 0.0}});
  world.sense();
  setVotes(world, {{0.0, {0.3, 0.0}}, {0.0, {0.0, 0.4}}, {0.0, {1.0, 0.0}}});
  world.communicate();
  const double eps = 1e-12;
  EXPECT_NEAR(world.robot(0).vgoal.x, 0.3, eps);
  EXPECT_NEAR(world.robot(0).vgoal.y, 0.4, eps);
  EXPECT_NEAR(world.robot(1).vgoal.x, 0.3, eps);
  EXPECT_NEAR(world.robot(1).vgoal.y, 0.4, eps);
  EXPECT_NEAR(world.robot(2).vgoal.x, 1.0, eps);  // g = 0: its own vote only
  EXPECT_NEAR(world.robot(2).vgoal.y, 0.0, eps);
  EXPECT_EQ(world.robot(0).pgoal, 0.0);
}

TEST(Negotiation, RobotsWithoutAGroupActAlone) {
  World world(twoPorterLoad(), {{1.0, 1.0, 0.0}, {1.5, 1.0, 0.0}});
  world.sense();
  setVotes(world, {{0.0, {0.5, 0.0}}, {2.0, {0.0, 1.0}}});
  world.communicate();
  EXPECT_NEAR(world.robot(0).vgoal.x, 0.5, 1e-12);
  EXPECT_EQ(world.robot(0).pgoal, 0.0);
  EXPECT_EQ(world.robot(1).pgoal, 2.0);
  EXPECT_EQ(world.robot(1).vgoal, (bt::Vec2{0.0, 0.0}));
}

}  // namespace
}  // namespace swarmbt::sim
