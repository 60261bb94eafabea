// What each behaviour of SPEC §6 does, built from XML as a user writes it (one element) and
// ticked on a robot blackboard: votes to 1e-6, statuses, and the probabilities of the
// conditions measured over many ticks (a fixed seed, so every run gives the same counts).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "bt/vec2.h"
#include "nodes/robot_blackboard.h"
#include "tests/xml/xml_test_util.h"

namespace swarmbt {
namespace {

using bt::Status;
using bt::Vec2;
using test_support::bareTree;
using test_support::buildGood;
using test_support::expectVec;
using namespace nodes;  // RobotEntry

constexpr double kPi = std::numbers::pi;

Vec2 polar(double r, double theta) { return Vec2::polar(r, theta); }

/// A behaviour built for one robot, with its blackboard at hand.
struct Robot {
  explicit Robot(const std::string& element, std::uint64_t seed = 1) : tree(buildGood(bareTree(element), seed)) {}
  std::unique_ptr<bt::Tree> tree;
  Vec2& vec(RobotEntry e) { return tree->blackboard().vector(e); }
  double& scalar(RobotEntry e) { return tree->blackboard().scalar(e); }
  Status tick() { return tree->tick(); }
  /// The share of SUCCESS over n ticks.
  double successRate(int n) {
    int s = 0;
    for (int i = 0; i < n; ++i) s += tick() == Status::Success;
    return static_cast<double>(s) / n;
  }
};

double logistic(double k, double l, double s1) { return 1.0 / (1.0 + std::exp(k * (l - s1))); }
double beta(double b) { return 1.0 / (1.0 + std::exp(-b / 4.0)); }

/// Four standard deviations of a rate measured over n Bernoulli(p) ticks, at least 0.002.
double tolerance(double p, int n) { return std::max(4.0 * std::sqrt(p * (1 - p) / n), 0.002); }

constexpr int kDraws = 20000;

// ---------------------------------------------------------------- movement behaviours

TEST(BehaviourSemanticsTest, AttractionWithNeighboursVotesTowardsThemAndAwayFromObstacles) {
  Robot r(R"(<Attraction arg0="2.5"/>)");
  ASSERT_TRUE(r.tree);
  r.scalar(kSn) = 3;  // Ifprob {sn} 15 0.5 is 1 in double precision for sn >= 1
  r.vec(kVattr) = polar(0.8, 0.7);
  r.vec(kVprox) = polar(0.3, -2.0);
  for (int t = 0; t < 50; ++t) {
    ASSERT_EQ(r.tick(), Status::Success);
    expectVec(r.vec(kVscr), 2.5 * polar(0.8, 0.7));
    expectVec(r.vec(kVvote), 2.5 * polar(0.8, 0.7) - 5.0 * polar(0.3, -2.0));
  }
}

TEST(BehaviourSemanticsTest, RepulsionVotesAwayFromNeighbours) {
  Robot r(R"(<Attraction arg0="-1.5"/>)");
  ASSERT_TRUE(r.tree);
  r.scalar(kSn) = 1;
  r.vec(kVattr) = polar(0.5, 1.0);
  EXPECT_EQ(r.tick(), Status::Success);
  expectVec(r.vec(kVvote), -1.5 * polar(0.5, 1.0));  // vprox = (0, 0)
  EXPECT_NEAR(r.vec(kVvote).angle(), 1.0 - kPi, 1e-9);
}

TEST(BehaviourSemanticsTest, AttractionWithNoNeighbourKeepsStraightOn) {
  Robot r(R"(<Attraction arg0="2.5"/>)");
  ASSERT_TRUE(r.tree);
  r.vec(kVattr) = polar(1, 0);  // what the simulator sets when there is no neighbour
  r.vec(kVprox) = polar(0.2, 0.5);
  // sn = 0: Ifprob {sn} 15 0.5 succeeds with probability 5.5e-4, so vscr is almost always
  // Movcv's (1, 0); either way vvote = vscr - 5 vprox.
  int attracted = 0;
  for (int t = 0; t < 2000; ++t) {
    ASSERT_EQ(r.tick(), Status::Success);
    const Vec2 scr = r.vec(kVscr);
    const bool straight = std::abs(scr.x - 1) < 1e-12 && std::abs(scr.y) < 1e-12;
    const bool towards = std::abs(scr.x - 2.5) < 1e-12 && std::abs(scr.y) < 1e-12;
    ASSERT_TRUE(straight || towards);
    attracted += towards;
    expectVec(r.vec(kVvote), scr - 5.0 * polar(0.2, 0.5));
  }
  EXPECT_LE(attracted, 8);  // expected 1.1
}

TEST(BehaviourSemanticsTest, RecruitmentFollowsRecruitersOnly) {
  Robot r(R"(<Recruitment arg0="3"/>)");
  ASSERT_TRUE(r.tree);
  r.scalar(kSn) = 0;
  r.scalar(kSr) = 2;
  r.vec(kVattr) = polar(0.9, -1.0);  // neighbours are ignored
  r.vec(kVrecr) = polar(0.4, 2.0);
  r.vec(kVprox) = polar(0.1, 0.0);
  EXPECT_EQ(r.tick(), Status::Success);
  expectVec(r.vec(kVvote), 3.0 * polar(0.4, 2.0) - 5.0 * polar(0.1, 0.0));
  r.scalar(kSr) = 0;  // no recruiter: straight on (seed 1: the 5.5e-4 branch is not taken)
  EXPECT_EQ(r.tick(), Status::Success);
  expectVec(r.vec(kVvote), polar(1, 0) - 5.0 * polar(0.1, 0.0));
}

TEST(BehaviourSemanticsTest, PositionAndHomeFollowTheirVectorAvoidingObstacles) {
  Robot position(R"(<Position/>)");
  Robot home(R"(<Home/>)");
  ASSERT_TRUE(position.tree && home.tree);
  for (Robot* r : {&position, &home}) {
    r->vec(kVlift) = polar(1.5, 0.25);
    r->vec(kVhome) = polar(2.0, -2.5);
    r->vec(kVprox) = polar(0.3, 3.0);
    EXPECT_EQ(r->tick(), Status::Success);
  }
  expectVec(position.vec(kVvote), polar(1.5, 0.25) - 5.0 * polar(0.3, 3.0));
  expectVec(home.vec(kVvote), polar(2.0, -2.5) - 5.0 * polar(0.3, 3.0));
}

TEST(BehaviourSemanticsTest, StopVotesForNoMotion) {
  Robot r(R"(<Stop/>)");
  ASSERT_TRUE(r.tree);
  r.vec(kVprox) = polar(0.5, 0);
  EXPECT_EQ(r.tick(), Status::Success);
  expectVec(r.vec(kVvote), {0, 0});
  // Stop really writes vvote: a second vote in the same tick is refused.
  Robot s(R"(<Sequence><Stop/><Movcv arg0="{vvote}" arg1="64"/></Sequence>)");
  ASSERT_TRUE(s.tree);
  EXPECT_EQ(s.tick(), Status::Running);
  expectVec(s.vec(kVvote), {0, 0});
  EXPECT_EQ(s.tick(), Status::Success);  // the deferred Movcv
  expectVec(s.vec(kVvote), {0, 1});
}

TEST(BehaviourSemanticsTest, ExplorationGoesStraightOnWithNoObstacle) {
  Robot r(R"(<Exploration/>)");
  ASSERT_TRUE(r.tree);
  for (int t = 0; t < 10; ++t) {
    EXPECT_EQ(r.tick(), Status::Success);
    expectVec(r.vec(kVvote), {1, 0});
    expectVec(r.vec(kVscr), {0, 0});  // the obstacle branch did not run
  }
  r.vec(kVprox) = polar(0.5, 3.0);  // an obstacle behind: outside Ifsect's sector of ±1.559 rad
  EXPECT_EQ(r.tick(), Status::Success);
  expectVec(r.vec(kVvote), {1, 0});
}

TEST(BehaviourSemanticsTest, ExplorationTurnsToARandomDirectionAwayFromAnObstacleAhead) {
  Robot r(R"(<Exploration/>)");
  ASSERT_TRUE(r.tree);
  r.vec(kVprox) = polar(0.5, 0.2);
  const double away = 0.2 - kPi;  // ∠(-vprox)
  double lowest = 10, highest = -10;
  for (int t = 0; t < 500; ++t) {
    ASSERT_EQ(r.tick(), Status::Success);
    expectVec(r.vec(kVscr), -1.0 * polar(0.5, 0.2));
    const Vec2 v = r.vec(kVvote);
    ASSERT_NEAR(v.length(), 1.0, 1e-9);
    const double offset = bt::wrapAngle(v.angle() - away);
    ASSERT_LE(std::abs(offset), kPi / 2 + 1e-9);  // Movpv ... 64: within ±π/2
    lowest = std::min(lowest, offset);
    highest = std::max(highest, offset);
  }
  EXPECT_LT(lowest, -1.4);  // the draws cover the sector
  EXPECT_GT(highest, 1.4);
}

TEST(BehaviourSemanticsTest, AvoidanceVotesAwayFromAnObstacleCloseAhead) {
  Robot r(R"(<Avoidance/>)");
  ASSERT_TRUE(r.tree);
  r.vec(kVprox) = polar(0.5, 0.3);
  EXPECT_EQ(r.tick(), Status::Success);
  expectVec(r.vec(kVvote), polar(2.5, 0.3 - kPi));
  expectVec(r.vec(kVscr), polar(0.25, 0.3));
  r.vec(kVprox) = polar(0.21, -1.2);  // just over 0.2, to the right
  EXPECT_EQ(r.tick(), Status::Success);
  expectVec(r.vec(kVvote), polar(1.05, -1.2 + kPi));
}

TEST(BehaviourSemanticsTest, AvoidanceFailsWithoutACloseObstacleAhead) {
  Robot r(R"(<Avoidance/>)");
  ASSERT_TRUE(r.tree);
  EXPECT_EQ(r.tick(), Status::Failure);  // nothing sensed
  expectVec(r.vec(kVvote), {0, 0});
  r.vec(kVprox) = polar(0.19, 0.0);  // too weak
  EXPECT_EQ(r.tick(), Status::Failure);
  expectVec(r.vec(kVvote), {0, 0});
  r.vec(kVprox) = polar(0.8, 2.0);  // strong but behind the sector (|2.0| > 127π/256)
  EXPECT_EQ(r.tick(), Status::Failure);
  expectVec(r.vec(kVvote), {0, 0});
}

TEST(BehaviourSemanticsTest, PickLiftsAtALiftingPointAndApproachesOtherwise) {
  Robot r(R"(<Pick/>)");
  ASSERT_TRUE(r.tree);
  r.vec(kVlift) = polar(1.0, 0.5);
  r.vec(kVprox) = polar(0.2, 0.0);
  EXPECT_EQ(r.tick(), Status::Success);
  EXPECT_EQ(r.scalar(kPvote), 0.0);
  expectVec(r.vec(kVvote), polar(1.0, 0.5) - 5.0 * polar(0.2, 0.0));
  r.vec(kVlift) = polar(0.05, 1.0);  // under the lifting point
  EXPECT_EQ(r.tick(), Status::Success);
  EXPECT_EQ(r.scalar(kPvote), 127.0);
  expectVec(r.vec(kVvote), {0, 0});
}

TEST(BehaviourSemanticsTest, PlaceLowersAtTheNestAndGoesHomeOtherwise) {
  Robot r(R"(<Place/>)");
  ASSERT_TRUE(r.tree);
  r.vec(kVhome) = polar(2.0, -0.5);
  EXPECT_EQ(r.tick(), Status::Success);
  EXPECT_EQ(r.scalar(kPvote), 0.0);
  expectVec(r.vec(kVvote), polar(2.0, -0.5));
  r.vec(kVhome) = polar(0.0, 0.0);  // at the nest
  EXPECT_EQ(r.tick(), Status::Success);
  EXPECT_EQ(r.scalar(kPvote), -128.0);
  expectVec(r.vec(kVvote), {0, 0});
}

// ---------------------------------------------------------------- conditions

struct CountCase {
  const char* element;
  RobotEntry count;
  double value;
  double p;  // expected probability of SUCCESS
};

class CountConditionTest : public ::testing::TestWithParam<CountCase> {};

TEST_P(CountConditionTest, SucceedsWithTheLogisticProbability) {
  const CountCase& c = GetParam();
  Robot r(c.element, 5);
  ASSERT_TRUE(r.tree);
  r.scalar(c.count) = c.value;
  EXPECT_NEAR(r.successRate(kDraws), c.p, tolerance(c.p, kDraws)) << c.element << " with count " << c.value;
}

INSTANTIATE_TEST_SUITE_P(
    NeighbourAndRecruiterCount, CountConditionTest,
    ::testing::Values(CountCase{R"(<NeighbourCount arg0="1" arg1="2"/>)", kSn, 2, 0.5},
                      CountCase{R"(<NeighbourCount arg0="1" arg1="2"/>)", kSn, 4, logistic(1, 2, 4)},
                      CountCase{R"(<NeighbourCount arg0="-2" arg1="1"/>)", kSn, 2, logistic(-2, 1, 2)},
                      CountCase{R"(<NeighbourCount arg0="0.5" arg1="3"/>)", kSn, 1, logistic(0.5, 3, 1)},
                      CountCase{R"(<NeighbourCount arg0="15" arg1="0.5"/>)", kSn, 0, logistic(15, 0.5, 0)},
                      CountCase{R"(<NeighbourCount arg0="15" arg1="0.5"/>)", kSr, 3, logistic(15, 0.5, 0)},
                      CountCase{R"(<RecruiterCount arg0="1.5" arg1="1"/>)", kSr, 2, logistic(1.5, 1, 2)},
                      CountCase{R"(<RecruiterCount arg0="-0.75" arg1="2.5"/>)", kSr, 0, logistic(-0.75, 2.5, 0)},
                      CountCase{R"(<RecruiterCount arg0="1.5" arg1="1"/>)", kSn, 5, logistic(1.5, 1, 0)}));

class FixedProbabilityTest : public ::testing::TestWithParam<double> {};

TEST_P(FixedProbabilityTest, SucceedsWithProbabilityOneOverOnePlusExpMinusBOver4) {
  const double b = GetParam();
  char element[80];
  std::snprintf(element, sizeof element, R"(<FixedProbability arg0="%.3f"/>)", b);
  Robot r(element, 11);
  ASSERT_TRUE(r.tree);
  r.scalar(kSn) = 7;  // nothing sensed matters
  r.vec(kVprox) = polar(1, 0);
  EXPECT_NEAR(r.successRate(kDraws), beta(b), tolerance(beta(b), kDraws)) << "b = " << b;
}

INSTANTIATE_TEST_SUITE_P(SomeB, FixedProbabilityTest, ::testing::Values(-16.0, -8.0, -1.25, 0.0, 4.0, 15.875));

TEST(BehaviourSemanticsTest, NestSucceedsOnlyAtTheNestWithTheFixedProbability) {
  Robot r(R"(<Nest arg0="4"/>)", 3);
  ASSERT_TRUE(r.tree);
  r.vec(kVhome) = polar(0.05, 2.0);
  EXPECT_NEAR(r.successRate(kDraws), beta(4), tolerance(beta(4), kDraws));
  r.vec(kVhome) = polar(0.1, 0.0);  // |vhome| < 0.1 is needed
  EXPECT_EQ(r.successRate(1000), 0.0);
}

TEST(BehaviourSemanticsTest, LiftingPointSucceedsOnlyUnderALiftingPoint) {
  Robot r(R"(<LiftingPoint arg0="-4"/>)", 3);
  ASSERT_TRUE(r.tree);
  r.vec(kVlift) = polar(0.0, 0.0);
  EXPECT_NEAR(r.successRate(kDraws), beta(-4), tolerance(beta(-4), kDraws));
  r.vec(kVlift) = polar(1.0, 0.0);  // what the simulator sets when no load is seen
  EXPECT_EQ(r.successRate(1000), 0.0);
}

TEST(BehaviourSemanticsTest, ItemSucceedsWhenALoadIsSeen) {
  Robot r(R"(<Item arg0="8"/>)", 3);
  ASSERT_TRUE(r.tree);
  r.vec(kVlift) = polar(0.9, 0.4);
  EXPECT_NEAR(r.successRate(kDraws), beta(8), tolerance(beta(8), kDraws));
  expectVec(r.vec(kVscr), 0.1 * polar(0.9, 0.4));
  r.vec(kVlift) = polar(1.2, 0.4);  // 0.1 * 1.2 >= 0.1: not seen
  EXPECT_EQ(r.successRate(1000), 0.0);
  // |vlift| = 1 exactly is what a robot that sees no load reads (SPEC §4): Item fails there, as
  // the thesis' "|vlift| < 1.0" says. (SPEC §6's factor 0.099 would make it succeed; the shipped
  // library uses 0.100, see README "Decisions".)
  r.vec(kVlift) = polar(1.0, 0.0);
  EXPECT_EQ(r.successRate(1000), 0.0);
}

TEST(BehaviourSemanticsTest, PorterNeedsAnotherPorterAndNoLiftingPoint) {
  Robot r(R"(<Porter arg0="2"/>)", 3);
  ASSERT_TRUE(r.tree);
  r.scalar(kSp) = 1;
  r.vec(kVlift) = polar(0.8, 0.0);
  const double p = logistic(15, 0.5, 1) * beta(2);
  EXPECT_NEAR(r.successRate(kDraws), p, tolerance(p, kDraws));
  r.vec(kVlift) = polar(0.05, 0.0);  // at a lifting point: never
  EXPECT_EQ(r.successRate(1000), 0.0);
  r.vec(kVlift) = polar(0.8, 0.0);
  r.scalar(kSp) = 0;  // no other porter: 5.5e-4 * β
  EXPECT_LE(r.successRate(kDraws), 0.002);
}

TEST(BehaviourSemanticsTest, ConditionsWriteNoVote) {
  for (const char* element : {R"(<NeighbourCount arg0="1" arg1="0"/>)", R"(<Nest arg0="15"/>)",
                              R"(<Porter arg0="15"/>)", R"(<FixedProbability arg0="15"/>)"}) {
    Robot r(element);
    ASSERT_TRUE(r.tree);
    r.scalar(kSp) = 3;
    r.scalar(kSn) = 3;
    r.vec(kVhome) = {0, 0};
    for (int t = 0; t < 20; ++t) {
      EXPECT_NE(r.tick(), Status::Running) << element;
      expectVec(r.vec(kVvote), {0, 0}, element);
      EXPECT_EQ(r.scalar(kPvote), 0.0) << element;
    }
  }
}

}  // namespace
}  // namespace swarmbt
