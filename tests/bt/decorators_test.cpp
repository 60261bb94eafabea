// Inverter, ForceSuccess, ForceFailure and Repeat(n): Algorithms 5-8 of the thesis and the
// halting rules of SPEC §2, checked with scripted children.
#include "bt/decorators.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bt/composite.h"
#include "tests/bt/scripted_node.h"

namespace swarmbt {
namespace {

using bt::Repeat;
using bt::Status;
using bt::StatusMapper;
using test_support::EventLog;
using test_support::ScriptedNode;
using Events = std::vector<std::string>;

constexpr Status S = Status::Success;
constexpr Status F = Status::Failure;
constexpr Status R = Status::Running;

struct MapperCase {
  StatusMapper::Mode mode;
  Status onSuccess, onFailure;
};

class StatusMapperTest : public ::testing::TestWithParam<MapperCase> {};

TEST_P(StatusMapperTest, MapsSuccessAndFailureAndPassesRunningThrough) {
  EventLog log;
  ScriptedNode child("A", log, {S, F, R, R, S});
  StatusMapper d(GetParam().mode);
  d.addChild(&child);
  EXPECT_EQ(d.tick(), GetParam().onSuccess);
  EXPECT_EQ(d.tick(), GetParam().onFailure);
  EXPECT_EQ(d.tick(), R);
  EXPECT_TRUE(d.running());
  EXPECT_EQ(d.tick(), R);
  EXPECT_EQ(d.tick(), GetParam().onSuccess);
  EXPECT_FALSE(d.running());
  EXPECT_EQ(child.ticks(), 5);  // the child is ticked on every tick
  EXPECT_EQ(child.halts(), 0);  // nothing was halted: the child was never left RUNNING
}

TEST_P(StatusMapperTest, HaltingItWhileRunningHaltsTheChild) {
  EventLog log;
  ScriptedNode child("A", log, {R, S});
  StatusMapper d(GetParam().mode);
  d.addChild(&child);
  d.halt();  // not running: nothing happens
  EXPECT_EQ(child.halts(), 0);
  EXPECT_EQ(d.tick(), R);
  d.halt();
  EXPECT_EQ(log.events, (Events{"A", "~A"}));
  EXPECT_FALSE(d.running());
  EXPECT_FALSE(child.running());
  EXPECT_EQ(d.tick(), GetParam().onSuccess);
}

INSTANTIATE_TEST_SUITE_P(Decorators, StatusMapperTest,
                         ::testing::Values(MapperCase{StatusMapper::Mode::Invert, F, S},
                                           MapperCase{StatusMapper::Mode::ForceSuccess, S, S},
                                           MapperCase{StatusMapper::Mode::ForceFailure, F, F}),
                         [](const auto& info) {
                           switch (info.param.mode) {
                             case StatusMapper::Mode::Invert: return std::string("Inverter");
                             case StatusMapper::Mode::ForceSuccess: return std::string("ForceSuccess");
                             case StatusMapper::Mode::ForceFailure: return std::string("ForceFailure");
                           }
                           return std::string("unknown");
                         });

// ---------------------------------------------------------------- Repeat (Alg. 8)

TEST(RepeatTest, RunsUntilTheChildHasSucceededNTimesThenResetsItsCounter) {
  EventLog log;
  ScriptedNode child("A", log);
  Repeat rep(3);
  rep.addChild(&child);
  EXPECT_EQ(rep.cycles(), 3);
  EXPECT_EQ(rep.tick(), R);
  EXPECT_EQ(rep.tick(), R);
  EXPECT_EQ(rep.tick(), S);
  EXPECT_FALSE(rep.running());
  // The counter was reset: three more successes are needed.
  EXPECT_EQ(rep.tick(), R);
  EXPECT_EQ(rep.tick(), R);
  EXPECT_EQ(rep.tick(), S);
  EXPECT_EQ(child.ticks(), 6);
}

TEST(RepeatTest, OneCycleIsThePlainChild) {
  EventLog log;
  ScriptedNode child("A", log, {S, F, R, S});
  Repeat rep(1);
  rep.addChild(&child);
  EXPECT_EQ(rep.tick(), S);
  EXPECT_EQ(rep.tick(), F);
  EXPECT_EQ(rep.tick(), R);
  EXPECT_EQ(rep.tick(), S);
}

TEST(RepeatTest, FailsAtOnceWhenTheChildFailsAndResetsItsCounter) {
  EventLog log;
  ScriptedNode child("A", log, {S, S, F});
  Repeat rep(3);
  rep.addChild(&child);
  EXPECT_EQ(rep.tick(), R);
  EXPECT_EQ(rep.tick(), R);
  EXPECT_EQ(rep.tick(), F);
  EXPECT_FALSE(rep.running());
  EXPECT_EQ(rep.tick(), R);  // counting starts again from zero
  EXPECT_EQ(rep.tick(), R);
  EXPECT_EQ(rep.tick(), S);
}

TEST(RepeatTest, ARunningChildDoesNotCount) {
  EventLog log;
  ScriptedNode child("A", log, {S, R, R, S});
  Repeat rep(2);
  rep.addChild(&child);
  EXPECT_EQ(rep.tick(), R);
  EXPECT_EQ(rep.tick(), R);
  EXPECT_EQ(rep.tick(), R);
  EXPECT_EQ(rep.tick(), S);
  EXPECT_EQ(child.halts(), 0);
}

TEST(RepeatTest, HaltingResetsTheCounterAndHaltsARunningChild) {
  EventLog log;
  ScriptedNode child("A", log, {S, S, R});
  Repeat rep(3);
  rep.addChild(&child);
  EXPECT_EQ(rep.tick(), R);  // 1 success
  EXPECT_EQ(rep.tick(), R);  // 2 successes
  EXPECT_EQ(rep.tick(), R);  // child running
  rep.halt();
  EXPECT_EQ(child.halts(), 1);
  EXPECT_FALSE(rep.running());
  // Without the reset, the next success would be the third.
  EXPECT_EQ(rep.tick(), R);
  EXPECT_EQ(rep.tick(), R);
  EXPECT_EQ(rep.tick(), S);
  EXPECT_EQ(log.events, (Events{"A", "A", "A", "~A", "A", "A", "A"}));
}

TEST(RepeatTest, AReactiveParentThatStopsReachingItResetsItsCounter) {
  // ReactiveSequence(A, Repeat(2)(B)): A fails in the second tick, which halts the Repeat
  // (RUNNING after one success of B).
  EventLog log;
  ScriptedNode a("A", log, {S, F, S, S});
  ScriptedNode b("B", log);
  Repeat rep(2);
  rep.addChild(&b);
  bt::Composite root(F, bt::Composite::Memory::Reactive);
  root.addChild(&a);
  root.addChild(&rep);
  EXPECT_EQ(root.tick(), R);
  EXPECT_EQ(root.tick(), F);
  EXPECT_EQ(root.tick(), R);  // one success again, not the second
  EXPECT_EQ(root.tick(), S);
  EXPECT_EQ(b.ticks(), 3);
}

}  // namespace
}  // namespace swarmbt
