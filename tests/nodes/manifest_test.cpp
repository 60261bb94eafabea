// The node manifest: every node of SPEC §2 and §5 with its kind, arity, argument types and
// names; lookup by compact name and by the BehaviorTree.CPP alias; factories that build
// working nodes.
#include "nodes/manifest.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "bt/decorators.h"
#include "tests/bt/scripted_node.h"
#include "tests/nodes/node_fixture.h"

namespace swarmbt {
namespace {

using bt::Status;
using nodes::ArgType;
using nodes::NodeKind;
using nodes::NodeSpec;

struct Expected {
  std::string name;
  NodeKind kind;
  std::vector<std::pair<std::string, ArgType>> args;  // symbol, type
  int minChildren, maxChildren;
  bool builtin;
  std::string grootName;
};

const std::vector<Expected>& expectedManifest() {
  using A = ArgType;
  static const std::vector<Expected> e{
      {"ReactiveSequence", NodeKind::Control, {}, 1, -1, true, "ReactiveSequence"},
      {"ReactiveFallback", NodeKind::Control, {}, 1, -1, true, "ReactiveFallback"},
      {"Sequence", NodeKind::Control, {}, 1, -1, true, "Sequence"},
      {"Fallback", NodeKind::Control, {}, 1, -1, true, "Fallback"},
      {"Inverter", NodeKind::Decorator, {}, 1, 1, true, "Inverter"},
      {"ForceSuccess", NodeKind::Decorator, {}, 1, 1, true, "ForceSuccess"},
      {"ForceFailure", NodeKind::Decorator, {}, 1, 1, true, "ForceFailure"},
      {"Repeat", NodeKind::Decorator, {{"n", A::N100}}, 1, 1, false, "Repeati"},
      {"Movcs", NodeKind::Action, {{"d", A::ScalarWrite}, {"i", A::I8}}, 0, 0, false, "Movcs"},
      {"Movcv", NodeKind::Action, {{"d", A::VectorWrite}, {"i", A::Angle8}}, 0, 0, false, "Movcv"},
      {"Movpv", NodeKind::Action, {{"d", A::VectorWrite}, {"s1", A::VectorRead}, {"i", A::Angle8}}, 0, 0, false,
       "Movpv"},
      {"Mulas", NodeKind::Action,
       {{"d", A::ScalarWrite}, {"s1", A::ScalarRead}, {"f", A::F32}, {"s2", A::ScalarRead}}, 0, 0, false, "Mulas"},
      {"Mulav", NodeKind::Action,
       {{"d", A::VectorWrite}, {"s1", A::VectorRead}, {"f", A::F32}, {"s2", A::VectorRead}}, 0, 0, false, "Mulav"},
      {"Rotav", NodeKind::Action,
       {{"d", A::VectorWrite}, {"s1", A::VectorRead}, {"i", A::Angle8}, {"s2", A::VectorRead}}, 0, 0, false, "Rotav"},
      {"Ifprob", NodeKind::Condition, {{"s1", A::ScalarRead}, {"k", A::Fx53}, {"l", A::Fx53}}, 0, 0, false, "Ifprob"},
      {"Ifsect", NodeKind::Condition, {{"s1", A::VectorRead}, {"i", A::Angle8}, {"j", A::I8}}, 0, 0, false, "Ifsect"},
      {"AlwaysSuccess", NodeKind::Condition, {}, 0, 0, true, "AlwaysSuccess"},
      {"AlwaysFailure", NodeKind::Condition, {}, 0, 0, true, "AlwaysFailure"},
  };
  return e;
}

TEST(ManifestTest, HoldsExactlyTheNodesOfTheSpec) {
  std::set<std::string> expected, actual;
  for (const Expected& e : expectedManifest()) expected.insert(e.name);
  for (const NodeSpec& n : nodes::manifest()) EXPECT_TRUE(actual.insert(std::string(n.name)).second) << n.name;
  EXPECT_EQ(actual, expected);
}

TEST(ManifestTest, EveryNodeHasItsKindArityArgumentsAndNames) {
  for (const Expected& e : expectedManifest()) {
    SCOPED_TRACE(e.name);
    const NodeSpec* n = nodes::findNode(e.name);
    ASSERT_NE(n, nullptr);
    EXPECT_EQ(n->name, e.name);
    EXPECT_EQ(n->kind, e.kind);
    EXPECT_EQ(n->min_children, e.minChildren);
    EXPECT_EQ(n->max_children, e.maxChildren);
    EXPECT_EQ(n->leaf(), e.maxChildren == 0);
    EXPECT_EQ(n->builtin, e.builtin);
    EXPECT_EQ(n->groot_name, e.grootName);
    EXPECT_NE(n->make, nullptr);
    EXPECT_FALSE(n->description.empty());
    ASSERT_EQ(n->args.size(), e.args.size());
    for (std::size_t i = 0; i < e.args.size(); ++i) {
      EXPECT_EQ(n->args[i].symbol, e.args[i].first) << "arg" << i;
      EXPECT_EQ(n->args[i].type, e.args[i].second) << "arg" << i;
    }
  }
}

TEST(ManifestTest, FindsRepeatByItsBehaviorTreeCppAlias) {
  const NodeSpec* repeat = nodes::findNode("Repeat");
  ASSERT_NE(repeat, nullptr);
  EXPECT_EQ(nodes::findNode("Repeati"), repeat);
  EXPECT_EQ(nodes::findNode("repeat"), nullptr);  // names are case-sensitive
  EXPECT_EQ(nodes::findNode("Parallel"), nullptr);
  EXPECT_EQ(nodes::findNode("Exploration"), nullptr);  // a behaviour, not a primitive node
  EXPECT_EQ(nodes::findNode(""), nullptr);
}

TEST(ManifestTest, KindNames) {
  EXPECT_EQ(nodes::toString(NodeKind::Action), "Action");
  EXPECT_EQ(nodes::toString(NodeKind::Condition), "Condition");
  EXPECT_EQ(nodes::toString(NodeKind::Control), "Control");
  EXPECT_EQ(nodes::toString(NodeKind::Decorator), "Decorator");
}

// ---------------------------------------------------------------- factories of control nodes

class ControlFactoryTest : public ::testing::Test {
 protected:
  bt::Node& make(const char* name, std::vector<nodes::Arg> args = {}) {
    return nodes::findNode(name)->make(nodes::BuildContext{args, tree_});
  }
  test_support::ScriptedNode& child(const char* name, std::initializer_list<Status> script, Status rest) {
    kids_.push_back(std::make_unique<test_support::ScriptedNode>(name, log, script, rest));
    return *kids_.back();
  }
  test_support::EventLog log;

