// The spatial index (sim/spatial_grid.h, issue 14): the grid files every item where a query
// finds it, neighbour lists are exactly the robots within range in ascending order, the grid
// placement draws the same robots as testing every robot placed before, and Box2D's
// profiling clock is off.
#include <gtest/gtest.h>

#include <box2d/b2_timer.h>
#include <unistd.h>

#include <algorithm>
#include <numbers>

#include "bt/random.h"
#include "sim/box2d_timer.h"
#include "sim/constants.h"
#include "sim/placement.h"
#include "sim/scenario.h"
#include "sim/spatial_grid.h"
#include "sim/world.h"
#include "tests/sim/sim_test_util.h"

namespace swarmbt::sim {
namespace {

std::vector<std::uint32_t> bruteNeighbours(const std::vector<bt::Vec2>& p, std::size_t i, double range) {
  std::vector<std::uint32_t> out;
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (j == i) continue;
    const bt::Vec2 d = j > i ? p[j] - p[i] : p[i] - p[j];  // as the N x N loop of issue 14's predecessor
    if (d.x * d.x + d.y * d.y <= range * range) out.push_back(static_cast<std::uint32_t>(j));
  }
  return out;
}

TEST(SpatialGrid, CellsListTheirItemsInAscendingOrderAndClampOutsidePlaces) {
  SpatialGrid grid;
  grid.reset({-2.5, 2.5, -2.5, 2.5}, 1.0);
  EXPECT_EQ(grid.columns(), 5);
  EXPECT_EQ(grid.rows(), 5);
  const std::vector<bt::Vec2> points = {{0.1, 0.1}, {-2.4, -2.4}, {0.4, -0.3}, {7.0, -9.0}, {-0.2, 0.45}, {2.5, -2.5}};
  grid.buildPoints(points);
  const auto centre = grid.cellAt({0.0, 0.0});
  EXPECT_EQ(std::vector<std::uint32_t>(centre.begin(), centre.end()), (std::vector<std::uint32_t>{0, 2, 4}));
  const auto corner = grid.cellAt({2.4, -2.4});  // (7, -9) and (2.5, -2.5) belong to the south-east cell
  EXPECT_EQ(std::vector<std::uint32_t>(corner.begin(), corner.end()), (std::vector<std::uint32_t>{3, 5}));
  std::vector<std::uint32_t> near;
  grid.forEachNear({-2.0, -2.0}, 0.2, [&](std::uint32_t k) { near.push_back(k); });
  EXPECT_EQ(near, (std::vector<std::uint32_t>{1}));

  // A box is filed in every cell it touches.
  grid.buildBoxes(std::vector<SpatialGrid::Box>{{-0.5, -0.5, 1.2, 0.3}, {-30, -30, -29, -29}});
  for (const bt::Vec2 p : {bt::Vec2{-0.4, -0.4}, bt::Vec2{1.1, 0.2}, bt::Vec2{0.2, 0.25}}) {
    const auto cell = grid.cellAt(p);
    ASSERT_EQ(cell.size(), 1u) << p.x << ", " << p.y;
    EXPECT_EQ(cell[0], 0u);
  }
  EXPECT_TRUE(grid.cellAt({0.2, 1.5}).empty());
  EXPECT_EQ(grid.cellAt({-2.4, -2.4}).size(), 1u);  // the far box, clamped into the corner cell
}

TEST(NeighbourLists, AreTheRobotsWithinRangeInAscendingOrder) {
  bt::Rng rng(5);
  std::vector<bt::Vec2> p;
  for (int i = 0; i < 600; ++i) p.push_back({rng.uniform(-6, 6), rng.uniform(-6, 6)});
  p.push_back({0.25, 0.5});
  p.push_back({1.25, 0.5});  // exactly 1 m from the one before: a neighbour (<=)
  p.push_back({0.5, 1.75});
  SpatialGrid grid;
  grid.reset({-6, 6, -6, 6}, 1.0);
  grid.buildPoints(p);
  NeighbourLists lists;
  lists.build(p, 1.0, grid);
  ASSERT_EQ(lists.size(), p.size());
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto got = lists.of(i);
    EXPECT_EQ(std::vector<std::uint32_t>(got.begin(), got.end()), bruteNeighbours(p, i, 1.0)) << "robot " << i;
    pairs += got.size();
  }
  EXPECT_GT(pairs, 3000u);  // a real test: about 13 neighbours each
  const auto a = lists.of(600);
  EXPECT_NE(std::find(a.begin(), a.end(), 601u), a.end());
}

