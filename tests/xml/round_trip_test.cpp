// Reading every accepted input form and writing canonical compact XML (SPEC §3): canonical
// files are fixed points, explicit syntax, BehaviorTree.CPP 3 and 4 roots and a bare
// <BehaviorTree> give the same canonical text as compact syntax, literals are re-formatted,
// comments, labels and unknown root attributes are kept, Groot's bookkeeping is dropped.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bt/file_io.h"
#include "tests/xml/xml_test_util.h"

namespace swarmbt {
namespace {

using test_support::bareTree;
using test_support::canonical;
using test_support::mainTreeDocument;
using test_support::readGood;
using test_support::shippedLibrary;

std::string fixture(const std::string& name) {
  const std::string path = std::string(SWARMBT_SOURCE_DIR) + "/tests/data/xml/" + name;
  const auto text = bt::readTextFile(path);
  EXPECT_TRUE(text.has_value()) << path;
  return text.value_or("");
}

// ---------------------------------------------------------------- whole files

TEST(RoundTripTest, CanonicalFilesAreFixedPoints) {
  for (const char* name : {"canonical.xml", "groot1_v3.canonical.xml"}) {
    const std::string text = fixture(name);
    EXPECT_EQ(canonical(text), text) << name;
  }
}

TEST(RoundTripTest, MessyCompactSyntaxGivesTheCanonicalText) {
  EXPECT_EQ(canonical(fixture("messy_compact.xml")), fixture("canonical.xml"));
}

TEST(RoundTripTest, ExplicitSyntaxGivesTheSameCanonicalTextAsCompact) {
  // <Action ID=...>, <Condition ID=...>, <Decorator ID="Repeati">, <Control ID=...>,
  // <SubTree _autoremap>, name labels equal to the ID, a <TreeNodesModel>.
  EXPECT_EQ(canonical(fixture("explicit_v4.xml")), fixture("canonical.xml"));
}

TEST(RoundTripTest, AGroot1FileWithAVersion3RootGivesCompactSyntax) {
  EXPECT_EQ(canonical(fixture("groot1_v3.xml")), fixture("groot1_v3.canonical.xml"));
}

TEST(RoundTripTest, FormattingTwiceIsFormattingOnce) {
  std::vector<std::string> texts;
  for (const char* name : {"canonical.xml", "messy_compact.xml", "explicit_v4.xml", "groot1_v3.xml"})
    texts.push_back(fixture(name));
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SWARMBT_SOURCE_DIR) + "/examples/trees"))
    if (entry.path().extension() == ".xml") texts.push_back(bt::readTextFile(entry.path().string()).value_or(""));
  for (const auto& text : texts) {
    const std::string once = canonical(text);
    ASSERT_FALSE(once.empty()) << text;
    EXPECT_EQ(canonical(once), once) << text;
  }
}

TEST(RoundTripTest, ExplicitAndCompactFormsBuildTheSameTree) {
  // Same seed and inputs: the same statuses and votes.
  auto a = test_support::buildGood(fixture("canonical.xml"), 3);
  auto b = test_support::buildGood(fixture("explicit_v4.xml"), 3);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->size(), b->size());
  for (int t = 0; t < 50; ++t) {
    const double r = 0.1 * (t % 7);
    for (auto* tree : {a.get(), b.get()}) tree->blackboard().vector(nodes::kVprox) = bt::Vec2::polar(r, 0.3 * t);
    ASSERT_EQ(a->tick(), b->tick());
    ASSERT_EQ(a->blackboard().vector(nodes::kVvote), b->blackboard().vector(nodes::kVvote));
    ASSERT_EQ(a->blackboard().scalar(nodes::kPvote), b->blackboard().scalar(nodes::kPvote));
  }
}

// ---------------------------------------------------------------- roots

const char* kBody = R"(<Sequence>
  <Ifsect arg0="{vprox}" arg1="0" arg2="127"/>
  <Movcv arg0="{vvote}" arg1="64"/>
</Sequence>
)";

TEST(RoundTripTest, ABareBehaviorTreeGetsARootAndTheIdMainTree) {
  EXPECT_EQ(canonical(bareTree(kBody)), mainTreeDocument(kBody));
  const auto doc = readGood(bareTree(kBody));
  ASSERT_TRUE(doc);
  EXPECT_EQ(doc->mainTreeId(), "MainTree");
  EXPECT_EQ(doc->treeIds(), std::vector<std::string>{"MainTree"});
  ASSERT_NE(doc->mainBody(), nullptr);
  EXPECT_STREQ(doc->mainBody()->Name(), "Sequence");
  EXPECT_EQ(doc->mainBody()->GetLineNum(), 2);  // line numbers survive the new <root>
}

