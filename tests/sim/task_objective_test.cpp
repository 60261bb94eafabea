// The task objective (sim/task_objective.h): its formula, its ordering of outcomes, and its
// value in a scripted world with a delivered, a lifted and an untouched load.
#include "sim/task_objective.h"

#include <gtest/gtest.h>

#include "sim/evaluation.h"
#include "sim/world.h"
#include "tests/sim/sim_test_util.h"

namespace swarmbt::sim {
namespace {

using testing::arenaWith;
using testing::scriptedStep;

LoadResult delivered(double at_s) {
  LoadResult l;
  l.lifted = l.delivered = true;
  l.delivered_at_s = at_s;
  return l;
}
LoadResult lifted(double progress) {
  LoadResult l;
  l.lifted = true;
  l.progress = progress;
  return l;
}
LoadResult untouched(double f3) {
  LoadResult l;
  l.f2 = -1;
  l.f3 = f3;
  return l;
}

TEST(TaskObjective, LoadScoresFollowTheFormula) {
  EXPECT_DOUBLE_EQ(loadTaskScore(delivered(30.0), 120.0), 0.6 + 0.4 * 0.75);
  EXPECT_DOUBLE_EQ(loadTaskScore(delivered(0.1), 120.0), 0.6 + 0.4 * (1 - 0.1 / 120));
  EXPECT_DOUBLE_EQ(loadTaskScore(delivered(120.0), 120.0), 0.6);
  EXPECT_DOUBLE_EQ(loadTaskScore(lifted(0.0), 120.0), 0.25);
  EXPECT_DOUBLE_EQ(loadTaskScore(lifted(0.5), 120.0), 0.375);
  EXPECT_DOUBLE_EQ(loadTaskScore(lifted(1.0), 120.0), 0.5);
  EXPECT_DOUBLE_EQ(loadTaskScore(untouched(0.0), 120.0), 0.0);
  EXPECT_DOUBLE_EQ(loadTaskScore(untouched(0.4), 120.0), 0.1);
  EXPECT_DOUBLE_EQ(loadTaskScore(untouched(1.0), 120.0), 0.25);
}

TEST(TaskObjective, EveryDeliveryOutranksEveryCarryWhichOutranksEveryCover) {
  const double latestDelivery = loadTaskScore(delivered(120.0), 120.0);
  const double bestCarry = loadTaskScore(lifted(1.0), 120.0);
  const double worstCarry = loadTaskScore(lifted(0.0), 120.0);
  const double bestCover = loadTaskScore(untouched(1.0), 120.0);
  EXPECT_GT(latestDelivery, bestCarry);
  EXPECT_GT(worstCarry, loadTaskScore(untouched(0.99), 120.0));
  EXPECT_EQ(worstCarry, bestCover);  // the bands meet: a lift is worth what full cover is
  EXPECT_GT(loadTaskScore(delivered(50.0), 120.0), loadTaskScore(delivered(60.0), 120.0));  // sooner is better
}

TEST(TaskObjective, NestGapIsTheDistanceBeyondTheNestRadius) {
  const Scenario s = thesisScenario();  // markers on the east wall at y = -2..2, r_nest = 1 m
  EXPECT_NEAR(nestGap_m(s, {0.0, 0.0}), 2.5 - 1.0, 1e-12);
  EXPECT_NEAR(nestGap_m(s, {-1.5, 0.5}), std::hypot(4.0, 0.5) - 1.0, 1e-12);
  EXPECT_EQ(nestGap_m(s, {2.0, 1.0}), 0.0);  // inside the nest zone
  Scenario none = s;
  none.nest_markers.clear();
  EXPECT_EQ(nestGap_m(none, {0.0, 0.0}), 0.0);
}

// Load 1 is lifted, carried east and delivered; load 2 is lifted and carried part of the way;
// load 3 is never lifted, one of its two lifting points covered throughout.
TEST(TaskObjective, DeliveredLiftedAndUntouchedLoadsInAScriptedRun) {
  World world(arenaWith({{2, 0.0, 0.0, 0.0}, {2, -1.5, -1.5, 0.0}, {2, -1.5, 1.5, 0.0}}),
              {{0.0, 0.325, 0.0}, {0.0, -0.325, 0.0}, {-1.5, -1.175, 0.0}, {-1.5, -1.825, 0.0}, {-1.5, 1.825, 0.0}});
  world.beginScoring();
  scriptedStep(world, {{127.0, {}}, {127.0, {}}, {127.0, {}}, {127.0, {}}});
  ASSERT_EQ(world.load(0).status, LoadStatus::Carried);
  ASSERT_EQ(world.load(1).status, LoadStatus::Carried);
  for (int k = 0; world.robot(0).position_m.x < 1.6 && k < 200; ++k) {
    const bt::Vec2 second = k < 50 ? bt::Vec2{1.0, 0.0} : bt::Vec2{};
    scriptedStep(world, {{0.0, {1.0, 0.0}}, {0.0, {1.0, 0.0}}, {0.0, second}, {0.0, second}});
  }
  scriptedStep(world, {{-128.0, {}}, {0.0, {}}});
  ASSERT_EQ(world.load(0).status, LoadStatus::Delivered);
  ASSERT_EQ(world.load(1).status, LoadStatus::Carried);

  const Evaluation e = fitnessOf(world, 3);
  ASSERT_EQ(e.loads.size(), 3u);
  const double tSim = 120.0;  // the scenario's controller time, not the time simulated so far
  const LoadResult& one = e.loads[0];
  EXPECT_TRUE(one.delivered);
  EXPECT_DOUBLE_EQ(one.task, 0.6 + 0.4 * (1.0 - one.delivered_at_s / tSim));
  EXPECT_GT(one.task, 0.9);  // delivered within about 12 s

  const LoadResult& two = e.loads[1];
  EXPECT_TRUE(two.lifted);
  EXPECT_FALSE(two.delivered);
  EXPECT_NEAR(two.nest_gap_initial_m, std::hypot(4.0, 0.5) - 1.0, 1e-9);
  EXPECT_NEAR(two.nest_gap_final_m, nestGap_m(world.scenario(), world.load(1).position_m), 1e-12);
  EXPECT_GT(two.progress, 0.1);
  EXPECT_LT(two.progress, 0.5);
  EXPECT_DOUBLE_EQ(two.progress, 1.0 - two.nest_gap_final_m / two.nest_gap_initial_m);
  EXPECT_DOUBLE_EQ(two.task, 0.25 + 0.25 * two.progress);

  const LoadResult& three = e.loads[2];
  EXPECT_FALSE(three.lifted);
  EXPECT_NEAR(three.f3, 0.5, 1e-9);  // one of its two points covered all the time
  EXPECT_DOUBLE_EQ(three.task, 0.25 * three.f3);

  EXPECT_DOUBLE_EQ(e.task, (one.task + two.task + three.task) / 3.0);
  EXPECT_EQ(e.delivered, 1);
  EXPECT_EQ(e.lifted, 2);
}

}  // namespace
}  // namespace swarmbt::sim
