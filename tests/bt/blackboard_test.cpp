// The typed blackboard (SPEC §4): schema, lookup, slots, per-tick resets, the once-per-tick
// write group and non-finite writes.
#include "bt/blackboard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace swarmbt {
namespace {

using bt::Access;
using bt::Blackboard;
using bt::EntrySpec;
using bt::ValueType;
using bt::Vec2;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

EntrySpec scalar(const char* name, double initial, Access access = Access::Read, bool reset = false,
                 bool once = false) {
  EntrySpec e;
  e.name = name;
  e.type = ValueType::Scalar;
  e.access = access;
  e.resetEachTick = reset;
  e.oncePerTick = once;
  e.initialScalar = initial;
  return e;
}
EntrySpec vector(const char* name, Vec2 initial, Access access = Access::Read, bool reset = false,
                 bool once = false) {
  EntrySpec e;
  e.name = name;
  e.type = ValueType::Vector;
  e.access = access;
  e.resetEachTick = reset;
  e.oncePerTick = once;
  e.initialVector = initial;
  return e;
}

// Interleaved scalars and vectors, so that a mix-up of the two slot arrays shows.
std::vector<EntrySpec> testSchema() {
  return {
      scalar("a", 1.5),                                          // 0
      vector("u", {2, 3}),                                       // 1
      scalar("p", 7, Access::ReadWrite, true, true),             // 2: once-per-tick, reset
      vector("w", {-1, 4}, Access::ReadWrite, true, true),       // 3: once-per-tick, reset
      scalar("s", -2, Access::ReadWrite),                        // 4: free scratch
      vector("v", {0.5, 0.25}, Access::ReadWrite),               // 5: free scratch
  };
}

TEST(BlackboardTest, KeepsTheSchemaInOrderAndFindsEntriesByName) {
  Blackboard bb(testSchema());
  ASSERT_EQ(bb.schema().size(), 6u);
  EXPECT_EQ(bb.find("a"), 0u);
  EXPECT_EQ(bb.find("u"), 1u);
  EXPECT_EQ(bb.find("w"), 3u);
  EXPECT_EQ(bb.find("v"), 5u);
  EXPECT_EQ(bb.find("missing"), std::nullopt);
  EXPECT_EQ(bb.find(""), std::nullopt);
  EXPECT_EQ(bb.find("{a}"), std::nullopt);  // names are stored without braces
  EXPECT_EQ(bb.spec(3).name, "w");
  EXPECT_EQ(bb.spec(3).type, ValueType::Vector);
  EXPECT_EQ(bb.spec(4).access, Access::ReadWrite);
}

TEST(BlackboardTest, StartsWithTheInitialValues) {
  Blackboard bb(testSchema());
  EXPECT_EQ(bb.scalar(0), 1.5);
  EXPECT_EQ(bb.vector(1), (Vec2{2, 3}));
  EXPECT_EQ(bb.scalar(2), 7.0);
  EXPECT_EQ(bb.vector(3), (Vec2{-1, 4}));
  EXPECT_EQ(bb.scalar(4), -2.0);
  EXPECT_EQ(bb.vector(5), (Vec2{0.5, 0.25}));
  EXPECT_FALSE(bb.onceWritten());
}

TEST(BlackboardTest, SlotsReadAndWriteTheEntryTheyWereResolvedFor) {
  Blackboard bb(testSchema());
  const bt::ScalarIn a = bb.scalarIn(0);
  const bt::VectorIn u = bb.vectorIn(1);
  const bt::ScalarIn s = bb.scalarIn(4);
  bb.scalar(0) = 9.0;
  bb.vector(1) = {5, 6};
  EXPECT_EQ(a.get(), 9.0);
  EXPECT_EQ(u.get(), (Vec2{5, 6}));
  EXPECT_TRUE(bb.scalarOut(4).write(11.0));
  EXPECT_TRUE(bb.vectorOut(5).write({1, 2}));
  EXPECT_EQ(s.get(), 11.0);
  EXPECT_EQ(bb.scalar(4), 11.0);
  EXPECT_EQ(bb.vector(5), (Vec2{1, 2}));
  // Other entries are untouched.
  EXPECT_EQ(bb.scalar(2), 7.0);
  EXPECT_EQ(bb.vector(3), (Vec2{-1, 4}));
  // A slot is a fixed address.
  EXPECT_EQ(bb.scalarIn(0).value, a.value);
  EXPECT_EQ(bb.scalarOut(4).value, bb.scalarIn(4).value);
  EXPECT_EQ(bb.vectorOut(5).value, bb.vectorIn(5).value);
}

TEST(BlackboardTest, OnlyTheOncePerTickEntriesGetAGuard) {
  Blackboard bb(testSchema());
  EXPECT_NE(bb.scalarOut(2).guard, nullptr);
  EXPECT_NE(bb.vectorOut(3).guard, nullptr);
  EXPECT_EQ(bb.scalarOut(2).guard, bb.vectorOut(3).guard);  // one group
  EXPECT_EQ(bb.scalarOut(4).guard, nullptr);
  EXPECT_EQ(bb.vectorOut(5).guard, nullptr);
}

TEST(BlackboardTest, BeginTickResetsOnlyTheEntriesMarkedSo) {
  Blackboard bb(testSchema());
  bb.scalar(0) = 100;
  bb.vector(1) = {100, 100};
  bb.scalar(2) = 100;
  bb.vector(3) = {100, 100};
  bb.scalar(4) = 100;
  bb.vector(5) = {100, 100};
  bb.beginTick();
  EXPECT_EQ(bb.scalar(0), 100.0);
  EXPECT_EQ(bb.vector(1), (Vec2{100, 100}));
  EXPECT_EQ(bb.scalar(2), 7.0);
  EXPECT_EQ(bb.vector(3), (Vec2{-1, 4}));
  EXPECT_EQ(bb.scalar(4), 100.0);
  EXPECT_EQ(bb.vector(5), (Vec2{100, 100}));
}

TEST(BlackboardTest, TheOncePerTickGroupTakesOneWriteATick) {
  Blackboard bb(testSchema());
  bb.beginTick();
  const bt::ScalarOut p = bb.scalarOut(2);
  const bt::VectorOut w = bb.vectorOut(3);
  EXPECT_FALSE(p.refused());
  EXPECT_FALSE(w.refused());
  EXPECT_TRUE(p.write(3.0));
  EXPECT_TRUE(bb.onceWritten());
  EXPECT_TRUE(p.refused());
  EXPECT_TRUE(w.refused());
  // A second write, to the same entry or to the other one of the group, is refused and
  // leaves the value.
  EXPECT_FALSE(p.write(4.0));
  EXPECT_FALSE(w.write({8, 8}));
  EXPECT_EQ(bb.scalar(2), 3.0);
  EXPECT_EQ(bb.vector(3), (Vec2{-1, 4}));
  // Entries outside the group are never refused.
  EXPECT_TRUE(bb.scalarOut(4).write(1.0));
  EXPECT_TRUE(bb.scalarOut(4).write(2.0));
  EXPECT_TRUE(bb.vectorOut(5).write({3, 3}));
  EXPECT_EQ(bb.scalar(4), 2.0);
  EXPECT_EQ(bb.vector(5), (Vec2{3, 3}));
  // The next tick takes a write again.
  bb.beginTick();
  EXPECT_FALSE(bb.onceWritten());
  EXPECT_FALSE(w.refused());
  EXPECT_TRUE(w.write({8, 8}));
  EXPECT_EQ(bb.vector(3), (Vec2{8, 8}));
  EXPECT_FALSE(p.write(5.0));
  EXPECT_EQ(bb.scalar(2), 7.0);  // reset at beginTick, then left alone
}

TEST(BlackboardTest, NonFiniteWritesBecomeZero) {
  Blackboard bb(testSchema());
  const bt::ScalarOut s = bb.scalarOut(4);
  const bt::VectorOut v = bb.vectorOut(5);
  for (double bad : {kNaN, kInf, -kInf}) {
    bb.scalar(4) = 1.0;
    EXPECT_TRUE(s.write(bad));
    EXPECT_EQ(bb.scalar(4), 0.0);
    EXPECT_FALSE(std::signbit(bb.scalar(4)));
    bb.vector(5) = {1, 1};
    EXPECT_TRUE(v.write({bad, 2.0}));
    EXPECT_EQ(bb.vector(5), (Vec2{0, 0}));
    bb.vector(5) = {1, 1};
    EXPECT_TRUE(v.write({2.0, bad}));
    EXPECT_EQ(bb.vector(5), (Vec2{0, 0}));
  }
  // Large but finite values are kept.
  EXPECT_TRUE(s.write(1e308));
  EXPECT_EQ(bb.scalar(4), 1e308);
}

TEST(BlackboardTest, ANonFiniteWriteToTheGroupCountsAsItsWrite) {
  Blackboard bb(testSchema());
  bb.beginTick();
  EXPECT_TRUE(bb.vectorOut(3).write({kNaN, 0}));
  EXPECT_EQ(bb.vector(3), (Vec2{0, 0}));
  EXPECT_FALSE(bb.scalarOut(2).write(1.0));
}

}  // namespace
}  // namespace swarmbt

