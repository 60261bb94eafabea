// The one-write-per-tick rule of SPEC §4 with the real actions: a second write to vvote or
// pvote in a tick is refused (the node returns RUNNING and leaves the value) and happens on a
// later tick; vscr/sscr are never refused; pvote/vvote are reset at the start of every tick.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bt/vec2.h"
#include "tests/nodes/node_fixture.h"

namespace swarmbt {
namespace {

using bt::Status;
using bt::Vec2;
using test_support::RobotTree;
using namespace nodes;  // RobotEntry

void expectVec(Vec2 actual, Vec2 expected) {
  EXPECT_NEAR(actual.x, expected.x, 1e-6);
  EXPECT_NEAR(actual.y, expected.y, 1e-6);
}

TEST(WriteOnceTest, ASecondVvoteWriteWaitsForTheNextTick) {
  // Sequence*(Movcv {vvote} 64, Movcv {vvote} 0): the memory node resumes at the refused
  // action, which then writes in the next tick.
  RobotTree t;
  bt::Node& seq = t.root("Sequence");
  bt::Node& first = t.make("Movcv", {"{vvote}", "64"});
  bt::Node& second = t.make("Movcv", {"{vvote}", "0"});
  seq.addChild(&first);
  seq.addChild(&second);
  EXPECT_EQ(t.tick(), Status::Running);
  EXPECT_TRUE(second.running());
  expectVec(t.vec(kVvote), {0, 1});  // the first write stands
  EXPECT_EQ(t.tick(), Status::Success);
  expectVec(t.vec(kVvote), {1, 0});  // the deferred write
  // The index was reset: the next tick starts over.
  EXPECT_EQ(t.tick(), Status::Running);
  expectVec(t.vec(kVvote), {0, 1});
}

TEST(WriteOnceTest, PvoteAndVvoteShareTheGroup) {
  RobotTree t;
  bt::Node& seq = t.root("Sequence");
  bt::Node& p = t.make("Movcs", {"{pvote}", "5"});
  bt::Node& v = t.make("Movcv", {"{vvote}", "64"});
  seq.addChild(&p);
  seq.addChild(&v);
  EXPECT_EQ(t.tick(), Status::Running);
  EXPECT_EQ(t.scalar(kPvote), 5.0);
  EXPECT_EQ(t.vec(kVvote), (Vec2{0, 0}));
  EXPECT_EQ(t.tick(), Status::Success);
  EXPECT_EQ(t.scalar(kPvote), 0.0);  // reset at the start of the tick
  expectVec(t.vec(kVvote), {0, 1});
}

TEST(WriteOnceTest, EveryActionIsRefusedAfterTheGroupWasWritten) {
  struct Case {
    const char* name;
    std::vector<std::string> args;
    double written;  // pvote written, or |vvote| written
  };
  const std::vector<Case> cases{
      {"Movcs", {"{pvote}", "3"}, 3.0},
      {"Mulas", {"{pvote}", "{sn}", "2", "{sn}"}, 3.0},
      {"Movcv", {"{vvote}", "32"}, 1.0},
      {"Movpv", {"{vvote}", "{vprox}", "64"}, 1.0},
      {"Mulav", {"{vvote}", "{vattr}", "2", "{vattr}"}, 3.0},
      {"Rotav", {"{vvote}", "{vattr}", "64", "{vattr}"}, std::sqrt(2.0)},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    RobotTree t;
    t.scalar(kSn) = 1;
    t.vec(kVprox) = Vec2::polar(1, 1);
    // Sequence*(taker, X): the taker's write takes the group (a vvote write before a pvote
    // writer, a pvote write before a vvote writer).
    const bool writesPvote = c.args[0] == "{pvote}";
    bt::Node& seq = t.root("Sequence");
    bt::Node& taker = writesPvote ? t.make("Movcv", {"{vvote}", "-64"}) : t.make("Movcs", {"{pvote}", "-1"});
    bt::Node& x = t.make(c.name, c.args);
    seq.addChild(&taker);
    seq.addChild(&x);
    EXPECT_EQ(t.tick(), Status::Running);
    EXPECT_TRUE(x.running());
    if (writesPvote) {
      EXPECT_EQ(t.scalar(kPvote), 0.0);
      expectVec(t.vec(kVvote), {0, -1});
    } else {
      EXPECT_EQ(t.vec(kVvote), (Vec2{0, 0}));
      EXPECT_EQ(t.scalar(kPvote), -1.0);
    }
    // The next tick (the Sequence* resumes at X) performs the write.
    EXPECT_EQ(t.tick(), Status::Success);
    EXPECT_FALSE(x.running());
    if (writesPvote) {
      EXPECT_NEAR(t.scalar(kPvote), c.written, 1e-6);
      EXPECT_EQ(t.vec(kVvote), (Vec2{0, 0}));  // reset at the tick start, not written since
    } else {
      EXPECT_NEAR(t.vec(kVvote).length(), c.written, 1e-6);
      EXPECT_EQ(t.scalar(kPvote), 0.0);
    }
  }
}

TEST(WriteOnceTest, ARefusedMovpvDrawsNothing) {
  constexpr std::uint64_t kSeed = 12;
  RobotTree t(kSeed);
  bt::Node& seq = t.root("ReactiveSequence");
  bt::Node& taker = t.make("Movcs", {"{pvote}", "1"});
  bt::Node& movpv = t.make("Movpv", {"{vvote}", "{vzero}", "64"});
  seq.addChild(&taker);
  seq.addChild(&movpv);
  for (int n = 0; n < 5; ++n) EXPECT_EQ(t.tick(), Status::Running);
  bt::Rng replica(kSeed);
  EXPECT_EQ(t.tree().rng().next(), replica.next());  // the generator was not touched
}

TEST(WriteOnceTest, ScratchpadWritesAreNeverRefused) {
  RobotTree t;
  bt::Node& seq = t.root("ReactiveSequence");
  for (auto args : std::vector<std::pair<const char*, std::vector<std::string>>>{
           {"Movcv", {"{vvote}", "0"}},
           {"Movcv", {"{vscr}", "64"}},
           {"Movcs", {"{sscr}", "3"}},
           {"Mulav", {"{vscr}", "{vscr}", "2", "{vscr}"}},
           {"Mulas", {"{sscr}", "{sscr}", "1", "{sscr}"}},
           {"Rotav", {"{vscr}", "{vzero}", "64", "{vscr}"}},
           {"Movpv", {"{vscr}", "{vscr}", "0"}},
       }) {
    seq.addChild(&t.make(args.first, args.second));
  }
  EXPECT_EQ(t.tick(), Status::Success);
  expectVec(t.vec(kVvote), {1, 0});
  EXPECT_EQ(t.scalar(kSscr), 6.0);
  expectVec(t.vec(kVscr), {-1, 0});  // Rotav: (0, 3) turned by π/2 is (-3, 0); Movpv: unit, same angle
}

TEST(WriteOnceTest, VotesAreResetAtEveryTickAndScratchpadsKept) {
  RobotTree t;
  t.root("AlwaysSuccess");
  t.scalar(kPvote) = 4;
  t.vec(kVvote) = {1, 2};
  t.scalar(kSscr) = 5;
  t.vec(kVscr) = {3, 4};
  EXPECT_EQ(t.tick(), Status::Success);
  EXPECT_EQ(t.scalar(kPvote), 0.0);
  EXPECT_EQ(t.vec(kVvote), (Vec2{0, 0}));
  EXPECT_EQ(t.scalar(kSscr), 5.0);
  EXPECT_EQ(t.vec(kVscr), (Vec2{3, 4}));
}

TEST(WriteOnceTest, AReactiveParentKeepsRetryingTheRefusedWriteEveryTick) {
  // ReactiveSequence(Movcv {vvote} 64, Movcv {vvote} 0): restarting from the first child
  // every tick, the second write is refused every tick.
  RobotTree t;
  bt::Node& seq = t.root("ReactiveSequence");
  seq.addChild(&t.make("Movcv", {"{vvote}", "64"}));
  seq.addChild(&t.make("Movcv", {"{vvote}", "0"}));
  for (int n = 0; n < 3; ++n) {
    EXPECT_EQ(t.tick(), Status::Running);
    expectVec(t.vec(kVvote), {0, 1});
  }
}

TEST(WriteOnceTest, HaltingARefusedActionLeavesTheBlackboardAndDropsTheWrite) {
  // ReactiveFallback(Ifsect {vprox} 0 0, Sequence*(Movcs {pvote} 1, Movcv {vvote} 64)): while
  // vprox is long the Sequence* runs with its second write refused; when vprox becomes short
  // the first child succeeds and the fallback halts the Sequence*.
  RobotTree t;
  bt::Node& root = t.root("ReactiveFallback");
  bt::Node& guard = t.make("Ifsect", {"{vprox}", "0", "0"});  // SUCCESS iff |vprox| < 0.1
  bt::Node& seq = t.make("Sequence");
  bt::Node& p = t.make("Movcs", {"{pvote}", "1"});
  bt::Node& v = t.make("Movcv", {"{vvote}", "64"});
  root.addChild(&guard);
  root.addChild(&seq);
  seq.addChild(&p);
  seq.addChild(&v);
  t.vec(kVprox) = {1, 0};
  EXPECT_EQ(t.tick(), Status::Running);
  EXPECT_TRUE(v.running());
  EXPECT_EQ(t.scalar(kPvote), 1.0);
  t.vec(kVprox) = {0, 0};
  t.vec(kVscr) = {7, 7};
  t.scalar(kSscr) = 7;
  EXPECT_EQ(t.tick(), Status::Success);  // guard succeeds: the Sequence* is halted
  EXPECT_FALSE(seq.running());
  EXPECT_FALSE(v.running());
  EXPECT_EQ(t.vec(kVvote), (Vec2{0, 0}));  // the deferred write never happened
  EXPECT_EQ(t.scalar(kPvote), 0.0);
  EXPECT_EQ(t.vec(kVscr), (Vec2{7, 7}));
  EXPECT_EQ(t.scalar(kSscr), 7.0);
  // The halted Sequence* starts again from its first child.
  t.vec(kVprox) = {1, 0};
  EXPECT_EQ(t.tick(), Status::Running);
  EXPECT_EQ(t.scalar(kPvote), 1.0);
  EXPECT_EQ(t.vec(kVvote), (Vec2{0, 0}));
}

}  // namespace
}  // namespace swarmbt
