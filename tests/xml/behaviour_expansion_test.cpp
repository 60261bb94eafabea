// Expansion of every behaviour of SPEC §6 (xml::expandDocument): the output is the exact
// canonical XML of the §6 body with the arguments substituted; nested behaviours (Porter ->
// FixedProbability) and SubTrees are inlined; the result holds primitive nodes only and ticks
// exactly like the unexpanded tree.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "bt/random.h"
#include "nodes/manifest.h"
#include "nodes/robot_blackboard.h"
#include "tests/xml/xml_test_util.h"
#include "xml/expand.h"

namespace swarmbt {
namespace {

using test_support::bareTree;
using test_support::expanded;
using test_support::mainTreeDocument;

struct ExpansionCase {
  const char* call;      // the behaviour as one element in a controller
  const char* expected;  // the canonical body of SPEC §6, arguments substituted
};

const ExpansionCase kCases[] = {
    {R"(<Exploration/>)",
     R"(<ReactiveFallback>
  <ReactiveSequence>
    <Ifsect arg0="{vprox}" arg1="0" arg2="127"/>
    <Mulav arg0="{vscr}" arg1="{vzero}" arg2="-1.000" arg3="{vprox}"/>
    <Movpv arg0="{vvote}" arg1="{vscr}" arg2="64"/>
  </ReactiveSequence>
  <Movcv arg0="{vvote}" arg1="0"/>
</ReactiveFallback>
)"},
    {R"(<Stop/>)", R"(<Mulav arg0="{vvote}" arg1="{vzero}" arg2="0.000" arg3="{vzero}"/>
)"},
    {R"(<Attraction arg0="2.5"/>)",
     R"(<ReactiveSequence>
  <ReactiveFallback>
    <ReactiveSequence>
      <Ifprob arg0="{sn}" arg1="15.000" arg2="0.500"/>
      <Mulav arg0="{vscr}" arg1="{vzero}" arg2="2.500" arg3="{vattr}"/>
    </ReactiveSequence>
    <Movcv arg0="{vscr}" arg1="0"/>
  </ReactiveFallback>
  <Mulav arg0="{vvote}" arg1="{vscr}" arg2="-5.000" arg3="{vprox}"/>
</ReactiveSequence>
)"},
    {R"(<Attraction arg0="-4.250"/>)",  // a < 0: Repulsion
     R"(<ReactiveSequence>
  <ReactiveFallback>
    <ReactiveSequence>
      <Ifprob arg0="{sn}" arg1="15.000" arg2="0.500"/>
      <Mulav arg0="{vscr}" arg1="{vzero}" arg2="-4.250" arg3="{vattr}"/>
    </ReactiveSequence>
    <Movcv arg0="{vscr}" arg1="0"/>
  </ReactiveFallback>
  <Mulav arg0="{vvote}" arg1="{vscr}" arg2="-5.000" arg3="{vprox}"/>
</ReactiveSequence>
)"},
    {R"(<Recruitment arg0="-1"/>)",
     R"(<ReactiveSequence>
  <ReactiveFallback>
    <ReactiveSequence>
      <Ifprob arg0="{sr}" arg1="15.000" arg2="0.500"/>
      <Mulav arg0="{vscr}" arg1="{vzero}" arg2="-1.000" arg3="{vrecr}"/>
    </ReactiveSequence>
    <Movcv arg0="{vscr}" arg1="0"/>
  </ReactiveFallback>
  <Mulav arg0="{vvote}" arg1="{vscr}" arg2="-5.000" arg3="{vprox}"/>
</ReactiveSequence>
)"},
    {R"(<Position/>)", R"(<Mulav arg0="{vvote}" arg1="{vlift}" arg2="-5.000" arg3="{vprox}"/>
)"},
    {R"(<Home/>)", R"(<Mulav arg0="{vvote}" arg1="{vhome}" arg2="-5.000" arg3="{vprox}"/>
)"},
    {R"(<NeighbourCount arg0="2" arg1="3.5"/>)", R"(<Ifprob arg0="{sn}" arg1="2.000" arg2="3.500"/>
)"},
    {R"(<NeighbourCount arg0="-0.125" arg1="-16"/>)", R"(<Ifprob arg0="{sn}" arg1="-0.125" arg2="-16.000"/>
)"},
    {R"(<RecruiterCount arg0="15.875" arg1="0"/>)", R"(<Ifprob arg0="{sr}" arg1="15.875" arg2="0.000"/>
)"},
    {R"(<FixedProbability arg0="4"/>)", R"(<Ifprob arg0="{szero}" arg1="-0.250" arg2="4.000"/>
)"},
    {R"(<Porter arg0="-2.5"/>)",
     R"(<ReactiveSequence>
  <Inverter>
    <Ifsect arg0="{vlift}" arg1="0" arg2="0"/>
  </Inverter>
  <Ifprob arg0="{sp}" arg1="15.000" arg2="0.500"/>
  <Ifprob arg0="{szero}" arg1="-0.250" arg2="-2.500"/>
</ReactiveSequence>
)"},
    {R"(<Nest arg0="1.125"/>)",
     R"(<ReactiveSequence>
  <Ifsect arg0="{vhome}" arg1="0" arg2="0"/>
  <Ifprob arg0="{szero}" arg1="-0.250" arg2="1.125"/>
</ReactiveSequence>
)"},
    {R"(<LiftingPoint arg0="0"/>)",
     R"(<ReactiveSequence>
  <Ifsect arg0="{vlift}" arg1="0" arg2="0"/>
  <Ifprob arg0="{szero}" arg1="-0.250" arg2="0.000"/>
</ReactiveSequence>
)"},
    {R"(<Item arg0="8"/>)",
     R"(<ReactiveSequence>
  <Mulav arg0="{vscr}" arg1="{vzero}" arg2="0.100" arg3="{vlift}"/>
  <Ifsect arg0="{vscr}" arg1="0" arg2="0"/>
  <Ifprob arg0="{szero}" arg1="-0.250" arg2="8.000"/>
</ReactiveSequence>
)"},
    {R"(<Avoidance/>)",
     R"(<ReactiveSequence>
  <Mulav arg0="{vscr}" arg1="{vzero}" arg2="0.500" arg3="{vprox}"/>
  <Ifsect arg0="{vscr}" arg1="0" arg2="127"/>
  <Mulav arg0="{vvote}" arg1="{vzero}" arg2="-5.000" arg3="{vprox}"/>
</ReactiveSequence>
)"},
    {R"(<Pick/>)",
     R"(<ReactiveFallback>
  <ReactiveSequence>
    <Ifsect arg0="{vlift}" arg1="0" arg2="0"/>
    <Movcs arg0="{pvote}" arg1="127"/>
  </ReactiveSequence>
  <Mulav arg0="{vvote}" arg1="{vlift}" arg2="-5.000" arg3="{vprox}"/>
</ReactiveFallback>
)"},
    {R"(<Place/>)",
     R"(<ReactiveFallback>
  <ReactiveSequence>
    <Ifsect arg0="{vhome}" arg1="0" arg2="0"/>
    <Movcs arg0="{pvote}" arg1="-128"/>
  </ReactiveSequence>
  <Mulav arg0="{vvote}" arg1="{vhome}" arg2="-5.000" arg3="{vprox}"/>
</ReactiveFallback>
)"},
};

class ExpansionTest : public ::testing::TestWithParam<ExpansionCase> {};

TEST_P(ExpansionTest, GivesTheSpecBodyWithTheArgumentsSubstituted) {
  const ExpansionCase& c = GetParam();
  EXPECT_EQ(expanded(bareTree(c.call)), mainTreeDocument(c.expected)) << c.call;
}

TEST_P(ExpansionTest, ExpandingTwiceChangesNothing) {
  const std::string once = expanded(bareTree(GetParam().call));
  EXPECT_EQ(expanded(once), once);
}

INSTANTIATE_TEST_SUITE_P(EveryBehaviour, ExpansionTest, ::testing::ValuesIn(kCases));

TEST(ExpansionTest, EveryShippedBehaviourHasACase) {
  std::vector<std::string> missing;
  for (const auto& b : test_support::shippedLibrary().all()) {
    bool found = false;
    for (const auto& c : kCases)
      if (std::strncmp(c.call + 1, b.name.c_str(), b.name.size()) == 0 &&
          (c.call[1 + b.name.size()] == ' ' || c.call[1 + b.name.size()] == '/'))
        found = true;
    if (!found) missing.push_back(b.name);
  }
  EXPECT_TRUE(missing.empty()) << "no expansion test for " << ::testing::PrintToString(missing);
}

TEST(ExpansionTest, BehavioursInsideControlNodesAndSubTreesAreAllInlined) {
  const std::string text = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveFallback>
      <Avoidance/>
      <Sequence>
        <SubTree ID="Look"/>
        <Repeat arg0="3">
          <Home/>
        </Repeat>
      </Sequence>
    </ReactiveFallback>
  </BehaviorTree>
  <BehaviorTree ID="Look">
    <Inverter>
      <Nest arg0="2"/>
    </Inverter>
  </BehaviorTree>
</root>
)";
  const std::string expected = R"(<ReactiveFallback>
  <ReactiveSequence>
    <Mulav arg0="{vscr}" arg1="{vzero}" arg2="0.500" arg3="{vprox}"/>
    <Ifsect arg0="{vscr}" arg1="0" arg2="127"/>
    <Mulav arg0="{vvote}" arg1="{vzero}" arg2="-5.000" arg3="{vprox}"/>
  </ReactiveSequence>
  <Sequence>
    <Inverter>
      <ReactiveSequence>
        <Ifsect arg0="{vhome}" arg1="0" arg2="0"/>
        <Ifprob arg0="{szero}" arg1="-0.250" arg2="2.000"/>
      </ReactiveSequence>
    </Inverter>
    <Repeat arg0="3">
      <Mulav arg0="{vvote}" arg1="{vhome}" arg2="-5.000" arg3="{vprox}"/>
    </Repeat>
  </Sequence>
</ReactiveFallback>
)";
  // One tree, BTCPP_format kept.
  EXPECT_EQ(expanded(text), mainTreeDocument(expected, " BTCPP_format=\"4\""));
}