namespace swarmbt {
namespace {

// Issue 14: blackboards of one schema share its layout (names, slots, resets) and keep their
// values apart; the layout's reset list is what beginTick restores.
TEST(BlackboardLayoutTest, IsSharedByItsBlackboardsWhoseValuesStayApart) {
  const auto layout = std::make_shared<const bt::BlackboardLayout>(testSchema());
  EXPECT_EQ(layout->scalarCount(), 3u);
  EXPECT_EQ(layout->vectorCount(), 3u);
  EXPECT_EQ(layout->slot(0), 0u);  // a
  EXPECT_EQ(layout->slot(1), 0u);  // u
  EXPECT_EQ(layout->slot(4), 2u);  // s
  EXPECT_EQ(layout->slot(5), 2u);  // v
  ASSERT_EQ(layout->scalarResets().size(), 1u);
  EXPECT_EQ(layout->scalarResets()[0].slot, 1u);
  EXPECT_EQ(layout->scalarResets()[0].initial, 7.0);
  ASSERT_EQ(layout->vectorResets().size(), 1u);
  EXPECT_EQ(layout->vectorResets()[0].slot, 1u);
  EXPECT_EQ(layout->vectorResets()[0].initial, (Vec2{-1, 4}));

  Blackboard first(layout), second(layout);
  EXPECT_EQ(&first.schema(), &second.schema());
  EXPECT_EQ(&first.schema(), &layout->schema());
  first.scalar(4) = 11;
  first.vector(3) = {8, 9};
  first.scalarOut(2).write(3);
  EXPECT_EQ(second.scalar(4), -2.0);
  EXPECT_EQ(second.vector(3), (Vec2{-1, 4}));
  EXPECT_FALSE(second.onceWritten());
  EXPECT_TRUE(first.onceWritten());
  first.beginTick();
  EXPECT_EQ(first.scalar(2), 7.0);
  EXPECT_EQ(first.vector(3), (Vec2{-1, 4}));
  EXPECT_EQ(first.scalar(4), 11.0);  // not reset
}

}  // namespace
}  // namespace swarmbt
