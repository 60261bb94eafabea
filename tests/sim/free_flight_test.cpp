// Free flight (`<Physics free="direct"/>`, sim/free_flight.h, docs/simulator.md "Free
// robots"): a lone robot's step is Box2D's bit for bit; robots in flight are those that carry
// nothing and are clear of everything; the shipped scenarios give the same results with it as
// without; the scenario file reads and writes the element.
#include <gtest/gtest.h>

#include <box2d/box2d.h>

#include <cstring>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "sim/constants.h"
#include "sim/evaluation.h"
#include "sim/free_flight.h"
#include "sim/scenario.h"
#include "sim/world.h"
#include "tests/sim/controllers.h"
#include "tests/sim/sim_test_util.h"

namespace swarmbt::sim {
namespace {

using testing::scriptedStep;
using testing::TreeFactory;

const std::string kSource = SWARMBT_SOURCE_DIR;

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(FreeFlight, ALoneBodyStepsAsBox2DStepsItBitForBit) {
  b2World world(b2Vec2(0.0f, 0.0f));
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position = b2Vec2(0.3f, -1.7f);
  bd.fixedRotation = true;
  bd.allowSleep = false;
  b2Body* body = world.CreateBody(&bd);
  b2CircleShape disc;
  disc.m_radius = static_cast<float>(kRobotRadius_m);
  b2FixtureDef fd;
  fd.shape = &disc;
  fd.density = static_cast<float>(kRobotMass_kg / (std::numbers::pi * kRobotRadius_m * kRobotRadius_m));
  body->CreateFixture(&fd);

  FreeBody flight{body->GetPosition(), body->GetLinearVelocity()};
  const float h = static_cast<float>(kPhysicsStep_s);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> force(-9.0f, 9.0f);
  for (int step = 0; step < 600; ++step) {
    // Step 300 pushes hard enough for Box2D's cap of 2 m a step.
    const b2Vec2 f = step == 300 ? b2Vec2(4.0e6f, -1.0e6f) : b2Vec2(force(random), force(random));
    body->ApplyForceToCenter(f, true);
    world.Step(h, kVelocityIterations, kPositionIterations);
    stepFreeBody(flight, f, h, 1.0f / body->GetMass());
    ASSERT_TRUE(sameBits(flight.position.x, body->GetPosition().x)) << "step " << step;
    ASSERT_TRUE(sameBits(flight.position.y, body->GetPosition().y)) << "step " << step;
    ASSERT_TRUE(sameBits(flight.velocity.x, body->GetLinearVelocity().x)) << "step " << step;
    ASSERT_TRUE(sameBits(flight.velocity.y, body->GetLinearVelocity().y)) << "step " << step;
  }
  // The hard push alone would have moved it 2,000 m in one step: the cap held it to 2 m a step.
  EXPECT_GT(flight.position.x, 100.0f);
  EXPECT_LT(flight.position.x, 1000.0f);
}

Scenario direct(Scenario s) {
  s.direct_free_robots = true;
  return s;
}

// Two robots driven towards each other along y = 0: apart they fly, then they land and
// collide in Box2D, at every step exactly where Box2D alone puts them.
TEST(FreeFlight, RobotsFlyWhileClearAndLandBeforeTheyTouch) {
  const std::vector<RobotPlacement> robots = {{-1.2, 0.0, 0.0}, {1.2, 0.0, 0.0}, {0.0, 2.0, 0.0}};
  const Scenario s = testing::arenaWith({});
  World box2d(s, robots), flying(direct(s), robots);
  const std::vector<testing::Vote> votes = {{0.0, {1.0, 0.0}}, {0.0, {-1.0, 0.0}}, {0.0, {0.0, 0.0}}};
  bool flewApart = false, landedClose = false;
  for (int step = 0; step < 150; ++step) {
    scriptedStep(box2d, votes);
    scriptedStep(flying, votes);
    for (std::size_t i = 0; i < 3; ++i) {
      ASSERT_EQ(flying.robot(i).position_m, box2d.robot(i).position_m) << "robot " << i << " step " << step;
      ASSERT_EQ(flying.robot(i).velocity_mps, box2d.robot(i).velocity_mps) << "robot " << i << " step " << step;
    }
    const double gap = flying.robot(1).position_m.x - flying.robot(0).position_m.x;
    if (gap > 1.0) flewApart = flewApart || (flying.inFlight(0) && flying.inFlight(1));
    if (gap < 2 * kRobotRadius_m + 0.01) landedClose = landedClose || (!flying.inFlight(0) && !flying.inFlight(1));
    EXPECT_FALSE(box2d.inFlight(0));
  }
  EXPECT_TRUE(flewApart);
  EXPECT_TRUE(landedClose);  // they met (the collision is Box2D's)
  EXPECT_TRUE(flying.inFlight(2));
  EXPECT_GT(flying.freeFlightCounts().robot_steps, 150);
  EXPECT_EQ(flying.freeFlightCounts().overlaps, 0);
  EXPECT_EQ(box2d.freeFlightCounts().robot_steps, 0);
}

TEST(FreeFlight, PortersNeverFly) {
  // Two porters under a 2-porter load at the origin lift it and carry it east; a third robot
  // far away flies.
  World world(direct(testing::arenaWith({{2, 0.0, 0.0, 0.0}})), {{0.0, 0.325, 0.0}, {0.0, -0.325, 0.0}, {1.5, 1.5, 0.0}});
  world.beginScoring();
  scriptedStep(world, {{127.0, {}}, {127.0, {}}});
  ASSERT_EQ(world.load(0).status, LoadStatus::Carried);
  EXPECT_FALSE(world.inFlight(0));
  EXPECT_FALSE(world.inFlight(1));
  for (int step = 0; step < 20; ++step) {
    scriptedStep(world, {{0.0, {1.0, 0.0}}, {0.0, {1.0, 0.0}}});
    EXPECT_FALSE(world.inFlight(0));
    EXPECT_FALSE(world.inFlight(1));
    EXPECT_TRUE(world.inFlight(2));
  }
  EXPECT_GT(world.load(0).position_m.x, 0.2);
}

// The runs of `tree` on `scenario` for `seeds`, as JSON lines.
std::string runs(const Scenario& scenario, const TreeFactory& tree, std::vector<std::uint64_t> seeds) {
  const TreeFactory explore = TreeFactory::fromText(testing::kExplorationXml);
  std::string out;
  for (const Evaluation& e : evaluateMany(scenario, explore.factory(), tree.factory(), seeds, 2))
    out += toJson(e) + "\n";
  return out;
}

Scenario shipped(const std::string& name) {
  bt::Diagnostics d;
  const auto s = readScenarioFile(kSource + "/examples/scenarios/" + name + ".xml", d);
  EXPECT_TRUE(s.has_value()) << bt::formatAll(d);
  return s ? *s : Scenario{};
}

// Exact for the reference controller; robots that ram each other into piles of three or more
// bodies may be solved in another order (docs/simulator.md, "Free robots"), so no such claim
// is made for them.
TEST(FreeFlight, TheShippedScenariosGiveTheSameResultsWithItAsWithout) {
  const TreeFactory transport = TreeFactory::fromFile("examples/controllers/transport.xml");
  ASSERT_TRUE(transport.ok());
  for (const std::string name : {"thesis", "mixed", "one_load", "big", "noisy", "failures", "continuous"}) {
    Scenario s = shipped(name);
    s.direct_free_robots = false;
    EXPECT_EQ(runs(direct(s), transport, {1, 2, 3}), runs(s, transport, {1, 2, 3})) << name;
  }
}

TEST(FreeFlight, TheThousandRobotExampleFliesWithoutOverlaps) {
  Scenario s = shipped("swarm1024");
  ASSERT_TRUE(s.direct_free_robots);
  s.t_sim_s = 10.0;
  const TreeFactory transport = TreeFactory::fromFile("examples/controllers/transport.xml");
  Scenario viaBox2D = s;
  viaBox2D.direct_free_robots = false;
  EXPECT_EQ(runs(s, transport, {1}), runs(viaBox2D, transport, {1}));

  World world(s, 1);
  const TreeFactory explore = TreeFactory::fromText(testing::kExplorationXml);
  std::vector<std::unique_ptr<bt::Tree>> trees;
  std::vector<bt::Tree*> ptrs;
  for (std::size_t i = 0; i < world.robotCount(); ++i) {
    trees.push_back(explore.factory()(i, explorationSeed(1, i)));
    ptrs.push_back(trees.back().get());
  }
  for (int step = 0; step < 100; ++step) world.step(ptrs);
  // Most robot-steps are in flight: the swarm is spread out.
  EXPECT_GT(world.freeFlightCounts().robot_steps, 100 * 1024 / 2);
  EXPECT_EQ(world.freeFlightCounts().overlaps, 0);
}

TEST(FreeFlight, TheScenarioFileReadsAndWritesIt) {
  const std::string head = "<Scenario>\n  <Load porters=\"2\" x=\"-1\" y=\"0\"/>\n";
  bt::Diagnostics d;
  const auto s = readScenarioText(head + "  <Physics free=\"direct\"/>\n</Scenario>\n", "f.xml", d);
  ASSERT_TRUE(s.has_value()) << bt::formatAll(d);
  EXPECT_TRUE(s->direct_free_robots);
  EXPECT_NE(writeScenarioText(*s).find("  <Physics free=\"direct\"/>\n"), std::string::npos);
  const auto back = readScenarioText(writeScenarioText(*s), "g.xml", d);
  ASSERT_TRUE(back.has_value()) << bt::formatAll(d);
  EXPECT_TRUE(back->direct_free_robots);

  const auto plain = readScenarioText(head + "  <Physics free=\"box2d\"/>\n</Scenario>\n", "f.xml", d);
  ASSERT_TRUE(plain.has_value());
  EXPECT_FALSE(plain->direct_free_robots);
  EXPECT_EQ(writeScenarioText(*plain).find("Physics"), std::string::npos);

  bt::Diagnostics bad;
  EXPECT_FALSE(readScenarioText(head + "  <Physics free=\"fast\"/>\n</Scenario>\n", "f.xml", bad));
  EXPECT_FALSE(readScenarioText(head + "  <Physics/>\n</Scenario>\n", "f.xml", bad));
  EXPECT_FALSE(readScenarioText(head + "  <Physics free=\"direct\" solver=\"x\"/>\n</Scenario>\n", "f.xml", bad));
  EXPECT_EQ(bt::formatAll(bad),
            "f.xml:3: /Scenario/Physics: free must be \"box2d\" or \"direct\", got \"fast\"\n"
            "f.xml:3: /Scenario/Physics: missing attribute free\n"
            "f.xml:3: /Scenario/Physics: unknown attribute solver (expected free)\n");
}

}  // namespace
}  // namespace swarmbt::sim