TEST(ExpansionTest, NameLabelsOfPrimitiveNodesAreKept) {
  EXPECT_EQ(expanded(bareTree(R"(<Sequence name="go"><Stop/><Movcs name="lift" arg0="{pvote}" arg1="+7"/></Sequence>)")),
            mainTreeDocument(R"(<Sequence name="go">
  <Mulav arg0="{vvote}" arg1="{vzero}" arg2="0.000" arg3="{vzero}"/>
  <Movcs name="lift" arg0="{pvote}" arg1="7"/>
</Sequence>
)"));
}

/// Every element of an expanded document is a primitive node of the manifest.
void expectPrimitiveOnly(const tinyxml2::XMLElement& e) {
  EXPECT_NE(nodes::findNode(e.Name()), nullptr) << "<" << e.Name() << "> is not a primitive node";
  for (const auto* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) expectPrimitiveOnly(*c);
}

TEST(ExpansionTest, TheResultHoldsPrimitiveNodesOnly) {
  std::string body = "<ReactiveSequence>\n";
  for (const auto& c : kCases) body += std::string("<ForceSuccess>") + c.call + "</ForceSuccess>\n";
  body += "</ReactiveSequence>";
  const auto doc = test_support::readGood(bareTree(body));
  ASSERT_TRUE(doc);
  const xml::TreeDocument out = xml::expandDocument(*doc, test_support::shippedLibrary());
  ASSERT_NE(out.mainBody(), nullptr);
  expectPrimitiveOnly(*out.mainBody());
  EXPECT_EQ(out.treeIds(), std::vector<std::string>{"MainTree"});
}

/// Sets random sensor values on a robot blackboard.
void randomInputs(bt::Blackboard& bb, bt::Rng& rng) {
  using namespace nodes;
  for (RobotEntry e : {kVprox, kVattr, kVrecr, kVhome, kVlift}) {
    // Half of the time a short vector, so that the "near" conditions (|v| < 0.1) fire too.
    const double r = rng.uniform() < 0.5 ? rng.uniform(0.0, 0.15) : rng.uniform(0.0, 2.0);
    bb.vector(e) = bt::Vec2::polar(r, rng.uniform(-3.2, 3.2));
  }
  for (RobotEntry e : {kSn, kSr, kSp}) bb.scalar(e) = static_cast<double>(rng.uniformInt(0, 3));
}

TEST_P(ExpansionTest, TheExpandedTreeTicksExactlyLikeTheBehaviour) {
  // Same seed, same inputs: same statuses, votes and scratchpads, tick after tick.
  const std::string original = bareTree(GetParam().call);
  auto a = test_support::buildGood(original, 99);
  auto b = test_support::buildGood(expanded(original), 99);
  ASSERT_TRUE(a && b);
  bt::Rng inputs(7);
  for (int t = 0; t < 300; ++t) {
    bt::Rng copy = inputs;
    randomInputs(a->blackboard(), inputs);
    randomInputs(b->blackboard(), copy);
    ASSERT_EQ(a->tick(), b->tick()) << "tick " << t;
    for (nodes::RobotEntry e : {nodes::kVvote, nodes::kVscr})
      ASSERT_EQ(a->blackboard().vector(e), b->blackboard().vector(e)) << "tick " << t;
    for (nodes::RobotEntry e : {nodes::kPvote, nodes::kSscr})
      ASSERT_EQ(a->blackboard().scalar(e), b->blackboard().scalar(e)) << "tick " << t;
  }
}

}  // namespace
}  // namespace swarmbt
