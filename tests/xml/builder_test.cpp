// Building executable trees from XML (xml/builder.h): SubTrees and behaviours inlined, seeds,
// detached elements; the node count and depth that `swarmbt check` prints; element paths.
#include "xml/builder.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bt/file_io.h"
#include "nodes/robot_blackboard.h"
#include "tests/xml/xml_test_util.h"
#include "xml/element_path.h"

namespace swarmbt {
namespace {

using bt::Status;
using test_support::bareTree;
using test_support::buildGood;
using test_support::expectVec;
using test_support::readGood;
using test_support::shippedLibrary;
using namespace nodes;  // RobotEntry

xml::TreeStats statsOf(const std::string& text) {
  const auto doc = readGood(text);
  return doc ? xml::treeStats(*doc->mainBody()) : xml::TreeStats{-1, -1};
}

TEST(BuilderTest, TreeStatsCountElementsAndEdges) {
  EXPECT_EQ(statsOf(bareTree("<AlwaysSuccess/>")).nodes, 1);
  EXPECT_EQ(statsOf(bareTree("<AlwaysSuccess/>")).depth, 0);
  // A behaviour is one node.
  EXPECT_EQ(statsOf(bareTree("<Exploration/>")).nodes, 1);
  const auto s = statsOf(bareTree("<Sequence><Inverter><Stop/></Inverter><Home/><!-- c --></Sequence>"));
  EXPECT_EQ(s.nodes, 4);
  EXPECT_EQ(s.depth, 2);
  // The expanded Exploration: 6 nodes, depth 2.
  const auto e = statsOf(test_support::expanded(bareTree("<Exploration/>")));
  EXPECT_EQ(e.nodes, 6);
  EXPECT_EQ(e.depth, 2);
}

TEST(BuilderTest, TreeStatsCountASubTreeAsTheTreeItNames) {
  const std::string text = R"(<root main_tree_to_execute="A">
  <BehaviorTree ID="A">
    <Sequence>
      <SubTree ID="B"/>
      <SubTree ID="B"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="B">
    <Inverter>
      <Stop/>
    </Inverter>
  </BehaviorTree>
</root>)";
  const auto s = statsOf(text);
  EXPECT_EQ(s.nodes, 5);  // Sequence + 2 x (Inverter, Stop)
  EXPECT_EQ(s.depth, 2);
}

TEST(BuilderTest, BuildsTheExplorationTreeOfTheExamples) {
  const auto text = bt::readTextFile(std::string(SWARMBT_SOURCE_DIR) + "/examples/trees/exploration.xml");
  ASSERT_TRUE(text);
  auto tree = buildGood(*text);
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->size(), 6u);
  EXPECT_EQ(tree->tick(), Status::Success);
  expectVec(tree->blackboard().vector(kVvote), {1, 0});
}

// Issue 14: every built tree's blackboard uses the one shared robot layout (no copy of the
// schema per tree), and two trees' values stay apart.
TEST(BuilderTest, BuiltTreesShareTheRobotBlackboardLayout) {
  auto first = buildGood(bareTree(R"(<Movcs arg0="{sscr}" arg1="5"/>)"));
  auto second = buildGood(bareTree("<Exploration/>"));
  ASSERT_TRUE(first && second);
  EXPECT_EQ(&first->blackboard().schema(), &nodes::robotBlackboardLayout()->schema());
  EXPECT_EQ(&second->blackboard().schema(), &nodes::robotBlackboardLayout()->schema());
  EXPECT_EQ(first->tick(), Status::Success);
  EXPECT_EQ(first->blackboard().scalar(kSscr), 5.0);
  EXPECT_EQ(second->blackboard().scalar(kSscr), 0.0);
}

TEST(BuilderTest, SubTreesAreInlinedAndShareTheRobotsBlackboard) {
  const std::string text = R"(<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <SubTree ID="Scratch"/>
      <Mulav arg0="{vvote}" arg1="{vscr}" arg2="2" arg3="{vhome}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Scratch">
    <Movcv arg0="{vscr}" arg1="64"/>
  </BehaviorTree>
</root>)";
  auto tree = buildGood(text);
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->size(), 3u);
  tree->blackboard().vector(kVhome) = {0.5, 0};
  EXPECT_EQ(tree->tick(), Status::Success);
  expectVec(tree->blackboard().vector(kVscr), {0, 1});
  expectVec(tree->blackboard().vector(kVvote), {1, 1});
}

TEST(BuilderTest, TheSameSeedGivesTheSameDrawsAndAnotherSeedOthers) {
  const std::string text = bareTree("<Exploration/>");
  auto a = buildGood(text, 42), b = buildGood(text, 42), c = buildGood(text, 43);
  ASSERT_TRUE(a && b && c);
  int differ = 0;
  for (int t = 0; t < 20; ++t) {
    for (auto* tree : {a.get(), b.get(), c.get()}) {
      tree->blackboard().vector(kVprox) = bt::Vec2::polar(0.5, 0.1);
      ASSERT_EQ(tree->tick(), Status::Success);
    }
    ASSERT_EQ(a->blackboard().vector(kVvote), b->blackboard().vector(kVvote));
    differ += !(a->blackboard().vector(kVvote) == c->blackboard().vector(kVvote));
  }
  EXPECT_EQ(differ, 20);
}

