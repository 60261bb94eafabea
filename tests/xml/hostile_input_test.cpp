// Hostile input to the tree and behaviour-library readers (issue 10): every input is built
// here at the size that once crashed or ran for ever, and each test asserts the exact
// diagnostic and a bound on the work, counted as elements visited or diagnostics reported.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bt/limits.h"
#include "xml/inlined_size.h"
#include "xml_test_util.h"

namespace swarmbt {
namespace {

using test_support::readProblems;
using test_support::shippedLibrary;

/// Trees T0 .. T(n-1); Tk holds `body(k)`; T0 runs.
std::string trees(int n, const std::function<std::string(int)>& body) {
  std::string t = "<root main_tree_to_execute=\"T0\">\n";
  for (int k = 0; k < n; ++k) t += "<BehaviorTree ID=\"T" + std::to_string(k) + "\">" + body(k) + "</BehaviorTree>\n";
  return t + "</root>\n";
}

std::string leaf() { return "<Mulav arg0=\"{vvote}\" arg1=\"{vzero}\" arg2=\"1.000\" arg3=\"{vprox}\"/>"; }

TEST(HostileTreeTest, AChainOfTwentyThousandSubTreesIsOneDiagnosticNotACrash) {
  // Once a SIGSEGV: a recursive cycle check ran out of stack.
  const int n = 20000;
  const std::string text = trees(n, [&](int k) {
    return k + 1 < n ? "<SubTree ID=\"T" + std::to_string(k + 1) + "\"/>" : leaf();
  });
  bt::Limits raised;
  raised.max_trees = 100000;
  bt::setLimits(raised);
  const auto problems = readProblems(text);
  bt::setLimits({});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            "t.xml:2: /BehaviorTree[T0]: the main tree T0 nests SubTrees and behaviours 19999 deep, more than the "
            "limit of 100 (--max-nesting raises it)");
}

TEST(HostileTreeTest, AChainWithinTheRaisedNestingLimitIsReadWithoutRecursion) {
  const int n = 20000;
  const std::string text = trees(n, [&](int k) {
    return k + 1 < n ? "<SubTree ID=\"T" + std::to_string(k + 1) + "\"/>" : leaf();
  });
  bt::Limits raised;
  raised.max_trees = 100000;
  raised.max_nesting = 100000;
  bt::setLimits(raised);
  bt::Diagnostics out;
  const auto doc = xml::readTreeText(text, "t.xml", shippedLibrary(), out);
  bt::setLimits({});
  EXPECT_TRUE(doc.has_value());
  EXPECT_TRUE(out.empty()) << bt::formatAll(out);
}

TEST(HostileTreeTest, MoreTreesThanTheLimitAreRefused) {
  bt::Limits low;
  low.max_trees = 10;
  bt::setLimits(low);
  const auto problems = readProblems(trees(11, [](int) { return leaf(); }));
  bt::setLimits({});
  EXPECT_EQ(problems, std::vector<std::string>{
                          "t.xml:12: /BehaviorTree[T10]: more than 10 trees in one file (--max-trees raises the limit)"});
}

/// Tk uses T(k+1) twice; the last tree is a leaf: 2^(n-1) nodes once inlined.
std::string doublingTrees(int n) {
  return trees(n, [&](int k) {
    const std::string next = "<SubTree ID=\"T" + std::to_string(k + 1) + "\"/>";
    return k + 1 < n ? "<ReactiveSequence>" + next + next + "</ReactiveSequence>" : leaf();
  });
}

TEST(HostileTreeTest, TreesUsedTwicePerLevelAreMeasuredOnceEach) {
  // Once 2^40 steps: every use re-expanded. Now each tree is measured once.
  const std::string text = doublingTrees(41);
  EXPECT_LT(text.size(), 5000u);
  const auto problems = readProblems(text);
  EXPECT_EQ(problems, std::vector<std::string>{
                          "t.xml:2: /BehaviorTree[T0]: the main tree T0 has 2199023255551 nodes once SubTrees and "
                          "behaviours are inlined, more than the limit of 100000 (--max-nodes raises it)"});
  bt::Diagnostics out;
  tinyxml2::XMLDocument dom;
  ASSERT_EQ(dom.Parse(text.c_str()), tinyxml2::XML_SUCCESS);
  xml::InlinedSizes sizes(shippedLibrary());
  const auto size = sizes.ofTree(*dom.RootElement()->FirstChildElement()->FirstChildElement());
  EXPECT_EQ(size.nodes, (std::uint64_t{1} << 41) - 1);
  EXPECT_EQ(size.depth, 40);
  EXPECT_EQ(size.nesting, 40);
  EXPECT_LE(sizes.elementsVisited(), 3u * 41);  // each element of the file once
}

TEST(HostileTreeTest, SizesSaturateInsteadOfOverflowing) {
  const std::string text = doublingTrees(90);
  bt::Limits raised;
  raised.max_nesting = 1000;
  bt::setLimits(raised);
  const auto problems = readProblems(text);
  bt::setLimits({});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("has more than 4611686018427387904 nodes"), std::string::npos) << problems[0];
}

