// Noise and faults (issue 11, docs/noise.md): scenario settings and their errors, the message
// channel, the negotiation that stays safe when messages are lost or late, failing robots, and
// the safety invariants over 1,000 noisy runs of random and shipped controllers.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "bt/random.h"
#include "gp/config.h"
#include "gp/initialisation.h"
#include "sim/evaluation.h"
#include "sim/message_channel.h"
#include "sim/noise_model.h"
#include "sim/scenario.h"
#include "sim/trace.h"
#include "sim/world.h"
#include "tests/gp/gp_fixture.h"
#include "tests/sim/controllers.h"
#include "tests/sim/sim_test_util.h"

namespace swarmbt::sim {
namespace {

using testing::scriptedStep;
using testing::TreeFactory;
using testing::Vote;

const char* kExplore = "<root main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><Exploration/></BehaviorTree></root>";

std::string withElements(const std::string& elements) {
  return "<Scenario name=\"t\">\n" + elements +
         "\n  <Load porters=\"2\" x=\"-1.5\" y=\"-1.5\"/>\n  <Load porters=\"2\" x=\"-1.5\" y=\"0\"/>\n"
         "  <Load porters=\"2\" x=\"-1.5\" y=\"1.5\"/>\n</Scenario>\n";
}

Scenario scenarioOf(const std::string& elements) {
  bt::Diagnostics d;
  const auto s = readScenarioText(withElements(elements), "noise.xml", d);
  EXPECT_TRUE(s) << bt::formatAll(d);
  return s ? *s : thesisScenario();
}

std::string errorsOf(const std::string& elements) {
  bt::Diagnostics d;
  EXPECT_FALSE(readScenarioText(withElements(elements), "noise.xml", d));
  return bt::formatAll(d);
}

std::vector<std::string> runsAsJson(const Scenario& s, const std::string& tree, std::vector<std::uint64_t> seeds,
                                    unsigned threads = 1) {
  const auto controller = TreeFactory::fromFile(tree);
  const auto explore = TreeFactory::fromText(kExplore);
  EXPECT_TRUE(controller.ok() && explore.ok()) << controller.problems();
  std::vector<std::string> out;
  for (const Evaluation& e : evaluateMany(s, explore.factory(), controller.factory(), seeds, threads)) out.push_back(toJson(e));
  return out;
}

TEST(NoiseSettings, AllOffIsTheNoiseFreeWorldBitForBit) {
  const Scenario zeros = scenarioOf(
      "  <Noise proximity=\"0\" range=\"0\" bearing=\"0\" miss=\"0\" force=\"0\" speed=\"0\" loss=\"0\" delay=\"0\"/>\n"
      "  <Failures robots=\"0\"/>\n  <Task continuous=\"false\"/>");
  EXPECT_FALSE(zeros.noise.any());
  EXPECT_FALSE(zeros.failures.any());
  Scenario plain = thesisScenario();
  plain.name = "t";
  EXPECT_EQ(runsAsJson(zeros, "examples/controllers/transport.xml", {1, 2, 3}),
            runsAsJson(plain, "examples/controllers/transport.xml", {1, 2, 3}));
}

TEST(NoiseSettings, EveryAxisChangesTheRun) {
  const std::vector<std::string> clean = runsAsJson(thesisScenario(), "examples/controllers/transport.xml", {1});
  for (const NoiseAxis& axis : noiseAxes()) {
    Scenario s = thesisScenario();
    setNoiseLevel(s, axis, std::string(axis.name) == "failures" ? 4.0 : 0.2);
    EXPECT_NE(runsAsJson(s, "examples/controllers/transport.xml", {1}), clean) << axis.name;
    EXPECT_EQ(noiseLevel(s, axis), std::string(axis.name) == "failures" ? 4.0 : 0.2) << axis.name;
  }
}

TEST(NoiseSettings, BadSettingsNameTheFileLineAndElement) {
  EXPECT_EQ(errorsOf("  <Noise loss=\"1.5\" range=\"-0.1\" bearing=\"4\" wind=\"2\"/>"),
            "noise.xml:2: /Scenario/Noise: unknown attribute wind (expected proximity, range, bearing, miss, force, "
            "speed, loss, delay)\n"
            "noise.xml:2: /Scenario/Noise: range must be a standard deviation in 0..1 m, got -0.1\n"
            "noise.xml:2: /Scenario/Noise: bearing must be a standard deviation in 0..3.141592653589793 rad, got 4\n"
            "noise.xml:2: /Scenario/Noise: loss must be a probability in 0..1, got 1.5\n");
  EXPECT_EQ(errorsOf("  <Noise miss=\"often\"/>"), "noise.xml:2: /Scenario/Noise: miss must be a number, got \"often\"\n");
  EXPECT_EQ(errorsOf("  <Failures robots=\"17\"/>"),
            "noise.xml:2: /Scenario/Failures: robots must be at most the robot count (16), got 17\n");
  EXPECT_EQ(errorsOf("  <Failures robots=\"-1\"/>"),
            "noise.xml:2: /Scenario/Failures: robots must be a whole number of robots in 0..10000, got \"-1\"\n");
  EXPECT_EQ(errorsOf("  <Failures robots=\"2\" from=\"50\" to=\"20\"/>"),
            "noise.xml:2: /Scenario/Failures: to must be later than from (50 s), got 20\n");
  EXPECT_EQ(errorsOf("  <Failures robots=\"2\" to=\"500\"/>"),
            "noise.xml:2: /Scenario/Failures: to must be within the controller phase (0..120 s), got 500\n");
  EXPECT_EQ(errorsOf("  <Failures from=\"5\"/>"), "noise.xml:2: /Scenario/Failures: missing attribute robots\n");
  EXPECT_EQ(errorsOf("  <Task continuous=\"yes\"/>"),
            "noise.xml:2: /Scenario/Task: continuous must be \"true\" or \"false\", got \"yes\"\n");
  EXPECT_EQ(errorsOf("  <Noise loss=\"0.1\"/>\n  <Noise loss=\"0.2\"/>"),
            "noise.xml:3: /Scenario/Noise: <Noise> may appear only once\n");
}

TEST(NoiseSettings, AScenarioFileKeepsThemExactly) {
  const Scenario s = scenarioOf(
      "  <Noise proximity=\"0.05\" range=\"0.02\" bearing=\"0.1\" miss=\"0.05\" force=\"0.3\" speed=\"0.07\" "
      "loss=\"0.1\" delay=\"0.25\"/>\n  <Failures robots=\"2\" from=\"10\" to=\"100\"/>\n  <Task continuous=\"true\"/>");
  const std::string text = writeScenarioText(s);
  EXPECT_NE(text.find("  <Noise proximity=\"0.05\" range=\"0.02\" bearing=\"0.1\" miss=\"0.05\" force=\"0.3\" "
                      "speed=\"0.07\" loss=\"0.1\" delay=\"0.25\"/>\n  <Failures robots=\"2\" from=\"10\" to=\"100\"/>\n"
                      "  <Task continuous=\"true\"/>\n"),
            std::string::npos)
      << text;
  bt::Diagnostics d;
  const auto again = readScenarioText(text, "again.xml", d);
  ASSERT_TRUE(again) << bt::formatAll(d);
  EXPECT_EQ(writeScenarioText(*again), text);
  EXPECT_EQ(writeScenarioText(thesisScenario()).find("Noise"), std::string::npos);
}

// ---- the message channel ----------------------------------------------------------------

// Three robots that all hear each other.
NeighbourLists threeInRange() {
  const std::vector<bt::Vec2> at = {{0, 0}, {0.5, 0}, {0, 0.5}};
  SpatialGrid grid;
  grid.reset({-2, 2, -2, 2}, 1.0);
  grid.buildPoints(at);
  NeighbourLists near;
  near.build(at, 1.0, grid);
  return near;
}

std::vector<NoiseDraws> draws(std::size_t n) {
  std::vector<NoiseDraws> d;
  for (std::size_t i = 0; i < n; ++i) d.emplace_back(100 + i);
  return d;
}

TEST(MessageChannel, LossOfOneDeliversNothingAndSilentRobotsAreNeverHeard) {
  const NeighbourLists near = threeInRange();
  auto d = draws(3);
  MessageChannel channel;
  channel.reset(3);
  const std::vector<unsigned char> none(3, 0), second(3, 0);
  channel.receive(near, none, 1.0, 0.0, d);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(channel.inbox(i).empty());
  std::vector<unsigned char> silent = {0, 1, 0};
  channel.receive(near, silent, 0.0, 0.0, d);
  ASSERT_EQ(channel.inbox(0).size(), 1u);
  EXPECT_EQ(channel.inbox(0)[0].from, 2u);
  EXPECT_EQ(channel.inbox(1).size(), 2u);  // a silent robot still listens
  EXPECT_EQ(std::vector<std::uint32_t>(channel.senders(1).begin(), channel.senders(1).end()),
            (std::vector<std::uint32_t>{0, 2}));
}

TEST(MessageChannel, LateMessagesArriveOneStepLaterWithTheirOldContent) {
  const NeighbourLists near = threeInRange();
  auto d = draws(3);
  MessageChannel channel;
  channel.reset(3);
  const std::vector<unsigned char> none(3, 0);
  channel.receive(near, none, 0.0, 1.0, d);  // everything late: nothing arrives now
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(channel.inbox(i).empty());
  channel.send(std::vector<Message>{{1, 0, 2.0, {}}, {1, 0, 3.0, {}}, {0, 0, 4.0, {}}});
  channel.receive(near, none, 0.0, 0.0, d);  // this step's messages are fresh, and win
  channel.send(std::vector<Message>{{0, 0, 5.0, {}}, {0, 0, 6.0, {}}, {0, 0, 7.0, {}}});
  for (const auto& m : channel.inbox(0)) EXPECT_TRUE(m.fresh);
  EXPECT_EQ(channel.inbox(0)[0].message.pvote, 6.0);
  // Late again, then a step in which only the late ones arrive.
  channel.receive(near, none, 0.0, 1.0, d);
  channel.send(std::vector<Message>{{2, 1, 8.0, {}}, {2, 1, 9.0, {}}, {2, 1, 10.0, {}}});
  channel.receive(near, none, 1.0, 0.0, d);
  ASSERT_EQ(channel.inbox(2).size(), 2u);
  EXPECT_FALSE(channel.inbox(2)[0].fresh);
  EXPECT_EQ(channel.inbox(2)[0].from, 0u);
  EXPECT_EQ(channel.inbox(2)[0].message.pvote, 8.0);
  EXPECT_EQ(channel.inbox(2)[1].message.load, 2);
  EXPECT_TRUE(channel.freshFrom(2).empty());
}

TEST(MessageChannel, LossIsDrawnPerPairAtTheGivenRate) {
  // 3 robots x 2 senders x 20,000 steps at p = 0.1: the share received is 0.9 within 0.5 %.
  const NeighbourLists near = threeInRange();
  auto d = draws(3);
  MessageChannel channel;
  channel.reset(3);
  const std::vector<unsigned char> none(3, 0);
  long received = 0;
  for (int step = 0; step < 20000; ++step) {
    channel.receive(near, none, 0.1, 0.0, d);
    for (std::size_t i = 0; i < 3; ++i) received += static_cast<long>(channel.inbox(i).size());
  }
  EXPECT_NEAR(static_cast<double>(received) / (3 * 2 * 20000), 0.9, 0.005);
}

// ---- safe negotiation ------------------------------------------------------------------

std::vector<RobotPlacement> onThePoints(int porters) {
  std::vector<RobotPlacement> out;
  for (const bt::Vec2& p : loadGeometry(porters).lifting_points) out.push_back({p.x, p.y, 0.3 * out.size()});
  return out;
}

Scenario loadAtOrigin(int porters) {
  Scenario s = testing::arenaWith({{porters, 0.0, 0.0, 0.0}});
  return s;
}

TEST(SafeNegotiation, LateMessagesFormTheGroupButNeverMoveIt) {
  Scenario s = loadAtOrigin(2);
  s.noise.delay = 1.0;  // every message arrives a step late: never a vote of the same step
  World world(s, onThePoints(2));
  const std::vector<Vote> liftAndGo(2, Vote{127.0, {1.0, 0.0}});
  for (int step = 0; step < 30; ++step) {
    scriptedStep(world, liftAndGo);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(world.robot(i).group, step == 0 ? 0 : 1) << step;  // l of the late messages counts
      // Without a group a robot's goal is its own vote; in the group votes of a late message do
      // not count: it holds still.
      EXPECT_EQ(world.robot(i).pgoal, step == 0 ? 127.0 : 0.0) << step;
      EXPECT_EQ(world.robot(i).vgoal, bt::Vec2{}) << step;
    }
    EXPECT_EQ(world.load(0).status, LoadStatus::Resting) << step;
  }
}

TEST(SafeNegotiation, AllPortersThatActSumTheSameVotesInTheSameOrder) {
  // Votes whose sum depends on the order: (0.1 + 0.2) + 0.3 != 0.1 + (0.2 + 0.3).
  ASSERT_NE((0.1 + 0.2) + 0.3, 0.1 + (0.2 + 0.3));
  for (double loss : {1e-300, 0.3}) {
    Scenario s = loadAtOrigin(3);
    s.noise.loss = loss;
    World world(s, onThePoints(3));
    const std::vector<Vote> lift(3, Vote{1.0, {}});
    int lifted = -1;
    for (int step = 0; step < 50 && lifted < 0; ++step) {
      scriptedStep(world, lift);
      if (world.load(0).status == LoadStatus::Carried) lifted = step;
    }
    ASSERT_GE(lifted, 0) << loss;
    const std::vector<Vote> go = {{0, {0.1, 0.0}}, {0, {0.2, 0.0}}, {0, {0.3, 0.0}}};
    int moving = 0, holding = 0;
    for (int step = 0; step < 100; ++step) {
      scriptedStep(world, go);
      for (std::size_t i = 0; i < 3; ++i) {
        const RobotState& r = world.robot(i);
        if (r.vgoal == bt::Vec2{}) {
          ++holding;
          continue;
        }
        ++moving;
        EXPECT_EQ(r.vgoal.x, 0.1 + 0.2 + 0.3) << loss << " step " << step << " robot " << i;  // ascending robot order
        EXPECT_EQ(r.vgoal.y, 0.0);
      }
    }
    EXPECT_GT(moving, 0);
    if (loss < 1e-10) {
      EXPECT_EQ(holding, 0);  // every message arrives: the group always moves
    } else {
      EXPECT_GT(holding, 0);
    }
    EXPECT_EQ(world.load(0).porters.size(), 3u);
  }
}

// ---- failures --------------------------------------------------------------------------

// Records, for a run, every robot's failure step and checks what a failed robot does.
class FailureWatch final : public TraceSink {
 public:
  void begin(const World& world, std::uint64_t) override { platform.assign(world.robotCount(), 0); }
  void step(const World& world) override {
    for (std::size_t i = 0; i < world.robotCount(); ++i) {
      const RobotState& r = world.robot(i);
      if (world.failed(i)) {
        ++failedSteps;
        EXPECT_EQ(world.failureStep(i) <= world.steps() - 1, true);
        if (r.pvote != 0 || r.pgoal != 0 || r.target_mps != bt::Vec2{}) ++misbehaving;
        if (wasFailed.size() > i && wasFailed[i] && platform[i] != (r.platform_up ? 1 : 0)) ++misbehaving;
      }
      platform[i] = r.platform_up ? 1 : 0;
    }
    wasFailed.assign(world.robotCount(), 0);
    failedNow = 0;
    for (std::size_t i = 0; i < world.robotCount(); ++i) {
      wasFailed[i] = world.failed(i) ? 1 : 0;
      failedNow += wasFailed[i];
      if (world.failureStep(i) >= 0) steps.push_back(world.failureStep(i));
    }
  }
  void end(const Evaluation&) override {}
  std::vector<unsigned char> platform, wasFailed;
  std::vector<long> steps;
  long failedSteps = 0, misbehaving = 0;
  int failedNow = 0;
};

TEST(Failures, TheGivenNumberOfRobotsStopForGoodWithinTheWindow) {
  Scenario s = scenarioOf("  <Failures robots=\"3\" from=\"5\" to=\"15\"/>");
  const auto controller = TreeFactory::fromFile("examples/controllers/transport.xml");
  const auto explore = TreeFactory::fromText(kExplore);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    FailureWatch watch;
    evaluate(s, explore.factory(), controller.factory(), seed, &watch);
    EXPECT_EQ(watch.failedNow, 3) << seed;
    EXPECT_EQ(watch.misbehaving, 0) << seed;
    EXPECT_GT(watch.failedSteps, 3 * 300) << seed;  // failed from 15 s at the latest until the end
    // Failure steps: the exploration's 100 steps, then 50 .. 149 of the controller phase.
    std::sort(watch.steps.begin(), watch.steps.end());
    ASSERT_FALSE(watch.steps.empty());
    EXPECT_GE(watch.steps.front(), 100 + 50);
    EXPECT_LE(watch.steps.back(), 100 + 149);
  }
  // The same seed fails the same robots at the same steps.
  World a(s, 5), b(s, 5);
  a.beginScoring();
  b.beginScoring();
  int failing = 0;
  for (std::size_t i = 0; i < a.robotCount(); ++i) {
    EXPECT_EQ(a.failureStep(i), b.failureStep(i));
    failing += a.failureStep(i) >= 0;
  }
  EXPECT_EQ(failing, 3);
}