TEST(BuilderTest, TheOneWriteRuleHoldsInBuiltTrees) {
  // A memory sequence voting twice: RUNNING, and the second vote lands on the next tick.
  auto tree = buildGood(bareTree(R"(<Sequence>
  <Movcv arg0="{vvote}" arg1="64"/>
  <Movcv arg0="{vvote}" arg1="0"/>
</Sequence>)"));
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->tick(), Status::Running);
  expectVec(tree->blackboard().vector(kVvote), {0, 1});
  EXPECT_EQ(tree->tick(), Status::Success);
  expectVec(tree->blackboard().vector(kVvote), {1, 0});
}

TEST(BuilderTest, RepeatFromXmlCountsChildSuccesses) {
  auto tree = buildGood(bareTree(R"(<Repeat arg0="3"><Mulas arg0="{sscr}" arg1="{sscr}" arg2="1" arg3="{sn}"/></Repeat>)"));
  ASSERT_TRUE(tree);
  tree->blackboard().scalar(kSn) = 1;
  EXPECT_EQ(tree->tick(), Status::Running);
  EXPECT_EQ(tree->tick(), Status::Running);
  EXPECT_EQ(tree->tick(), Status::Success);
  EXPECT_EQ(tree->blackboard().scalar(kSscr), 3.0);
  // Explicit Repeati with num_cycles builds the same decorator.
  auto other = buildGood(bareTree(R"(<Decorator ID="Repeati" num_cycles="2"><AlwaysSuccess/></Decorator>)"));
  ASSERT_TRUE(other);
  EXPECT_EQ(other->tick(), Status::Running);
  EXPECT_EQ(other->tick(), Status::Success);
}

TEST(BuilderTest, NameLabelsDoNotChangeExecution) {
  auto tree = buildGood(bareTree(R"(<Inverter name="not"><AlwaysSuccess name="yes"/></Inverter>)"));
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->tick(), Status::Failure);
}

TEST(BuilderTest, BuildsADetachedElementLookingUpSubTreesInItsOwnDocument) {
  const auto doc = readGood(R"(<root main_tree_to_execute="A">
  <BehaviorTree ID="A"><Sequence><SubTree ID="B"/><Stop/></Sequence></BehaviorTree>
  <BehaviorTree ID="B"><Movcs arg0="{sscr}" arg1="-3"/></BehaviorTree>
</root>)");
  ASSERT_TRUE(doc);
  bt::Diagnostics out;
  auto tree = xml::buildTree(*doc->mainBody(), shippedLibrary(), 1, out, "genome");
  ASSERT_TRUE(tree) << bt::formatAll(out);
  EXPECT_EQ(tree->tick(), Status::Success);
  EXPECT_EQ(tree->blackboard().scalar(kSscr), -3.0);
  bt::Diagnostics none;
  EXPECT_TRUE(xml::checkElement(*doc->mainBody(), shippedLibrary(), none, "genome"));
  EXPECT_TRUE(none.empty());
}

TEST(BuilderTest, ElementPathsNameTreesAndIndexSameNamedSiblings) {
  const auto doc = readGood(R"(<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Stop/>
      <Mulav arg0="{vvote}" arg1="{vzero}" arg2="1" arg3="{vzero}"/>
      <Fallback><Stop/></Fallback>
      <Mulav arg0="{vvote}" arg1="{vzero}" arg2="1" arg3="{vzero}"/>
    </Sequence>
  </BehaviorTree>
</root>)");
  ASSERT_TRUE(doc);
  const tinyxml2::XMLElement* seq = doc->mainBody();
  EXPECT_EQ(xml::elementPath(*seq), "/BehaviorTree[Main]/Sequence");
  EXPECT_EQ(xml::elementPath(*seq->FirstChildElement("Stop")), "/BehaviorTree[Main]/Sequence/Stop");
  EXPECT_EQ(xml::elementPath(*seq->FirstChildElement("Mulav")), "/BehaviorTree[Main]/Sequence/Mulav[1]");
  EXPECT_EQ(xml::elementPath(*seq->LastChildElement("Mulav")), "/BehaviorTree[Main]/Sequence/Mulav[2]");
  EXPECT_EQ(xml::elementPath(*seq->FirstChildElement("Fallback")->FirstChildElement()),
            "/BehaviorTree[Main]/Sequence/Fallback/Stop");
  EXPECT_EQ(xml::elementPath(*doc->tree("Main")), "/BehaviorTree[Main]");
  tinyxml2::XMLDocument detached;
  detached.Parse("<Sequence><Stop/><Stop/></Sequence>");
  EXPECT_EQ(xml::elementPath(*detached.RootElement()->LastChildElement()), "/Sequence/Stop[2]");
  // A deep path keeps its first 3 and last 8 steps; a long name is quoted.
  std::string deep = "<BehaviorTree ID=\"" + std::string(100, 'M') + "\">";
  for (int k = 0; k < 20; ++k) deep += "<Inverter>";
  deep += "<" + std::string(100, 'x') + "/>";
  for (int k = 0; k < 20; ++k) deep += "</Inverter>";
  deep += "</BehaviorTree>";
  tinyxml2::XMLDocument d;
  ASSERT_EQ(d.Parse(deep.c_str()), tinyxml2::XML_SUCCESS);
  const tinyxml2::XMLElement* leaf = d.RootElement();
  while (leaf->FirstChildElement()) leaf = leaf->FirstChildElement();
  std::string expected = "/BehaviorTree[" + std::string(80, 'M') + "... (100 bytes)]/Inverter/Inverter/... (11 more)";
  for (int k = 0; k < 7; ++k) expected += "/Inverter";
  expected += "/" + std::string(80, 'x') + "... (100 bytes)";
  EXPECT_EQ(xml::elementPath(*leaf), expected);
}

}  // namespace
}  // namespace swarmbt