TEST(RoundTripTest, ABareBehaviorTreeKeepsItsId) {
  EXPECT_EQ(canonical("<BehaviorTree ID=\"Walk\"><Exploration/></BehaviorTree>"),
            "<root main_tree_to_execute=\"Walk\">\n  <BehaviorTree ID=\"Walk\">\n    <Exploration/>\n  </BehaviorTree>\n</root>\n");
}

TEST(RoundTripTest, AVersion4RootWithOneTreeGetsItsMainTreeNamed) {
  EXPECT_EQ(canonical("<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><Stop/></BehaviorTree></root>"),
            "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\">\n  <BehaviorTree ID=\"T\">\n    <Stop/>\n  "
            "</BehaviorTree>\n</root>\n");
}

TEST(RoundTripTest, AVersion3RootIsKeptAsItIs) {
  const std::string text =
      "<root main_tree_to_execute=\"B\">\n  <BehaviorTree ID=\"A\">\n    <Stop/>\n  </BehaviorTree>\n"
      "  <BehaviorTree ID=\"B\">\n    <SubTree ID=\"A\"/>\n  </BehaviorTree>\n</root>\n";
  EXPECT_EQ(canonical(text), text);
  const auto doc = readGood(text);
  ASSERT_TRUE(doc);
  EXPECT_EQ(doc->mainTreeId(), "B");
  EXPECT_EQ(doc->treeIds(), (std::vector<std::string>{"A", "B"}));
  EXPECT_STREQ(doc->mainBody()->Name(), "SubTree");
  EXPECT_NE(doc->tree("A"), nullptr);
  EXPECT_EQ(doc->tree("C"), nullptr);
  const std::string v3 = "<root BTCPP_format=\"3\" main_tree_to_execute=\"A\">\n  <BehaviorTree ID=\"A\">\n    "
                         "<Stop/>\n  </BehaviorTree>\n</root>\n";
  EXPECT_EQ(canonical(v3), v3);
}

TEST(RoundTripTest, ASingleTreeWithoutAnIdInARootIsMainTree) {
  EXPECT_EQ(canonical("<root><BehaviorTree><Stop/></BehaviorTree></root>"), mainTreeDocument("<Stop/>\n"));
}

TEST(RoundTripTest, UnknownRootAttributesAndCommentsAreKeptInPlace) {
  const std::string text = R"(<!-- before -->
<root main_tree_to_execute="A" project="x" author="me &amp; you">
  <!-- one -->
  <!-- two -->
  <BehaviorTree ID="A">
    <!-- inside a tree -->
    <Sequence>
      <!-- between children -->
      <Stop/>
      <Home/>
      <!-- last child -->
    </Sequence>
  </BehaviorTree>
  <!-- after -->
</root>
<!-- the end -->
)";
  EXPECT_EQ(canonical(text), text);
}

TEST(RoundTripTest, RootAttributesComeInTheOrderFormatMainTreeThenTheRest) {
  EXPECT_EQ(canonical("<root x=\"1\" main_tree_to_execute=\"A\" BTCPP_format=\"4\" y=\"2\"><BehaviorTree ID=\"A\">"
                      "<Stop/></BehaviorTree></root>"),
            "<root BTCPP_format=\"4\" main_tree_to_execute=\"A\" x=\"1\" y=\"2\">\n  <BehaviorTree ID=\"A\">\n    "
            "<Stop/>\n  </BehaviorTree>\n</root>\n");
}

TEST(RoundTripTest, TheXmlDeclarationIsKeptOnlyWhenPresent) {
  EXPECT_EQ(canonical("<?xml version=\"1.0\"?>\n<BehaviorTree><Stop/></BehaviorTree>"),
            "<?xml version=\"1.0\"?>\n" + mainTreeDocument("<Stop/>\n"));
  EXPECT_EQ(canonical("<BehaviorTree><Stop/></BehaviorTree>"), mainTreeDocument("<Stop/>\n"));
}

// ---------------------------------------------------------------- elements