TEST(Failures, AFailedPorterKeepsItsShareAndTheOtherHoldsStill) {
  Scenario s = loadAtOrigin(2);
  s.failures = {1, 0.5, 0.6};  // one robot fails at controller time 0.5 s
  World world(s, onThePoints(2));
  world.beginScoring();
  const std::size_t dead = world.failureStep(0) >= 0 ? 0 : 1, alive = 1 - dead;
  ASSERT_EQ(world.failureStep(dead), 5);
  const std::vector<Vote> lift(2, Vote{127.0, {}});
  for (int step = 0; step < 5 && world.load(0).status != LoadStatus::Carried; ++step) scriptedStep(world, lift);
  ASSERT_EQ(world.load(0).status, LoadStatus::Carried);
  for (int step = 0; step < 10 && !world.failed(dead); ++step) scriptedStep(world, {});
  ASSERT_TRUE(world.failed(dead));
  // Both vote to lower and go north: the failed one is silent, so the other never has the
  // group's votes and holds still; the load stays up where it is.
  const std::vector<Vote> lowerAndGo(2, Vote{-127.0, {0.0, 1.0}});
  const bt::Vec2 at = world.load(0).position_m;
  for (int step = 0; step < 50; ++step) {
    scriptedStep(world, lowerAndGo);
    EXPECT_EQ(world.load(0).status, LoadStatus::Carried);
    EXPECT_EQ(world.robot(alive).vgoal, bt::Vec2{});  // its partner's vote never arrives
    EXPECT_EQ(world.robot(alive).pgoal, 0.0);
    EXPECT_EQ(world.robot(dead).group, 1);
  }
  EXPECT_NEAR(world.load(0).position_m.x, at.x, 0.01);
  EXPECT_NEAR(world.load(0).position_m.y, at.y, 0.01);
}