TEST(HostileTreeTest, AllowedDoublingTreesStillBuildAndCheckTheSame) {
  // 2^10 - 1 nodes: within the limits, read and built.
  const std::string text = doublingTrees(10);
  bt::Diagnostics out;
  const auto doc = xml::readTreeText(text, "t.xml", shippedLibrary(), out);
  ASSERT_TRUE(doc) << bt::formatAll(out);
  EXPECT_NE(xml::buildTree(*doc, shippedLibrary(), 1, out), nullptr) << bt::formatAll(out);
  // Lowered below its size, the builder's own count stops it too (a document not from readTreeText).
  bt::Limits low;
  low.max_nodes = 100;
  bt::setLimits(low);
  bt::Diagnostics built;
  EXPECT_EQ(xml::buildTree(*doc, shippedLibrary(), 1, built), nullptr);
  bt::setLimits({});
  ASSERT_EQ(built.size(), 1u);
  EXPECT_EQ(built[0].message, "more than 100 nodes once SubTrees and behaviours are inlined (--max-nodes raises the limit)");
}

TEST(HostileTreeTest, DeepInlinedTreesAreRefused) {
  // 100 trees, each an Inverter over the next: 99 SubTree levels, 99 edges deep. By default
  // the limit is the deepest tree a written file can hold (96: tinyxml2 reads 100 elements).
  const int n = 100;
  const std::string text = trees(n, [&](int k) {
    return k + 1 < n ? "<Inverter><SubTree ID=\"T" + std::to_string(k + 1) + "\"/></Inverter>" : leaf();
  });
  EXPECT_EQ(bt::limits().max_depth, bt::kMaxReadableDepth);
  EXPECT_EQ(readProblems(text), std::vector<std::string>{
                                    "t.xml:2: /BehaviorTree[T0]: the main tree T0 is 99 nodes deep once SubTrees and "
                                    "behaviours are inlined, more than the limit of 96 (no file can hold a deeper tree)"});
  bt::Limits lowered;
  lowered.max_depth = 50;
  bt::setLimits(lowered);
  const auto problems = readProblems(text);
  bt::setLimits({});
  EXPECT_EQ(problems, std::vector<std::string>{
                          "t.xml:2: /BehaviorTree[T0]: the main tree T0 is 99 nodes deep once SubTrees and "
                          "behaviours are inlined, more than the limit of 50 (--max-depth raises it)"});
}

/// A library of behaviours B0 .. B(n-1): Bk uses B(k+1) twice; the last is `last`.
std::string doublingLibrary(int n, const std::string& last) {
  std::string t = "<root>\n";
  for (int k = 0; k < n; ++k) {
    const std::string next = "<B" + std::to_string(k + 1) + "/>";
    t += "<BehaviorTree ID=\"B" + std::to_string(k) + "\">" +
         (k + 1 < n ? "<ReactiveSequence>" + next + next + "</ReactiveSequence>" : last) + "</BehaviorTree>\n";
  }
  return t + "</root>\n";
}