/// The canonical text of one element in a bare tree, without the document around it
/// (<root>, <BehaviorTree> and the 4 spaces of indentation they add).
std::string one(const std::string& element) {
  const std::string out = canonical(bareTree(element));
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < out.size();) {
    const auto nl = out.find('\n', i);
    lines.push_back(out.substr(i, nl - i));
    i = nl == std::string::npos ? out.size() : nl + 1;
  }
  if (lines.size() < 5 || lines[1] != "  <BehaviorTree ID=\"MainTree\">") return out;
  std::string body;
  for (std::size_t i = 2; i + 2 < lines.size(); ++i) body += lines[i].substr(4) + "\n";
  EXPECT_EQ(out, mainTreeDocument(body));
  return body;
}

TEST(RoundTripTest, ExplicitElementsBecomeCompact) {
  EXPECT_EQ(one(R"(<Action ID="Mulav" arg0="{vvote}" arg1="{vhome}" arg2="-5" arg3="{vprox}"/>)"),
            "<Mulav arg0=\"{vvote}\" arg1=\"{vhome}\" arg2=\"-5.000\" arg3=\"{vprox}\"/>\n");
  EXPECT_EQ(one(R"(<Condition ID="Ifsect" arg0="{vprox}" arg1="0" arg2="127"/>)"),
            "<Ifsect arg0=\"{vprox}\" arg1=\"0\" arg2=\"127\"/>\n");
  EXPECT_EQ(one(R"(<Decorator ID="Repeat" arg0="3"><Action ID="AlwaysSuccess"/></Decorator>)"),
            "<Repeat arg0=\"3\">\n  <AlwaysSuccess/>\n</Repeat>\n");
  EXPECT_EQ(one(R"(<Decorator ID="Repeati" arg0="3"><Condition ID="AlwaysFailure"/></Decorator>)"),
            "<Repeat arg0=\"3\">\n  <AlwaysFailure/>\n</Repeat>\n");
  EXPECT_EQ(one(R"(<Control ID="ReactiveSequence"><Decorator ID="Inverter"><AlwaysSuccess/></Decorator></Control>)"),
            "<ReactiveSequence>\n  <Inverter>\n    <AlwaysSuccess/>\n  </Inverter>\n</ReactiveSequence>\n");
  EXPECT_EQ(one(R"(<Condition ID="NeighbourCount" arg0="1" arg1="2"/>)"),
            "<NeighbourCount arg0=\"1.000\" arg1=\"2.000\"/>\n");
  EXPECT_EQ(one(R"(<Repeati arg0="2"><Stop/></Repeati>)"), "<Repeat arg0=\"2\">\n  <Stop/>\n</Repeat>\n");
}

TEST(RoundTripTest, RepeatiTakesNumCyclesAndBehaviorTreeCppsRepeatIsRefused) {
  EXPECT_EQ(one(R"(<Repeati num_cycles="4"><Stop/></Repeati>)"), "<Repeat arg0=\"4\">\n  <Stop/>\n</Repeat>\n");
  EXPECT_EQ(one(R"(<Decorator ID="Repeati" num_cycles="100"><Stop/></Decorator>)"),
            "<Repeat arg0=\"100\">\n  <Stop/>\n</Repeat>\n");
  // BehaviorTree.CPP's Repeat counts within one tick: refused, with the way to write each.
  const std::string why =
      ": <Repeat num_cycles> is BehaviorTree.CPP's Repeat, which counts differently (it ticks its child up to "
      "num_cycles times within one tick); for the thesis' Repeat, one child completion per tick, write "
      "<Repeat arg0=\"N\"> or <Repeati arg0=\"N\">";
  EXPECT_EQ(test_support::readProblems(bareTree(R"(<Repeat num_cycles="4"><Stop/></Repeat>)"), "r.xml"),
            std::vector<std::string>{"r.xml:2: /BehaviorTree[MainTree]/Repeat" + why});
  EXPECT_EQ(test_support::readProblems(bareTree(R"(<Decorator ID="Repeat" num_cycles="4"><Stop/></Decorator>)"), "r.xml"),
            std::vector<std::string>{"r.xml:2: /BehaviorTree[MainTree]/Repeat" + why});
}