TEST(NeighbourLists, OfAThousandRobotWorldMatchTheirPositions) {
  bt::Diagnostics d;
  const auto scenario = readScenarioFile(std::string(SWARMBT_SOURCE_DIR) + "/examples/scenarios/swarm1024.xml", d);
  ASSERT_TRUE(scenario) << bt::formatAll(d);
  World world(*scenario, 4);
  ASSERT_EQ(world.robotCount(), 1024u);
  std::vector<testing::Vote> votes;
  for (std::size_t i = 0; i < world.robotCount(); ++i)
    votes.push_back({0.0, bt::Vec2::polar(1.0, 0.37 * static_cast<double>(i))});
  for (int k = 0; k < 20; ++k) testing::scriptedStep(world, votes);
  world.sense();
  std::vector<bt::Vec2> p;
  for (std::size_t i = 0; i < world.robotCount(); ++i) p.push_back(world.robot(i).position_m);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < world.robotCount(); ++i) {
    const auto got = world.neighbours(i);
    const auto want = bruteNeighbours(p, i, kCameraRange_m);
    ASSERT_EQ(std::vector<std::uint32_t>(got.begin(), got.end()), want) << "robot " << i;
    EXPECT_EQ(world.percept(i).neighbours, static_cast<int>(want.size()));
    pairs += want.size();
  }
  EXPECT_GT(pairs, 4000u);
  // The messages heard are the neighbours of the step before.
  world.communicate();
  for (std::size_t i = 0; i < world.robotCount(); i += 97) {
    const auto heard = world.heardFrom(i), near = world.neighbours(i);
    EXPECT_TRUE(std::equal(heard.begin(), heard.end(), near.begin(), near.end()));
  }
}

// The placement before the grid: every draw tested against every robot placed before.
std::vector<RobotPlacement> allPairsPlacement(const Scenario& s, std::uint64_t seed) {
  bt::Rng rng(bt::Rng::derive(seed, kPlacementStream));
  const double minDistance = 2.0 * kRobotRadius_m + 0.02;
  const Region& r = s.start;
  std::vector<RobotPlacement> out;
  auto isFree = [&](double x, double y) {
    for (const RobotPlacement& p : out)
      if ((p.x_m - x) * (p.x_m - x) + (p.y_m - y) * (p.y_m - y) < minDistance * minDistance) return false;
    return true;
  };
  for (int i = 0; i < s.robots; ++i) {
    RobotPlacement p;
    bool placed = false;
    for (int attempt = 0; attempt < 10000 && !placed; ++attempt) {
      p.x_m = rng.uniform(r.xmin_m, r.xmax_m);
      p.y_m = rng.uniform(r.ymin_m, r.ymax_m);
      placed = isFree(p.x_m, p.y_m);
    }
    for (double y = r.ymin_m; !placed && y <= r.ymax_m; y += minDistance / 2)
      for (double x = r.xmin_m; !placed && x <= r.xmax_m; x += minDistance / 2)
        if (isFree(x, y)) {
          p.x_m = x;
          p.y_m = y;
          placed = true;
        }
    p.theta_rad = rng.uniform(-std::numbers::pi, std::numbers::pi);
    out.push_back(p);
  }
  return out;
}

TEST(Placement, DrawsTheSameRobotsAsTestingEveryRobotPlacedBefore) {
  Scenario crowded = thesisScenario();
  crowded.robots = 16;  // 10.7 robots per m², beyond random packing: the scan fallback is reached
  crowded.start = {0.5, 2.0, -0.5, 0.5};
  Scenario big = thesisScenario();
  big.robots = 1024;
  big.arena_width_m = big.arena_height_m = 40;
  big.start = {4, 17.6, -17.6, 17.6};
  for (const Scenario* s : {&crowded, &big})
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      if (s == &big && seed > 1) continue;  // the all-pairs reference is slow
      const auto want = allPairsPlacement(*s, seed), got = randomPlacement(*s, seed);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        ASSERT_EQ(got[i].x_m, want[i].x_m) << "robot " << i << " seed " << seed;
        ASSERT_EQ(got[i].y_m, want[i].y_m) << "robot " << i;
        ASSERT_EQ(got[i].theta_rad, want[i].theta_rad) << "robot " << i;
      }
    }
}

TEST(Box2dClock, IsOffSoStepsReadNoClock) {
  EXPECT_TRUE(box2dClockOff());
  b2Timer timer;
  ::usleep(3000);
  EXPECT_EQ(timer.GetMilliseconds(), 0.0f) << "the program's b2Timer did not replace libbox2d's";
}

}  // namespace
}  // namespace swarmbt::sim