TEST(HostileLibraryTest, BehavioursUsedTwicePerLevelWithAnErrorAtTheBottomAreBoundedDiagnostics) {
  // Once 2^30 diagnostics: every use of B29's bad argument reported.
  const std::string text = doublingLibrary(31, "<Mulav arg0=\"{vvote}\" arg1=\"{vzero}\" arg2=\"x\" arg3=\"{vprox}\"/>");
  EXPECT_LT(text.size(), 3000u);
  xml::BehaviourLibrary library = xml::BehaviourLibrary::shipped();
  bt::Diagnostics out;
  EXPECT_FALSE(library.load(text, "lib.xml", out));
  // Bk has 2^(31-k) - 1 nodes: B0..B14 are over the limit; nothing is walked node by node.
  ASSERT_EQ(out.size(), 15u) << bt::formatAll(out);
  EXPECT_EQ(out[0].format(), "lib.xml:2: /BehaviorTree[B0]: behaviour B0 has 2147483647 nodes once SubTrees and "
                             "behaviours are inlined, more than the limit of 100000 (--max-nodes raises it)");
  EXPECT_EQ(library.find("B0"), nullptr);
  EXPECT_EQ(library.find("B30"), nullptr);
  EXPECT_NE(library.find("Porter"), nullptr);
}

TEST(HostileLibraryTest, AnErrorUsedManyTimesWithinTheLimitsIsReportedAtMostTheLimitOfDiagnostics) {
  const std::string text = doublingLibrary(12, "<Mulav arg0=\"{vvote}\" arg1=\"{vzero}\" arg2=\"x\" arg3=\"{vprox}\"/>");
  xml::BehaviourLibrary library = xml::BehaviourLibrary::shipped();
  bt::Diagnostics out;
  EXPECT_FALSE(library.load(text, "lib.xml", out));
  ASSERT_EQ(out.size(), 101u);
  EXPECT_EQ(out.back().format(), "lib.xml: 3995 more problems not shown (the first 100 are; --max-diagnostics shows more)");
}

TEST(HostileLibraryTest, ABehaviourIdThatNoTreeCanUseIsAnError) {
  // Found by fuzz_library (fuzz/regressions/library/): such a behaviour loaded and could never be called.
  for (const char* id : {"Wander on", "1st", "a<b", "x\"y"}) {
    xml::BehaviourLibrary library = xml::BehaviourLibrary::shipped();
    bt::Diagnostics out;
    std::string escaped;
    for (const char* p = id; *p; ++p) escaped += *p == '<' ? "&lt;" : *p == '"' ? "&quot;" : std::string(1, *p);
    EXPECT_FALSE(library.load("<root><BehaviorTree ID=\"" + escaped + "\"><AlwaysSuccess/></BehaviorTree></root>",
                              "lib.xml", out));
    ASSERT_EQ(out.size(), 1u) << id;
    EXPECT_EQ(out[0].format(), std::string("lib.xml:1: /BehaviorTree[") + id +
                                   "]: a behaviour's ID is its element name in trees: letters, digits, '_', '-' and "
                                   "'.', starting with a letter or '_', got \"" + id + "\"");
  }
  for (const char* reserved : {"Action", "SubTreePlus", "TreeNodesModel", "root"}) {
    xml::BehaviourLibrary library = xml::BehaviourLibrary::shipped();
    bt::Diagnostics out;
    EXPECT_FALSE(library.load(std::string("<root><BehaviorTree ID=\"") + reserved +
                                  "\"><AlwaysSuccess/></BehaviorTree></root>", "lib.xml", out));
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].message, std::string("behaviour ") + reserved + " has a name the tree reader reserves");
  }
  xml::BehaviourLibrary library = xml::BehaviourLibrary::shipped();
  bt::Diagnostics out;
  EXPECT_TRUE(library.load("<root><BehaviorTree ID=\"_my-Wander.2\"><AlwaysSuccess/></BehaviorTree></root>", "l.xml", out))
      << bt::formatAll(out);
}

TEST(HostileTreeTest, ManyBadSiblingsGiveTheLimitOfDiagnosticsAndACount) {
  // Once minutes: every message recounted 10^5 siblings for its path.
  std::string text = "<root><BehaviorTree ID=\"M\"><ReactiveSequence>\n";
  for (int k = 0; k < 90000; ++k) text += "<Nope/>";
  text += "\n</ReactiveSequence></BehaviorTree></root>";
  const auto problems = readProblems(text);
  ASSERT_EQ(problems.size(), 101u);
  EXPECT_EQ(problems[0], "t.xml:2: /BehaviorTree[M]/ReactiveSequence/Nope[1]: unknown node <Nope>");
  EXPECT_EQ(problems[100], "t.xml: 89900 more problems not shown (the first 100 are; --max-diagnostics shows more)");
}