TEST(RoundTripTest, NameLabelsAreKeptAndGrootsCopiesOfTheIdDropped) {
  EXPECT_EQ(one(R"(<Mulav name="go home" arg0="{vvote}" arg1="{vhome}" arg2="-5" arg3="{vprox}"/>)"),
            "<Mulav name=\"go home\" arg0=\"{vvote}\" arg1=\"{vhome}\" arg2=\"-5.000\" arg3=\"{vprox}\"/>\n");
  EXPECT_EQ(one(R"(<Action ID="Movcv" name="Movcv" arg0="{vvote}" arg1="1" _uid="7" _fullpath="x"/>)"),
            "<Movcv arg0=\"{vvote}\" arg1=\"1\"/>\n");
  EXPECT_EQ(one(R"(<Decorator ID="Repeati" name="Repeati" arg0="2"><Stop name="Stop"/></Decorator>)"),
            "<Repeat arg0=\"2\">\n  <Stop/>\n</Repeat>\n");
  EXPECT_EQ(one(R"(<Sequence name="a &amp; b &lt;c&gt; &quot;d&quot;"><Stop name="halt"/></Sequence>)"),
            "<Sequence name=\"a &amp; b &lt;c&gt; &quot;d&quot;\">\n  <Stop name=\"halt\"/>\n</Sequence>\n");
}

TEST(RoundTripTest, AttributesComeInTheOrderNameThenArguments) {
  EXPECT_EQ(one(R"(<Mulav arg3="{vprox}" arg1="{vhome}" name="n" arg2="1" arg0="{vvote}"/>)"),
            "<Mulav name=\"n\" arg0=\"{vvote}\" arg1=\"{vhome}\" arg2=\"1.000\" arg3=\"{vprox}\"/>\n");
}

struct NumberCase {
  const char* written;
  const char* canonical;
};

TEST(RoundTripTest, RealArgumentsGetThreeDecimalsOrTheExactValue) {
  // Mulav's f: an f32 real.
  const NumberCase cases[] = {{"2.5", "2.500"},     {"-5", "-5.000"},         {"0", "0.000"},
                              {"-0", "0.000"},      {"-0.0", "0.000"},        {"+0.25", "0.250"},
                              {"0.1", "0.100"},     {"0.0995", "0.0995"},     {"1e-3", "0.001"},
                              {"2.5E1", "25.000"},  {"12345.6789", "12345.6789"}, {" 3 ", "3.000"},
                              {"-32.000", "-32.000"}, {"0.3333", "0.3333"},   {"1.0000", "1.000"}};
  for (const auto& c : cases) {
    EXPECT_EQ(one(std::string("<Mulav arg0=\"{vvote}\" arg1=\"{vhome}\" arg2=\"") + c.written + "\" arg3=\"{vprox}\"/>"),
              std::string("<Mulav arg0=\"{vvote}\" arg1=\"{vhome}\" arg2=\"") + c.canonical + "\" arg3=\"{vprox}\"/>\n")
        << c.written;
  }
}

TEST(RoundTripTest, FixedPointAndBehaviourParametersAreRealsToo) {
  EXPECT_EQ(one(R"(<Ifprob arg0="{sn}" arg1="-16" arg2="15.875"/>)"),
            "<Ifprob arg0=\"{sn}\" arg1=\"-16.000\" arg2=\"15.875\"/>\n");
  EXPECT_EQ(one(R"(<Ifprob arg0="{sn}" arg1="0.125" arg2="+1.50"/>)"),
            "<Ifprob arg0=\"{sn}\" arg1=\"0.125\" arg2=\"1.500\"/>\n");
  EXPECT_EQ(one(R"(<Attraction arg0="5"/>)"), "<Attraction arg0=\"5.000\"/>\n");
  EXPECT_EQ(one(R"(<Recruitment arg0="-0.0001"/>)"), "<Recruitment arg0=\"-0.0001\"/>\n");
  EXPECT_EQ(one(R"(<Porter arg0="-3"/>)"), "<Porter arg0=\"-3.000\"/>\n");
}

