// Flooded group agreement (issue 15, docs/simulator.md "Flooded agreement"): the protocol on
// hand-made hearing graphs, then in the world with big loads, and its safety invariants over
// whole runs of the reference controller.
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "sim/evaluation.h"
#include "sim/flooded_agreement.h"
#include "sim/load_geometry.h"
#include "sim/scenario.h"
#include "sim/trace.h"
#include "sim/world.h"
#include "tests/sim/controllers.h"
#include "tests/sim/sim_test_util.h"

namespace swarmbt::sim {
namespace {

using testing::scriptedStep;
using testing::Vote;
using Porter = FloodedAgreement::Porter;
using Decision = FloodedAgreement::Decision;
using Pairs = std::function<bool(std::size_t, std::size_t)>;

// The hearing lists of n robots where i hears j iff pairs(i, j).
struct Hearing {
  Hearing(std::size_t n, const Pairs& pairs) : lists(n) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (i != j && pairs(i, j)) lists[i].push_back(static_cast<std::uint32_t>(j));
  }
  FloodedAgreement::Hearing operator()() const {
    return [this](std::size_t i) { return std::span<const std::uint32_t>(lists[i]); };
  }
  std::vector<std::vector<std::uint32_t>> lists;
};

TEST(FloodedAgreement, LagAndMessageSizeOfEveryPorterCount) {
  const int lags[] = {0, 1, 2, 3, 4, 5, 6};
  for (int m = 2; m <= 8; ++m) {
    EXPECT_EQ(FloodedAgreement::lag(m), lags[m - 2]) << m;
    EXPECT_EQ(FloodedAgreement::messageEntries(m), (m - 1) * m) << m;
  }
}

// m porters, robot q under point q, each voting pvote = q + 1 and vvote = (q, 1) in every round.
std::vector<Porter> porters(int m, int load = 1) {
  std::vector<Porter> out;
  for (int q = 0; q < m; ++q) out.push_back({load, m, q, q + 1.0, {static_cast<double>(q), 1.0}});
  return out;
}

// The first round whose step gives a complete decision to robot i (−1: none within `rounds`).
std::vector<long> firstComplete(int m, const Pairs& pairs, long rounds) {
  const Hearing hearing(static_cast<std::size_t>(m), pairs);
  const auto hears = hearing();
  FloodedAgreement agreement(static_cast<std::size_t>(m));
  const std::vector<Porter> in = porters(m);
  std::vector<Decision> out(static_cast<std::size_t>(m));
  std::vector<long> first(static_cast<std::size_t>(m), -1);
  for (long t = 0; t < rounds; ++t) {
    agreement.step(t, in, hears, out);
    for (std::size_t i = 0; i < out.size(); ++i)
      if (out[i].complete && first[i] < 0) first[i] = t;
  }
  return first;
}

TEST(FloodedAgreement, AChainOfHearingAgreesAfterExactlyMMinusTwoSteps) {
  // Porters 0 - 1 - 2 - ... - (m−1): each hears only its chain neighbours, the worst connected
  // hearing graph (m − 1 hops end to end).
  const Pairs chain = [](std::size_t i, std::size_t j) { return i + 1 == j || j + 1 == i; };
  for (int m = 5; m <= 8; ++m) {
    const std::vector<long> first = firstComplete(m, chain, 20);
    for (int i = 0; i < m; ++i) EXPECT_EQ(first[static_cast<std::size_t>(i)], m - 2) << "m " << m << " robot " << i;
  }
}

TEST(FloodedAgreement, EveryPorterSumsTheSameRoundInPointOrder) {
  const Hearing hearing(6, [](std::size_t i, std::size_t j) { return i + 1 == j || j + 1 == i; });
  const auto chain = hearing();
  const int m = 6;
  FloodedAgreement agreement(m);
  std::vector<Decision> out(m);
  std::vector<Porter> in = porters(m);
  for (long t = 0; t <= 10; ++t) {
    // Round t's votes: pvote = 10 t + q, so the decided round can be read off the sum.
    for (int q = 0; q < m; ++q) in[static_cast<std::size_t>(q)].pvote = 10.0 * static_cast<double>(t) + q;
    agreement.step(t, in, chain, out);
    if (t < m - 2) continue;
    const long decided = t - (m - 2);
    const double want = 6 * 10.0 * static_cast<double>(decided) + 15.0;  // Σ_q (10 ρ + q)
    for (int i = 0; i < m; ++i) {
      ASSERT_TRUE(out[static_cast<std::size_t>(i)].complete);
      EXPECT_EQ(out[static_cast<std::size_t>(i)].pgoal, want) << "round " << t << " robot " << i;
      EXPECT_EQ(out[static_cast<std::size_t>(i)].vgoal, (bt::Vec2{15.0, 6.0}));
    }
  }
}

TEST(FloodedAgreement, ADisconnectedOrIncompleteGroupNeverDecides) {
  const int m = 5;
  // Two parts, {0, 1} and {2, 3, 4}: nobody ever holds all five points.
  const Pairs split = [](std::size_t i, std::size_t j) { return (i < 2) == (j < 2); };
  for (long first : firstComplete(m, split, 20)) EXPECT_EQ(first, -1);
  // Everyone hears everyone, but point 3 is empty.
  FloodedAgreement agreement(m);
  std::vector<Porter> in = porters(m);
  in[3].point = -1;
  std::vector<Decision> out(m);
  const Hearing everyone(m, [](std::size_t, std::size_t) { return true; });
  const auto all = everyone();
  for (long t = 0; t < 20; ++t) {
    agreement.step(t, in, all, out);
    for (const Decision& d : out) EXPECT_FALSE(d.complete) << t;
  }
}

TEST(FloodedAgreement, VotesOfAnotherLoadAreNeitherMergedNorRelayed) {
  // Robot 2 belongs to load 2 and sits between the porters of load 1: it relays nothing.
  FloodedAgreement agreement(3);
  std::vector<Porter> in = {{1, 2, 0, 1.0, {}}, {1, 2, 1, 1.0, {}}, {2, 2, 0, 1.0, {}}};
  const Hearing hearing(3, [](std::size_t i, std::size_t j) { return i == 2 || j == 2; });
  const auto throughTwo = hearing();
  std::vector<Decision> out(3);
  for (long t = 0; t < 10; ++t) {
    agreement.step(t, in, throughTwo, out);
    for (const Decision& d : out) EXPECT_FALSE(d.complete) << t;
  }
}

// ---- in the world ----------------------------------------------------------------------

Scenario bigLoadAtOrigin(int porters) {
  Scenario s = testing::arenaWith({{porters, 0.0, 0.0, 0.0}});
  s.arena_width_m = s.arena_height_m = 7.0;
  s.nest_markers = defaultNestMarkers(7.0, 7.0);
  return s;
}

std::vector<RobotPlacement> onThePoints(int porters) {
  std::vector<RobotPlacement> out;
  for (const bt::Vec2& p : loadGeometry(porters).lifting_points) out.push_back({p.x, p.y, 0.3 * out.size()});
  return out;
}

TEST(FloodedAgreementInTheWorld, BigGroupsFormAfterExactlyMMinusTwoSteps) {
  for (int m = 5; m <= 8; ++m) {
    World world(bigLoadAtOrigin(m), onThePoints(m));
    // The far porters do not hear each other: agreement has to travel through the group.
    const double diagonal = 2.0 * loadGeometry(m).lifting_points[0].length();
    EXPECT_GT(diagonal * std::cos(m % 2 ? 3.14159265358979 / (2 * m) : 0.0), kCommsRange_m) << m;
    for (int step = 0; step <= m - 2; ++step) {
      scriptedStep(world, {});
      for (int i = 0; i < m; ++i) {
        EXPECT_EQ(world.robot(static_cast<std::size_t>(i)).load_seen, 1);
        EXPECT_EQ(world.robot(static_cast<std::size_t>(i)).group, step == m - 2 ? 1 : 0)
            << "m " << m << " step " << step << " robot " << i;
      }
    }
  }
}

TEST(FloodedAgreementInTheWorld, AllPortersLiftInTheSameStepAndCarryAsOne) {
  const int m = 8;
  World world(bigLoadAtOrigin(m), onThePoints(m));
  const std::vector<Vote> lift(m, Vote{127.0, {}});
  for (int step = 0; step < m - 2; ++step) {
    scriptedStep(world, lift);
    EXPECT_EQ(world.load(0).status, LoadStatus::Resting) << step;
  }
  scriptedStep(world, lift);  // round 0 is decided now: every porter lifts
  ASSERT_EQ(world.load(0).status, LoadStatus::Carried);
  EXPECT_EQ(world.load(0).porters.size(), 8u);
  // Only porter 5 votes east; after the lag every porter moves east with the same goal.
  std::vector<Vote> east(m, Vote{});
  east[5].velocity = {1.0, 0.0};
  for (int step = 0; step < 20; ++step) {
    scriptedStep(world, east);
    for (int i = 1; i < m; ++i) {
      EXPECT_EQ(world.robot(static_cast<std::size_t>(i)).pgoal, world.robot(0).pgoal);
      EXPECT_EQ(world.robot(static_cast<std::size_t>(i)).vgoal, world.robot(0).vgoal);
    }
    const bt::Vec2 want = step < m - 2 ? bt::Vec2{} : bt::Vec2{1.0, 0.0};
    EXPECT_NEAR(world.robot(0).vgoal.x, want.x, 1e-12) << step;
    EXPECT_NEAR(world.robot(0).vgoal.y, want.y, 1e-12) << step;
  }
  EXPECT_GT(world.load(0).position_m.x, 0.2);
  // Porter 2 alone votes to lower: the whole group lowers m − 2 steps later, together.
  std::vector<Vote> lower(m, Vote{});
  lower[2].pvote = -128.0;
  for (int step = 0; step < m - 2; ++step) {
    scriptedStep(world, lower);
    EXPECT_EQ(world.load(0).status, LoadStatus::Carried) << step;
  }
  scriptedStep(world, lower);
  EXPECT_EQ(world.load(0).status, LoadStatus::Resting);
  for (int i = 0; i < m; ++i) EXPECT_FALSE(world.robot(static_cast<std::size_t>(i)).platform_up);
}

TEST(FloodedAgreementInTheWorld, APorterLeavingMidAgreementStopsTheLift) {
  for (int m = 5; m <= 8; ++m) {
    // Everyone but porter 1 votes to lift from round 0 on; porter 1, under its marker but 4 cm
    // off its point, drives away outwards: it has left before round 0 is decided.
    std::vector<RobotPlacement> at = onThePoints(m);
    const bt::Vec2 p1 = loadGeometry(m).lifting_points[1];
    const bt::Vec2 out = (1.0 / p1.length()) * p1;
    at[1].x_m += 0.04 * out.x;
    at[1].y_m += 0.04 * out.y;
    World world(bigLoadAtOrigin(m), at);
    std::vector<Vote> votes(m, Vote{127.0, {}});
    votes[1] = {0.0, out};
    for (int step = 0; step < 40; ++step) {
      scriptedStep(world, votes);
      if (step == 0) {
        EXPECT_EQ(world.robot(1).load_seen, 1) << m;  // it took part in round 0
      }
      if (step == m - 2) {  // round 0 is decided: complete (porter 1 was there), but it has gone
        EXPECT_EQ(world.robot(1).load_seen, 0) << m;
        EXPECT_EQ(world.robot(0).group, 1) << m;
      }
      EXPECT_EQ(world.load(0).status, LoadStatus::Resting) << "m " << m << " step " << step;
    }
    for (int i = 0; i < m; ++i) {
      EXPECT_FALSE(world.robot(static_cast<std::size_t>(i)).platform_up);
      EXPECT_EQ(world.robot(static_cast<std::size_t>(i)).group, 0) << "m " << m << " robot " << i;
    }
  }
}

// Checks after every control step of a whole run: a carried load has exactly its m porters,
// and every robot of one group (carrying or not) has the same p_goal and v_goal, bit for bit:
// the porters of a load never act on different rounds.
class AgreementInvariants final : public TraceSink {
 public:
  void begin(const World&, std::uint64_t) override {}
  void step(const World& world) override {
    ++steps;
    for (std::size_t k = 0; k < world.loadCount(); ++k) {
      const LoadState& l = world.load(k);
      if (l.status == LoadStatus::Carried && l.porters.size() != static_cast<std::size_t>(l.geometry.porters))
        ++broken;
      const RobotState* first = nullptr;
      for (std::size_t i = 0; i < world.robotCount(); ++i) {
        const RobotState& r = world.robot(i);
        if (r.group != l.id) continue;
        if (!first) first = &r;
        if (r.pgoal != first->pgoal || r.vgoal != first->vgoal) ++torn;
      }
      if (l.status == LoadStatus::Carried) ++carriedSteps;
    }
  }
  void end(const Evaluation&) override {}
  long steps = 0, carriedSteps = 0, broken = 0, torn = 0;
};

TEST(FloodedAgreementInTheWorld, TheReferenceControllerNeverTearsABigLoad) {
  bt::Diagnostics d;
  const auto scenario = readScenarioFile(std::string(SWARMBT_SOURCE_DIR) + "/examples/scenarios/big.xml", d);
  ASSERT_TRUE(scenario) << bt::formatAll(d);
  const auto controller = testing::TreeFactory::fromFile("examples/controllers/transport.xml");
  const auto explore = testing::TreeFactory::fromText(
      "<root main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><Exploration/></BehaviorTree></root>");
  ASSERT_TRUE(controller.ok() && explore.ok());
  for (std::uint64_t seed : {1u, 3u}) {
    AgreementInvariants check;
    const Evaluation e = evaluate(*scenario, explore.factory(), controller.factory(), seed, &check);
    EXPECT_EQ(e.delivered, 2) << seed;
    EXPECT_GT(check.carriedSteps, 100) << seed;
    EXPECT_EQ(check.broken, 0) << seed;
    EXPECT_EQ(check.torn, 0) << seed;
  }
}

TEST(FloodedAgreementInTheWorld, SgCountsThePointsKnownThroughTheFlood) {
  // Six porters on their points, each hearing only its two ring neighbours: at each sensing a
  // porter knows the points of one more hop (itself + 2, + 2, + 1), then the whole group.
  World world(bigLoadAtOrigin(6), onThePoints(6));
  const double want[] = {1.0 / 6, 3.0 / 6, 5.0 / 6, 1.0, 1.0};
  for (double share : want) {
    world.sense();
    for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(world.percept(i).group_share, share) << i;
    testing::setVotes(world, {});
    world.communicate();
    world.act();
    world.physics();
  }
  // A bystander sees no marker: 0.
  World alone(bigLoadAtOrigin(6), {{2.5, 2.5, 0.0}});
  alone.sense();
  EXPECT_EQ(alone.percept(0).group_share, 0.0);
}

TEST(Groups, SgOfADirectLoadCountsTheRobotsReportingIt) {
  // A 3-porter load (SPEC §8's direct rule): two of three points taken, then all three.
  Scenario s = testing::arenaWith({{3, 0.0, 0.0, 0.0}});
  const auto points = loadGeometry(3).lifting_points;
  World two(s, {{points[0].x, points[0].y, 0.0}, {points[1].x, points[1].y, 0.0}});
  scriptedStep(two, {});
  two.sense();
  EXPECT_EQ(two.percept(0).group_share, 2.0 / 3);
  World three(s, {{points[0].x, points[0].y, 0.0}, {points[1].x, points[1].y, 0.0}, {points[2].x, points[2].y, 0.0}});
  three.sense();
  EXPECT_EQ(three.percept(0).group_share, 1.0 / 3);  // no messages yet
  testing::setVotes(three, {{127.0, {}}, {127.0, {}}, {127.0, {}}});
  three.communicate();
  three.act();
  three.physics();
  ASSERT_EQ(three.load(0).status, LoadStatus::Carried);
  three.sense();
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(three.percept(i).group_share, 1.0);  // carrying
}

// Every robot's exact state after every step, to compare two runs bit for bit.
class StateRecorder final : public TraceSink {
 public:
  void begin(const World&, std::uint64_t) override {}
  void step(const World& world) override {
    for (std::size_t i = 0; i < world.robotCount(); ++i) {
      const RobotState& r = world.robot(i);
      values.insert(values.end(), {r.position_m.x, r.position_m.y, r.velocity_mps.x, r.velocity_mps.y, r.pgoal,
                                   r.vgoal.x, r.vgoal.y, static_cast<double>(r.group), r.platform_up ? 1.0 : 0.0});
    }
  }
  void end(const Evaluation&) override {}
  std::vector<double> values;
};

TEST(FloodedAgreementInTheWorld, FloodingTwoPorterLoadsChangesNothing) {
  // L(2) = 0 and a sum of two votes does not depend on their order: flooding="all" on the
  // thesis scenario is SPEC §8's direct rule, bit for bit.
  const auto controller = testing::TreeFactory::fromFile("examples/controllers/transport.xml");
  const auto explore = testing::TreeFactory::fromText(
      "<root main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><Exploration/></BehaviorTree></root>");
  ASSERT_TRUE(controller.ok() && explore.ok());
  Scenario flooded = thesisScenario();
  flooded.flood_all_loads = true;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    StateRecorder direct, flooding;
    const Evaluation a = evaluate(thesisScenario(), explore.factory(), controller.factory(), seed, &direct);
    const Evaluation b = evaluate(flooded, explore.factory(), controller.factory(), seed, &flooding);
    EXPECT_GE(a.lifted, 2) << seed;  // the groups do form and carry
    EXPECT_EQ(a.fitness, b.fitness) << seed;
    EXPECT_EQ(a.delivered, b.delivered) << seed;
    ASSERT_EQ(direct.values.size(), flooding.values.size()) << seed;
    EXPECT_TRUE(direct.values == flooding.values) << seed;
  }
}

}  // namespace
}  // namespace swarmbt::sim