TEST(HostileTreeTest, AHugeValueIsQuotedByItsStartAndLength) {
  const std::string huge(10 * 1024 * 1024, '7');
  const auto problems = readProblems("<BehaviorTree><Mulav arg0=\"{vvote}\" arg1=\"{vzero}\" arg2=\"x" + huge +
                                     "\" arg3=\"{vprox}\"/></BehaviorTree>");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], "t.xml:1: /BehaviorTree[MainTree]/Mulav: arg2 must be a real number, got \"x" +
                             std::string(79, '7') + "... (10485761 bytes)\"");
}

TEST(HostileTreeTest, TextCdataAndNulBytesAreErrorsNotDropped) {
  EXPECT_EQ(readProblems("<BehaviorTree><Inverter>go<AlwaysSuccess/></Inverter></BehaviorTree>"),
            std::vector<std::string>{"t.xml:1: /BehaviorTree[MainTree]/Inverter: text \"go\" inside <Inverter>: a node "
                                     "has attributes and child elements only"});
  EXPECT_EQ(readProblems("<BehaviorTree><AlwaysSuccess><![CDATA[x]]></AlwaysSuccess></BehaviorTree>"),
            std::vector<std::string>{"t.xml:1: /BehaviorTree[MainTree]/AlwaysSuccess: CDATA \"x\" inside "
                                     "<AlwaysSuccess>: a node has attributes and child elements only"});
  EXPECT_EQ(readProblems("<BehaviorTree>x<AlwaysSuccess/></BehaviorTree>"),
            std::vector<std::string>{"t.xml:1: /BehaviorTree[MainTree]: text \"x\" inside <BehaviorTree>: a node has "
                                     "attributes and child elements only"});
  const std::string withNul = std::string("<BehaviorTree><AlwaysSuccess/></BehaviorTree>\n\n") + '\0' + "<Oops/>";
  EXPECT_EQ(readProblems(withNul),
            std::vector<std::string>{"t.xml:3: malformed XML: a NUL byte (a file of text holds none; nothing after "
                                     "it can be read)"});
}

TEST(HostileTreeTest, AnElementWithAHundredThousandAttributesIsRefusedBeforeParsing) {
  // Once a minute: tinyxml2 compares every attribute with every earlier one.
  std::string text = "<BehaviorTree>\n<AlwaysSuccess";
  for (int k = 0; k < 100000; ++k) text += " x" + std::to_string(k) + "=\"1\"";
  text += "/></BehaviorTree>";
  EXPECT_EQ(readProblems(text), std::vector<std::string>{"t.xml:2: malformed XML: an element with more than 1000 "
                                                         "attributes (--max-attributes raises the limit)"});
  // '=' in values, comments and CDATA is not counted.
  std::string fine = "<BehaviorTree><!-- a=1 b=2 --><AlwaysSuccess name=\"";
  for (int k = 0; k < 2000; ++k) fine += "=";
  EXPECT_TRUE(readProblems(fine + "\"/></BehaviorTree>").empty());
}

TEST(HostileTreeTest, ASignAfterASignIsNotANumber) {
  EXPECT_EQ(readProblems("<BehaviorTree><Mulav arg0=\"{vvote}\" arg1=\"{vzero}\" arg2=\"+-1\" arg3=\"{vprox}\"/>"
                         "</BehaviorTree>"),
            std::vector<std::string>{"t.xml:1: /BehaviorTree[MainTree]/Mulav: arg2 must be a real number, got \"+-1\""});
  EXPECT_EQ(readProblems("<BehaviorTree><Movcs arg0=\"{pvote}\" arg1=\"+-1\"/></BehaviorTree>"),
            std::vector<std::string>{
                "t.xml:1: /BehaviorTree[MainTree]/Movcs: arg1 must be an integer in -128..127, got \"+-1\""});
  EXPECT_TRUE(readProblems("<BehaviorTree><Movcs arg0=\"{pvote}\" arg1=\"+1\"/></BehaviorTree>").empty());
}

}  // namespace
}  // namespace swarmbt