 private:
  std::vector<std::unique_ptr<test_support::ScriptedNode>> kids_;  // before tree_: outlive its nodes
  bt::Tree tree_{std::vector<bt::EntrySpec>{}, 1};
};

constexpr Status S = Status::Success;
constexpr Status F = Status::Failure;
constexpr Status R = Status::Running;

TEST_F(ControlFactoryTest, SequencesAndFallbacksHaveTheirSemantics) {
  // Children: A {S, S}, B {R, F}: the four control nodes differ on the second tick.
  struct Case {
    const char* name;
    Status first, second;
    std::vector<std::string> events;
  };
  const Case cases[] = {
      {"ReactiveSequence", R, F, {"A", "B", "A", "B"}},
      {"Sequence", R, F, {"A", "B", "B"}},
      {"ReactiveFallback", S, S, {"A", "A"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    log.clear();
    bt::Node& n = make(c.name);
    n.addChild(&child("A", {S, S}, S));
    n.addChild(&child("B", {R, F}, S));
    EXPECT_EQ(n.tick(), c.first);
    EXPECT_EQ(n.tick(), c.second);
    EXPECT_EQ(log.events, c.events);
  }
  // Fallback: A {F, F}, B {R, F}: resumes at B, then all failed.
  log.clear();
  bt::Node& fb = make("Fallback");
  fb.addChild(&child("A", {F, F}, F));
  fb.addChild(&child("B", {R, F}, F));
  EXPECT_EQ(fb.tick(), R);
  EXPECT_EQ(fb.tick(), F);
  EXPECT_EQ(log.events, (std::vector<std::string>{"A", "B", "B"}));
}

TEST_F(ControlFactoryTest, DecoratorsHaveTheirSemantics) {
  for (const auto& [name, onS, onF] : std::vector<std::tuple<const char*, Status, Status>>{
           {"Inverter", F, S}, {"ForceSuccess", S, S}, {"ForceFailure", F, F}}) {
    SCOPED_TRACE(name);
    bt::Node& d = make(name);
    d.addChild(&child("A", {S, F, R}, S));
    EXPECT_EQ(d.tick(), onS);
    EXPECT_EQ(d.tick(), onF);
    EXPECT_EQ(d.tick(), R);
  }
  bt::Node& rep = make("Repeati", {3.0});
  ASSERT_NE(dynamic_cast<bt::Repeat*>(&rep), nullptr);
  EXPECT_EQ(dynamic_cast<bt::Repeat*>(&rep)->cycles(), 3);
  rep.addChild(&child("A", {}, S));
  EXPECT_EQ(rep.tick(), R);
  EXPECT_EQ(rep.tick(), R);
  EXPECT_EQ(rep.tick(), S);
}

TEST(ExecutionFactoryTest, EveryLeafFactoryBuildsANodeThatTicks) {
  // One well-typed set of arguments per leaf; each node must tick without RUNNING on a fresh
  // blackboard (no write has been made yet in the tick).
  const std::vector<std::pair<const char*, std::vector<std::string>>> leaves{
      {"Movcs", {"{sscr}", "1"}},
      {"Movcv", {"{vscr}", "1"}},
      {"Movpv", {"{vscr}", "{vattr}", "1"}},
      {"Mulas", {"{sscr}", "{sn}", "1", "{sr}"}},
      {"Mulav", {"{vscr}", "{vattr}", "1", "{vrecr}"}},
      {"Rotav", {"{vscr}", "{vhome}", "1", "{vlift}"}},
      {"Ifprob", {"{sp}", "0", "0"}},
      {"Ifsect", {"{vprox}", "0", "0"}},
      {"AlwaysSuccess", {}},
      {"AlwaysFailure", {}},
  };
  std::set<std::string> covered;
  for (const auto& [name, args] : leaves) {
    SCOPED_TRACE(name);
    test_support::RobotTree t;
    t.root(name, args);
    EXPECT_NE(t.tick(), Status::Running);
    covered.insert(name);
  }
  for (const NodeSpec& n : nodes::manifest()) {
    if (n.leaf()) {
      EXPECT_TRUE(covered.count(std::string(n.name))) << n.name;
    }
  }
}

}  // namespace
}  // namespace swarmbt