TEST(Failures, TheTraceListsTheFailedRobotsOnlyWhenThereAreFailures) {
  const auto controller = TreeFactory::fromFile("examples/controllers/transport.xml");
  const auto explore = TreeFactory::fromText(kExplore);
  Scenario s = scenarioOf("  <Times explore=\"1\" control=\"3\"/>\n  <Failures robots=\"2\" from=\"1\" to=\"1.1\"/>");
  JsonLinesTrace failing, plain;
  evaluate(s, explore.factory(), controller.factory(), 4, &failing);
  s.failures = {};
  evaluate(s, explore.factory(), controller.factory(), 4, &plain);
  EXPECT_EQ(plain.text().find("\"failed\""), std::string::npos);
  // Steps 1..20 before the failures at controller step 10 (run step 20), then two robots.
  const std::string& t = failing.text();
  EXPECT_NE(t.find("\"failed\":[]"), std::string::npos);
  const std::string last = t.substr(t.rfind("{\"type\":\"step\""));
  const auto at = last.find("\"failed\":[");
  ASSERT_NE(at, std::string::npos);
  const std::string list = last.substr(at + 10, last.find(']', at) - at - 9);
  EXPECT_EQ(std::count(list.begin(), list.end(), ','), 1) << list;  // two indices
}

// ---- the invariants over 1,000 noisy runs ----------------------------------------------

