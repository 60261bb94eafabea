// The robot blackboard of SPEC §4 / Table 7.4: the 15 entries in RobotEntry order with their
// types, access, per-tick resets and initial values.
#include "nodes/robot_blackboard.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bt/blackboard.h"
#include "nodes/robot_io.h"

namespace swarmbt {
namespace {

using bt::Access;
using bt::ValueType;
using bt::Vec2;
using namespace nodes;  // RobotEntry

struct Row {
  RobotEntry entry;
  const char* name;
  ValueType type;
  Access access;
  bool perTick;  // reset each tick and in the once-per-tick group
  double scalar;
  Vec2 vector;
};

const Row kRows[] = {
    {kVprox, "vprox", ValueType::Vector, Access::Read, false, 0, {0, 0}},
    {kVattr, "vattr", ValueType::Vector, Access::Read, false, 0, {1, 0}},
    {kVrecr, "vrecr", ValueType::Vector, Access::Read, false, 0, {1, 0}},
    {kVhome, "vhome", ValueType::Vector, Access::Read, false, 0, {1, 0}},
    {kVlift, "vlift", ValueType::Vector, Access::Read, false, 0, {1, 0}},
    {kSn, "sn", ValueType::Scalar, Access::Read, false, 0, {}},
    {kSr, "sr", ValueType::Scalar, Access::Read, false, 0, {}},
    {kSp, "sp", ValueType::Scalar, Access::Read, false, 0, {}},
    {kSg, "sg", ValueType::Scalar, Access::Read, false, 0, {}},
    {kPvote, "pvote", ValueType::Scalar, Access::ReadWrite, true, 0, {}},
    {kVvote, "vvote", ValueType::Vector, Access::ReadWrite, true, 0, {0, 0}},
    {kSzero, "szero", ValueType::Scalar, Access::Read, false, 0, {}},
    {kVzero, "vzero", ValueType::Vector, Access::Read, false, 0, {0, 0}},
    {kSscr, "sscr", ValueType::Scalar, Access::ReadWrite, false, 0, {}},
    {kVscr, "vscr", ValueType::Vector, Access::ReadWrite, false, 0, {0, 0}},
};

TEST(RobotBlackboardTest, HasTheFifteenEntriesInRobotEntryOrder) {
  const auto& schema = robotBlackboardSchema();
  ASSERT_EQ(schema.size(), 15u);
  ASSERT_EQ(static_cast<std::size_t>(kRobotEntryCount), 15u);
  for (const Row& r : kRows) {
    SCOPED_TRACE(r.name);
    const bt::EntrySpec& e = schema[r.entry];
    EXPECT_EQ(e.name, r.name);
    EXPECT_EQ(e.type, r.type);
    EXPECT_EQ(e.access, r.access);
    EXPECT_EQ(e.resetEachTick, r.perTick);
    EXPECT_EQ(e.oncePerTick, r.perTick);
    EXPECT_FALSE(e.description.empty());
    if (r.type == ValueType::Scalar)
      EXPECT_EQ(e.initialScalar, r.scalar);
    else
      EXPECT_EQ(e.initialVector, r.vector);
  }
}

TEST(RobotBlackboardTest, ABlackboardMadeFromItStartsAtTheInitialValuesAndFindsEveryName) {
  bt::Blackboard bb(robotBlackboardSchema());
  for (const Row& r : kRows) {
    SCOPED_TRACE(r.name);
    EXPECT_EQ(bb.find(r.name), static_cast<std::size_t>(r.entry));
    if (r.type == ValueType::Scalar)
      EXPECT_EQ(bb.scalar(r.entry), r.scalar);
    else
      EXPECT_EQ(bb.vector(r.entry), r.vector);
  }
}

TEST(RobotBlackboardTest, OnlyTheVotesAreGuardedAndReset) {
  bt::Blackboard bb(robotBlackboardSchema());
  bb.scalar(kPvote) = 1;
  bb.vector(kVvote) = {1, 1};
  bb.scalar(kSscr) = 2;
  bb.vector(kVscr) = {2, 2};
  bb.vector(kVprox) = {3, 3};
  bb.scalar(kSn) = 4;
  bb.beginTick();
  EXPECT_EQ(bb.scalar(kPvote), 0.0);
  EXPECT_EQ(bb.vector(kVvote), (Vec2{0, 0}));
  EXPECT_EQ(bb.scalar(kSscr), 2.0);
  EXPECT_EQ(bb.vector(kVscr), (Vec2{2, 2}));
  EXPECT_EQ(bb.vector(kVprox), (Vec2{3, 3}));
  EXPECT_EQ(bb.scalar(kSn), 4.0);
  EXPECT_NE(bb.scalarOut(kPvote).guard, nullptr);
  EXPECT_NE(bb.vectorOut(kVvote).guard, nullptr);
  EXPECT_EQ(bb.scalarOut(kSscr).guard, nullptr);
  EXPECT_EQ(bb.vectorOut(kVscr).guard, nullptr);
}

TEST(RobotBlackboardTest, SetInputsWritesEverySensorEntry) {
  bt::Blackboard bb(robotBlackboardSchema());
  RobotInputs in;
  in.vprox = {0.1, 0.2};
  in.vattr = {0.3, 0.4};
  in.vrecr = {0.5, 0.6};
  in.vhome = {0.7, 0.8};
  in.vlift = {0.9, 1.0};
  in.sn = 3;
  in.sr = 2;
  in.sp = 1;
  in.sg = 0.625;
  setInputs(bb, in);
  EXPECT_EQ(bb.vector(kVprox), in.vprox);
  EXPECT_EQ(bb.vector(kVattr), in.vattr);
  EXPECT_EQ(bb.vector(kVrecr), in.vrecr);
  EXPECT_EQ(bb.vector(kVhome), in.vhome);
  EXPECT_EQ(bb.vector(kVlift), in.vlift);
  EXPECT_EQ(bb.scalar(kSn), 3.0);
  EXPECT_EQ(bb.scalar(kSr), 2.0);
  EXPECT_EQ(bb.scalar(kSp), 1.0);
  EXPECT_EQ(bb.scalar(kSg), 0.625);
}

}  // namespace
}  // namespace swarmbt
