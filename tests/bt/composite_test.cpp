// Sequences and fallbacks, reactive and with memory: Algorithms 1-4 of the thesis and the
// halting rules of SPEC §2, checked with scripted children.
#include "bt/composite.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "tests/bt/scripted_node.h"

namespace swarmbt {
namespace {

using bt::Composite;
using bt::Status;
using test_support::EventLog;
using test_support::ScriptedNode;
using Events = std::vector<std::string>;

constexpr Status S = Status::Success;
constexpr Status F = Status::Failure;
constexpr Status R = Status::Running;

class CompositeTest : public ::testing::Test {
 protected:
  /// A scripted child, owned by the fixture.
  ScriptedNode& child(const std::string& name, std::initializer_list<Status> script = {}, Status rest = S) {
    children_.push_back(std::make_unique<ScriptedNode>(name, log, script, rest));
    return *children_.back();
  }
  /// A composite node with the given children, owned by the fixture.
  Composite& composite(Status decisive, Composite::Memory memory, std::initializer_list<bt::Node*> kids) {
    composites_.push_back(std::make_unique<Composite>(decisive, memory));
    for (bt::Node* k : kids) composites_.back()->addChild(k);
    return *composites_.back();
  }
  Composite& reactiveSequence(std::initializer_list<bt::Node*> kids) {
    return composite(F, Composite::Memory::Reactive, kids);
  }
  Composite& reactiveFallback(std::initializer_list<bt::Node*> kids) {
    return composite(S, Composite::Memory::Reactive, kids);
  }
  Composite& sequence(std::initializer_list<bt::Node*> kids) { return composite(F, Composite::Memory::Resume, kids); }
  Composite& fallback(std::initializer_list<bt::Node*> kids) { return composite(S, Composite::Memory::Resume, kids); }

  EventLog log;