// After every control step: a carried load has exactly its m porters, all with the platform
// up and carrying it; a robot whose platform moved in the step has g != 0; and the porters of a
// carried load never move with two different goals (each either has the group's goal or holds).
class SafetyInvariants final : public TraceSink {
 public:
  void begin(const World& world, std::uint64_t) override {
    up.assign(world.robotCount(), 0);
    for (std::size_t i = 0; i < world.robotCount(); ++i) up[i] = world.robot(i).platform_up;
  }
  void step(const World& world) override {
    for (std::size_t k = 0; k < world.loadCount(); ++k) {
      const LoadState& l = world.load(k);
      if (l.status != LoadStatus::Carried) continue;
      ++carriedSteps;
      if (l.porters.size() != static_cast<std::size_t>(l.geometry.porters)) ++tooFew;
      const RobotState* moving = nullptr;
      for (int p : l.porters) {
        const RobotState& r = world.robot(static_cast<std::size_t>(p));
        if (!r.platform_up || r.carrying != static_cast<int>(k) || r.group != l.id) ++tooFew;
        if (r.vgoal == bt::Vec2{} && r.pgoal == 0.0) continue;
        if (!moving) moving = &r;
        if (r.vgoal != moving->vgoal || r.pgoal != moving->pgoal) ++torn;
      }
    }
    for (std::size_t i = 0; i < world.robotCount(); ++i) {
      const bool now = world.robot(i).platform_up;
      if (now != static_cast<bool>(up[i])) {
        ++platformMoves;
        if (world.robot(i).group == 0) ++movedWithoutGroup;
      }
      up[i] = now;
    }
  }
  void end(const Evaluation&) override {}
  std::vector<unsigned char> up;
  long carriedSteps = 0, platformMoves = 0, tooFew = 0, movedWithoutGroup = 0, torn = 0;
};

