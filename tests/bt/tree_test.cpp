// bt::Tree: ownership, tick = beginTick + root tick (SPEC §4), halt, and halting leaving the
// blackboard alone (SPEC §2).
#include "bt/tree.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "bt/composite.h"
#include "bt/decorators.h"

namespace swarmbt {
namespace {

using bt::Status;
using bt::Vec2;

std::vector<bt::EntrySpec> schema() {
  bt::EntrySpec reset{"p", bt::ValueType::Scalar, bt::Access::ReadWrite, true, true, -1.0, {}, ""};
  bt::EntrySpec kept{"s", bt::ValueType::Scalar, bt::Access::ReadWrite, false, false, -1.0, {}, ""};
  bt::EntrySpec vec{"v", bt::ValueType::Vector, bt::Access::ReadWrite, true, true, 0.0, {1, 2}, ""};
  return {reset, kept, vec};
}

/// Records what it reads when ticked, then writes `value` to both of its outputs and returns
/// `result`.
class Probe final : public bt::Node {
 public:
  Probe(bt::ScalarIn inP, bt::ScalarIn inS, bt::ScalarOut outP, bt::ScalarOut outS, Status result)
      : inP_(inP), inS_(inS), outP_(outP), outS_(outS), result_(result) {}
  std::vector<double> seenP, seenS;
  std::vector<bool> accepted;
  double value = 5.0;

 protected:
  Status onTick() override {
    seenP.push_back(inP_.get());
    seenS.push_back(inS_.get());
    accepted.push_back(outP_.write(value));
    outS_.write(value);
    value += 1.0;
    return result_;
  }

 private:
  bt::ScalarIn inP_, inS_;
  bt::ScalarOut outP_, outS_;
  Status result_;
};

TEST(TreeTest, TickResetsThePerTickEntriesThenTicksTheRoot) {
  bt::Tree tree(schema(), 1);
  auto& bb = tree.blackboard();
  auto& probe = tree.make<Probe>(bb.scalarIn(0), bb.scalarIn(1), bb.scalarOut(0), bb.scalarOut(1), Status::Success);
  tree.setRoot(probe);
  EXPECT_EQ(tree.size(), 1u);
  EXPECT_EQ(&tree.root(), &probe);
  bb.vector(2) = {9, 9};
  EXPECT_EQ(tree.tick(), Status::Success);
  EXPECT_EQ(bb.vector(2), (Vec2{1, 2}));  // reset by the tick
  EXPECT_EQ(tree.tick(), Status::Success);
  EXPECT_EQ(tree.tick(), Status::Success);
  // p is reset to its initial value -1 before every tick; s keeps the last write.
  EXPECT_EQ(probe.seenP, (std::vector<double>{-1, -1, -1}));
  EXPECT_EQ(probe.seenS, (std::vector<double>{-1, 5, 6}));
  // The once-per-tick flag is cleared at every tick, so the first write of a tick is taken.
  EXPECT_EQ(probe.accepted, (std::vector<bool>{true, true, true}));
  EXPECT_EQ(bb.scalar(0), 7.0);
  EXPECT_EQ(bb.scalar(1), 7.0);
}

TEST(TreeTest, HaltingTheTreeHaltsRunningNodesAndLeavesTheBlackboard) {
  bt::Tree tree(schema(), 1);
  auto& bb = tree.blackboard();
  auto& probe = tree.make<Probe>(bb.scalarIn(0), bb.scalarIn(1), bb.scalarOut(0), bb.scalarOut(1), Status::Running);
  auto& seq = tree.make<bt::Composite>(Status::Failure, bt::Composite::Memory::Resume);
  auto& rep = tree.make<bt::Repeat>(2);
  rep.addChild(&probe);
  seq.addChild(&rep);
  tree.setRoot(seq);
  EXPECT_EQ(tree.size(), 3u);
  EXPECT_EQ(tree.tick(), Status::Running);
  EXPECT_TRUE(probe.running());
  const double p = bb.scalar(0), s = bb.scalar(1);
  const Vec2 v = bb.vector(2);
  tree.halt();
  EXPECT_FALSE(seq.running());
  EXPECT_FALSE(rep.running());
  EXPECT_FALSE(probe.running());
  EXPECT_EQ(bb.scalar(0), p);
  EXPECT_EQ(bb.scalar(1), s);
  EXPECT_EQ(bb.vector(2), v);
  EXPECT_EQ(bb.onceWritten(), true);  // halting does not touch the once-per-tick flag either
}

TEST(TreeTest, OwnsAdoptedAndMadeNodesAndItsSeededGenerator) {
  bt::Tree tree(schema(), 42);
  auto& root = tree.adopt(std::make_unique<bt::StatusMapper>(bt::StatusMapper::Mode::Invert));
  auto& bb = tree.blackboard();
  auto& probe = tree.make<Probe>(bb.scalarIn(0), bb.scalarIn(1), bb.scalarOut(0), bb.scalarOut(1), Status::Success);
  root.addChild(&probe);
  tree.setRoot(root);
  EXPECT_EQ(tree.size(), 2u);
  EXPECT_EQ(&tree.root(), &root);
  EXPECT_EQ(tree.tick(), Status::Failure);
  EXPECT_EQ(probe.seenP.size(), 1u);
  bt::Rng replica(42);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(tree.rng().next(), replica.next());
}

/// Counts its destructions; always SUCCESS.
class Counted final : public bt::Node {
 public:
  explicit Counted(int& destroyed) : destroyed_(destroyed) {}
  ~Counted() override { ++destroyed_; }

 protected:
  Status onTick() override { return Status::Success; }

 private:
  int& destroyed_;
};

// Issue 14: the nodes a tree makes live in its arena. A tree far bigger than the arena's first
// block still builds and ticks (the arena grows), and every node made is destroyed with the
// tree, adopted ones too.
TEST(TreeTest, MakesItsNodesInAnArenaThatGrowsAndDestroysThemWithTheTree) {
  int destroyed = 0;
  {
    bt::Tree tree(std::make_shared<const bt::BlackboardLayout>(schema()), 1, 64);
    auto& root = tree.make<bt::Composite>(Status::Failure, bt::Composite::Memory::Reactive);
    root.reserveChildren(200);
    for (int i = 0; i < 199; ++i) root.addChild(&tree.make<Counted>(destroyed));
    root.addChild(&tree.adopt(std::make_unique<Counted>(destroyed)));
    tree.setRoot(root);
    EXPECT_EQ(tree.size(), 201u);
    ASSERT_EQ(root.children().size(), 200u);
    EXPECT_EQ(tree.tick(), Status::Success);
    EXPECT_EQ(tree.blackboard().scalar(0), -1.0);  // the values, made before the nodes, are intact
    EXPECT_EQ(tree.blackboard().vector(2), (Vec2{1, 2}));
    EXPECT_EQ(destroyed, 0);
  }
  EXPECT_EQ(destroyed, 200);
}

// A child list added to without reserving grows in the arena and keeps its order.
TEST(TreeTest, ChildListsGrowInTheArenaInOrder) {
  int destroyed = 0;
  bt::Tree tree(schema(), 1);
  auto& root = tree.make<bt::Composite>(Status::Success, bt::Composite::Memory::Reactive);
  std::vector<bt::Node*> kids;
  for (int i = 0; i < 40; ++i) {
    kids.push_back(&tree.make<Counted>(destroyed));
    root.addChild(kids.back());
  }
  EXPECT_EQ(std::vector<bt::Node*>(root.children().begin(), root.children().end()), kids);
}

}  // namespace
}  // namespace swarmbt