 private:
  std::vector<std::unique_ptr<ScriptedNode>> children_;
  std::vector<std::unique_ptr<Composite>> composites_;
};

// ---------------------------------------------------------------- ReactiveSequence (Alg. 2)

TEST_F(CompositeTest, ReactiveSequenceAllSuccessTicksEveryChildInOrder) {
  auto& a = child("A");
  auto& b = child("B");
  auto& c = child("C");
  auto& seq = reactiveSequence({&a, &b, &c});
  EXPECT_EQ(seq.tick(), S);
  EXPECT_EQ(log.events, (Events{"A", "B", "C"}));
  EXPECT_FALSE(seq.running());
}

TEST_F(CompositeTest, ReactiveSequenceReturnsFirstFailureAndStops) {
  auto& a = child("A");
  auto& b = child("B", {}, F);
  auto& c = child("C");
  auto& seq = reactiveSequence({&a, &b, &c});
  EXPECT_EQ(seq.tick(), F);
  EXPECT_EQ(log.events, (Events{"A", "B"}));
  EXPECT_EQ(c.ticks(), 0);
}

TEST_F(CompositeTest, ReactiveSequenceReturnsFirstRunningAndRestartsFromTheFirstChild) {
  auto& a = child("A");
  auto& b = child("B", {R, S});
  auto& c = child("C");
  auto& seq = reactiveSequence({&a, &b, &c});
  EXPECT_EQ(seq.tick(), R);
  EXPECT_TRUE(seq.running());
  EXPECT_EQ(log.events, (Events{"A", "B"}));
  EXPECT_EQ(seq.tick(), S);
  EXPECT_EQ(log.events, (Events{"A", "B", "A", "B", "C"}));
}

TEST_F(CompositeTest, ReactiveSequenceHaltsTheChildrenAfterARunningOne) {
  auto& a = child("A", {S, R});
  auto& b = child("B", {R});
  auto& c = child("C");
  auto& seq = reactiveSequence({&a, &b, &c});
  EXPECT_EQ(seq.tick(), R);  // A S, B R
  EXPECT_EQ(seq.tick(), R);  // A R: B, no longer reached, is halted; C never ran
  EXPECT_EQ(log.events, (Events{"A", "B", "A", "~B"}));
  EXPECT_EQ(b.halts(), 1);
  EXPECT_EQ(c.halts(), 0);
  EXPECT_EQ(a.halts(), 0);
  EXPECT_FALSE(b.running());
}

TEST_F(CompositeTest, ReactiveSequenceFailureHaltsAllRunningChildren) {
  auto& a = child("A", {S, F});
  auto& b = child("B", {R});
  auto& seq = reactiveSequence({&a, &b});
  EXPECT_EQ(seq.tick(), R);
  EXPECT_EQ(seq.tick(), F);
  EXPECT_EQ(log.events, (Events{"A", "B", "A", "~B"}));
  EXPECT_FALSE(seq.running());
}

TEST_F(CompositeTest, ReactiveSequenceDoesNotHaltTheRunningChildItReturns) {
  auto& a = child("A");
  auto& b = child("B", {R, R});
  auto& seq = reactiveSequence({&a, &b});
  EXPECT_EQ(seq.tick(), R);
  EXPECT_EQ(seq.tick(), R);
  EXPECT_EQ(b.halts(), 0);
  EXPECT_EQ(log.events, (Events{"A", "B", "A", "B"}));
}

// ---------------------------------------------------------------- ReactiveFallback (Alg. 1)

TEST_F(CompositeTest, ReactiveFallbackAllFailureTicksEveryChildInOrder) {
  auto& a = child("A", {}, F);
  auto& b = child("B", {}, F);
  auto& c = child("C", {}, F);
  auto& fb = reactiveFallback({&a, &b, &c});
  EXPECT_EQ(fb.tick(), F);
  EXPECT_EQ(log.events, (Events{"A", "B", "C"}));
}

TEST_F(CompositeTest, ReactiveFallbackReturnsFirstSuccessAndStops) {
  auto& a = child("A", {}, F);
  auto& b = child("B", {}, S);
  auto& c = child("C", {}, F);
  auto& fb = reactiveFallback({&a, &b, &c});
  EXPECT_EQ(fb.tick(), S);
  EXPECT_EQ(log.events, (Events{"A", "B"}));
}

TEST_F(CompositeTest, ReactiveFallbackReturnsFirstRunningAndRestartsFromTheFirstChild) {
  auto& a = child("A", {}, F);
  auto& b = child("B", {R}, F);
  auto& c = child("C", {}, F);
  auto& fb = reactiveFallback({&a, &b, &c});
  EXPECT_EQ(fb.tick(), R);
  EXPECT_EQ(fb.tick(), F);
  EXPECT_EQ(log.events, (Events{"A", "B", "A", "B", "C"}));
}

TEST_F(CompositeTest, ReactiveFallbackHaltsTheChildrenAfterARunningOne) {
  auto& a = child("A", {F, R});
  auto& b = child("B", {R});
  auto& c = child("C");
  auto& fb = reactiveFallback({&a, &b, &c});
  EXPECT_EQ(fb.tick(), R);
  EXPECT_EQ(fb.tick(), R);
  EXPECT_EQ(log.events, (Events{"A", "B", "A", "~B"}));
  EXPECT_EQ(c.halts(), 0);
}

TEST_F(CompositeTest, ReactiveFallbackSuccessHaltsAllRunningChildren) {
  auto& a = child("A", {F, S});
  auto& b = child("B", {R});
  auto& fb = reactiveFallback({&a, &b});
  EXPECT_EQ(fb.tick(), R);
  EXPECT_EQ(fb.tick(), S);
  EXPECT_EQ(log.events, (Events{"A", "B", "A", "~B"}));
}

// ---------------------------------------------------------------- Sequence* (Alg. 4)

TEST_F(CompositeTest, SequenceResumesAtTheRunningChild) {
  auto& a = child("A");
  auto& b = child("B", {R, R, S});
  auto& c = child("C");
  auto& seq = sequence({&a, &b, &c});
  EXPECT_EQ(seq.tick(), R);
  EXPECT_EQ(seq.tick(), R);
  EXPECT_EQ(seq.tick(), S);
  EXPECT_EQ(log.events, (Events{"A", "B", "B", "B", "C"}));
  EXPECT_EQ(a.ticks(), 1);
}

TEST_F(CompositeTest, SequenceResetsItsIndexOnSuccess) {
  auto& a = child("A");
  auto& b = child("B", {R});
  auto& c = child("C");
  auto& seq = sequence({&a, &b, &c});
  EXPECT_EQ(seq.tick(), R);
  EXPECT_EQ(seq.tick(), S);
  log.clear();
  EXPECT_EQ(seq.tick(), S);
  EXPECT_EQ(log.events, (Events{"A", "B", "C"}));
}

TEST_F(CompositeTest, SequenceResetsItsIndexOnFailure) {
  auto& a = child("A");
  auto& b = child("B", {R, F});
  auto& c = child("C");
  auto& seq = sequence({&a, &b, &c});
  EXPECT_EQ(seq.tick(), R);
  EXPECT_EQ(seq.tick(), F);
  EXPECT_EQ(log.events, (Events{"A", "B", "B"}));
  log.clear();
  EXPECT_EQ(seq.tick(), S);
  EXPECT_EQ(log.events, (Events{"A", "B", "C"}));
}

TEST_F(CompositeTest, SequenceReturnsFailureAtOnceWithoutRunning) {
  auto& a = child("A");
  auto& b = child("B", {}, F);
  auto& c = child("C");
  auto& seq = sequence({&a, &b, &c});
  EXPECT_EQ(seq.tick(), F);
  EXPECT_EQ(seq.tick(), F);
  EXPECT_EQ(log.events, (Events{"A", "B", "A", "B"}));
}

TEST_F(CompositeTest, HaltingARunningSequenceResetsItsIndexAndHaltsTheRunningChild) {
  auto& a = child("A");
  auto& b = child("B", {R});
  auto& c = child("C");
  auto& seq = sequence({&a, &b, &c});
  EXPECT_EQ(seq.tick(), R);
  seq.halt();
  EXPECT_FALSE(seq.running());
  EXPECT_EQ(b.halts(), 1);
  EXPECT_EQ(seq.tick(), S);
  EXPECT_EQ(log.events, (Events{"A", "B", "~B", "A", "B", "C"}));
}

TEST_F(CompositeTest, HaltingASequenceThatIsNotRunningDoesNothing) {
  auto& a = child("A");
  auto& b = child("B");
  auto& seq = sequence({&a, &b});
  EXPECT_EQ(seq.tick(), S);
  seq.halt();
  EXPECT_EQ(log.events, (Events{"A", "B"}));
}

// ---------------------------------------------------------------- Selector* (Alg. 3)

TEST_F(CompositeTest, FallbackResumesAtTheRunningChild) {
  auto& a = child("A", {}, F);
  auto& b = child("B", {R, R, F}, F);
  auto& c = child("C", {}, S);
  auto& fb = fallback({&a, &b, &c});
  EXPECT_EQ(fb.tick(), R);
  EXPECT_EQ(fb.tick(), R);
  EXPECT_EQ(fb.tick(), S);
  EXPECT_EQ(log.events, (Events{"A", "B", "B", "B", "C"}));
}

TEST_F(CompositeTest, FallbackResetsItsIndexOnSuccess) {
  auto& a = child("A", {}, F);
  auto& b = child("B", {R, S}, F);
  auto& c = child("C", {}, F);
  auto& fb = fallback({&a, &b, &c});
  EXPECT_EQ(fb.tick(), R);
  EXPECT_EQ(fb.tick(), S);
  EXPECT_EQ(log.events, (Events{"A", "B", "B"}));
  log.clear();
  EXPECT_EQ(fb.tick(), F);
  EXPECT_EQ(log.events, (Events{"A", "B", "C"}));
}

TEST_F(CompositeTest, FallbackResetsItsIndexOnFailure) {
  auto& a = child("A", {}, F);
  auto& b = child("B", {R}, F);
  auto& c = child("C", {}, F);
  auto& fb = fallback({&a, &b, &c});
  EXPECT_EQ(fb.tick(), R);
  EXPECT_EQ(fb.tick(), F);
  EXPECT_EQ(log.events, (Events{"A", "B", "B", "C"}));
  log.clear();
  EXPECT_EQ(fb.tick(), F);
  EXPECT_EQ(log.events, (Events{"A", "B", "C"}));
}

TEST_F(CompositeTest, HaltingARunningFallbackResetsItsIndex) {
  auto& a = child("A", {}, F);
  auto& b = child("B", {R}, F);
  auto& fb = fallback({&a, &b});
  EXPECT_EQ(fb.tick(), R);
  fb.halt();
  EXPECT_EQ(fb.tick(), F);
  EXPECT_EQ(log.events, (Events{"A", "B", "~B", "A", "B"}));
}

// ---------------------------------------------------------------- nesting

TEST_F(CompositeTest, AReactiveParentResetsARunningMemoryChildItNoLongerReaches) {
  // ReactiveFallback(A, Sequence(B, C)): C runs; then A runs, which halts the Sequence; when
  // A fails again the Sequence starts afresh at B.
  auto& a = child("A", {F, R, F});
  auto& b = child("B");
  auto& c = child("C", {R}, S);
  auto& seq = sequence({&b, &c});
  auto& root = reactiveFallback({&a, &seq});
  EXPECT_EQ(root.tick(), R);
  EXPECT_EQ(root.tick(), R);
  EXPECT_FALSE(seq.running());
  EXPECT_EQ(root.tick(), S);
  EXPECT_EQ(log.events, (Events{"A", "B", "C", "A", "~C", "A", "B", "C"}));
}

TEST_F(CompositeTest, HaltReachesRunningDescendantsOnly) {
  auto& a = child("A");
  auto& b = child("B", {R});
  auto& c = child("C");
  auto& inner = reactiveSequence({&a, &b});
  auto& root = reactiveSequence({&inner, &c});
  EXPECT_EQ(root.tick(), R);
  root.halt();
  EXPECT_EQ(log.events, (Events{"A", "B", "~B"}));
  EXPECT_FALSE(root.running());
  EXPECT_FALSE(inner.running());
  root.halt();  // a second halt finds nothing running
  EXPECT_EQ(b.halts(), 1);
}

TEST_F(CompositeTest, HaltingANodeThatIsNotRunningDoesNotCallItsHalt) {
  auto& a = child("A", {S});
  a.halt();
  EXPECT_EQ(a.halts(), 0);
  EXPECT_EQ(a.tick(), S);
  a.halt();
  EXPECT_EQ(a.halts(), 0);
  a.then({R});
  EXPECT_EQ(a.tick(), R);
  a.halt();
  EXPECT_EQ(a.halts(), 1);
  EXPECT_FALSE(a.running());
}

}  // namespace
}  // namespace swarmbt