// Random trees of the thesis and the deliver primitive sets, framed as the GP frames them.
std::vector<std::string> randomControllers(int count) {
  bt::Diagnostics d;
  const auto deliver = gp::readConfigFile(std::string(SWARMBT_SOURCE_DIR) + "/examples/gp/deliver.xml", d);
  EXPECT_TRUE(deliver) << bt::formatAll(d);
  const auto deliverSet = gp::PrimitiveSet::make(deliver->primitives, test_support::library(), d);
  EXPECT_TRUE(deliverSet) << bt::formatAll(d);
  bt::Rng rng(2026);
  std::vector<std::string> out;
  for (const gp::PrimitiveSet* set : {&test_support::thesisSet(), &*deliverSet})
    for (const gp::Genome& g : gp::rampedHalfAndHalf(*set, count / 2, 1, 4, rng))
      out.push_back("<root main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><ReactiveFallback><Avoidance/>" +
                    g.text(test_support::library()) + "</ReactiveFallback></BehaviorTree></root>");
  return out;
}

TEST(SafetyUnderNoise, ThousandRandomRunsNeverLiftShortHandedNorMovePlatformsOutsideAGroup) {
  // Every kind of noise and fault at once, loads of 2, 3 and 4 porters, and one flooded.
  const Scenario base = scenarioOf(
      "  <Times explore=\"5\" control=\"45\"/>\n"
      "  <Noise proximity=\"0.05\" range=\"0.05\" bearing=\"0.1\" miss=\"0.05\" force=\"0.1\" speed=\"0.05\" "
      "loss=\"0.2\" delay=\"0.1\"/>\n  <Failures robots=\"2\" from=\"0\" to=\"40\"/>");
  Scenario mixed = base;
  mixed.loads = {{3, -1.4, 1.1, 0.0}, {4, -1.4, -1.1, 0.0}, {2, 0.2, -1.5, 1.0}};
  mixed.flood_all_loads = false;
  Scenario flooded = mixed;
  flooded.flood_all_loads = true;

  std::vector<TreeFactory> trees;
  for (const char* file : {"examples/controllers/transport.xml", "examples/gp/seed.xml",
                           "bench/data/plateau/seed-5.xml", "bench/data/plateau/seed-8.xml"})
    trees.push_back(TreeFactory::fromFile(file));
  for (const std::string& text : randomControllers(16)) trees.push_back(TreeFactory::fromText(text));
  for (const TreeFactory& t : trees) ASSERT_TRUE(t.ok()) << t.problems();
  const auto explore = TreeFactory::fromText(kExplore);

  SafetyInvariants check;
  int runs = 0, delivered = 0;
  const Scenario* scenarios[] = {&base, &mixed, &flooded};
  for (int run = 0; run < 1000; ++run) {
    const Scenario& s = *scenarios[run % 3];
    const TreeFactory& tree = trees[static_cast<std::size_t>(run / 3) % trees.size()];
    const Evaluation e = evaluate(s, explore.factory(), tree.factory(), 7000 + static_cast<std::uint64_t>(run), &check);
    delivered += e.delivered;
    ++runs;
  }
  EXPECT_EQ(runs, 1000);
  EXPECT_GT(check.carriedSteps, 20000);  // the shipped controllers do carry
  EXPECT_GT(check.platformMoves, 500);
  EXPECT_GT(delivered, 20);
  EXPECT_EQ(check.tooFew, 0);
  EXPECT_EQ(check.movedWithoutGroup, 0);
  EXPECT_EQ(check.torn, 0);
}

TEST(SafetyUnderNoise, NoisyRunsDoNotDependOnTheThreadCount) {
  const Scenario s = scenarioOf(
      "  <Noise proximity=\"0.05\" range=\"0.05\" bearing=\"0.1\" miss=\"0.05\" force=\"0.1\" speed=\"0.05\" "
      "loss=\"0.1\" delay=\"0.1\"/>\n  <Failures robots=\"2\"/>");
  const std::vector<std::uint64_t> seeds = {1, 2, 3, 4, 5, 6};
  const auto one = runsAsJson(s, "examples/controllers/transport.xml", seeds, 1);
  EXPECT_EQ(runsAsJson(s, "examples/controllers/transport.xml", seeds, 2), one);
  EXPECT_EQ(runsAsJson(s, "examples/controllers/transport.xml", seeds, 1), one);
}

}  // namespace
}  // namespace swarmbt::sim