TEST(RoundTripTest, IntegerArgumentsHaveNoDecimals) {
  EXPECT_EQ(one(R"(<Movcs arg0="{pvote}" arg1="+5"/>)"), "<Movcs arg0=\"{pvote}\" arg1=\"5\"/>\n");
  EXPECT_EQ(one(R"(<Movcs arg0="{pvote}" arg1="-0"/>)"), "<Movcs arg0=\"{pvote}\" arg1=\"0\"/>\n");
  EXPECT_EQ(one(R"(<Movcs arg0="{pvote}" arg1="0127"/>)"), "<Movcs arg0=\"{pvote}\" arg1=\"127\"/>\n");
  EXPECT_EQ(one(R"(<Movcv arg0="{vvote}" arg1=" -128 "/>)"), "<Movcv arg0=\"{vvote}\" arg1=\"-128\"/>\n");
  EXPECT_EQ(one(R"(<Repeat arg0="007"><Stop/></Repeat>)"), "<Repeat arg0=\"7\">\n  <Stop/>\n</Repeat>\n");
}

TEST(RoundTripTest, EntriesAreWrittenWithoutSpaces) {
  EXPECT_EQ(one(R"(<Mulas arg0=" {sscr}" arg1="{ sn }" arg2="1" arg3="{sr} "/>)"),
            "<Mulas arg0=\"{sscr}\" arg1=\"{sn}\" arg2=\"1.000\" arg3=\"{sr}\"/>\n");
}

TEST(RoundTripTest, TreeNodesModelIsDropped) {
  const std::string text = R"(<root main_tree_to_execute="A">
  <BehaviorTree ID="A"><Mulav arg0="{vvote}" arg1="{vzero}" arg2="1" arg3="{vprox}"/></BehaviorTree>
  <TreeNodesModel><Action ID="Mulav"><output_port name="arg0"/></Action></TreeNodesModel>
</root>)";
  EXPECT_EQ(canonical(text), "<root main_tree_to_execute=\"A\">\n  <BehaviorTree ID=\"A\">\n    <Mulav arg0=\"{vvote}\" "
                             "arg1=\"{vzero}\" arg2=\"1.000\" arg3=\"{vprox}\"/>\n  </BehaviorTree>\n</root>\n");
  // Groot 2's title comment of its model goes with it (issue 30 item 12); other comments stay.
  const std::string groot = R"(<root main_tree_to_execute="A">
  <!-- the tree -->
  <BehaviorTree ID="A"><Stop/></BehaviorTree>
  <!-- mine -->
  <!-- Description of Node Models -->
  <TreeNodesModel><Action ID="Stop"/></TreeNodesModel>
  <!-- the end -->
</root>)";
  EXPECT_EQ(canonical(groot), "<root main_tree_to_execute=\"A\">\n  <!-- the tree -->\n  <BehaviorTree ID=\"A\">\n    <Stop/>\n"
                              "  </BehaviorTree>\n  <!-- mine -->\n  <!-- the end -->\n</root>\n");
}

TEST(RoundTripTest, WriteCanonicalElementIndentsBy2SpacesALevel) {
  const auto doc = readGood(bareTree(R"(<Inverter><Ifsect arg0="{vlift}" arg1="0" arg2="0"/></Inverter>)"));
  ASSERT_TRUE(doc);
  EXPECT_EQ(xml::writeCanonicalElement(*doc->mainBody(), shippedLibrary(), 2),
            "    <Inverter>\n      <Ifsect arg0=\"{vlift}\" arg1=\"0\" arg2=\"0\"/>\n    </Inverter>\n");
}

TEST(RoundTripTest, FromElementMakesAOneTreeDocument) {
  const auto doc = readGood(fixture("canonical.xml"));
  ASSERT_TRUE(doc);
  const xml::TreeDocument copy = xml::TreeDocument::fromElement(*doc->tree("Search")->FirstChildElement(), "g.xml");
  EXPECT_EQ(copy.file(), "g.xml");
  EXPECT_EQ(copy.mainTreeId(), "MainTree");
  EXPECT_EQ(xml::writeCanonical(copy, shippedLibrary()), mainTreeDocument(R"(<ReactiveSequence>
  <Inverter>
    <Item arg0="-2.125"/>
  </Inverter>
  <!-- a hand-written random walk -->
  <Fallback>
    <Ifsect arg0="{vprox}" arg1="-64" arg2="32"/>
    <Rotav arg0="{vscr}" arg1="{vattr}" arg2="-128" arg3="{vprox}"/>
    <Mulav arg0="{vvote}" arg1="{vscr}" arg2="0.0995" arg3="{vprox}"/>
    <Attraction arg0="2.500"/>
  </Fallback>
</ReactiveSequence>
)"));
}

}  // namespace
}  // namespace swarmbt
