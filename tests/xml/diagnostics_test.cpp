// Every bad input of issue 2 gets one exact diagnostic `FILE:LINE: PATH: message`, and all
// problems of a file are reported at once (readTreeText, checkElement, buildTree).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bt/file_io.h"
#include "tests/xml/xml_test_util.h"
#include "xml/suggestion.h"

namespace swarmbt {
namespace {

using test_support::readProblems;
using test_support::shippedLibrary;
using Lines = std::vector<std::string>;

/// The problems of a bare tree holding `element` on line 2 of the file bad.xml.
Lines bad(const std::string& element) { return readProblems("<BehaviorTree>\n" + element + "\n</BehaviorTree>\n", "bad.xml"); }

/// The one diagnostic expected for `element`, at line 2 with the path /BehaviorTree[MainTree]/`path`.
Lines one(const std::string& path, const std::string& message) {
  return {"bad.xml:2: /BehaviorTree[MainTree]/" + path + ": " + message};
}

// ---------------------------------------------------------------- the file itself

TEST(DiagnosticsTest, MalformedXml) {
  EXPECT_EQ(readProblems("<root>\n  <BehaviorTree ID=\"A\">\n    <Mulav arg0=\"{vvote}\">\n  </BehaviorTree>\n</root>\n", "bad.xml"),
            Lines{"bad.xml:3: malformed XML: a closing tag does not match its opening tag"});
  EXPECT_EQ(readProblems("<root>\n<BehaviorTree ID=\"a>\n", "bad.xml"),
            Lines{"bad.xml:2: malformed XML: an attribute is badly formed"});
  EXPECT_EQ(readProblems("hello world\n", "bad.xml"),
            Lines{"bad.xml:1: malformed XML: text outside the elements cannot be read"});
  EXPECT_EQ(readProblems("<root>\n<!-- unclosed\n", "bad.xml"), Lines{"bad.xml:2: malformed XML: a comment is not closed"});
  EXPECT_EQ(readProblems("<root>\n\n<BehaviorTree>\n<AlwaysSuccess/>\n", "bad.xml"),
            Lines{"bad.xml:3: malformed XML: the document cannot be parsed"});
}

TEST(DiagnosticsTest, ElementsNestedTooDeep) {
  std::string text = "<BehaviorTree>\n";
  for (int i = 0; i < 5000; ++i) text += "<Inverter>";
  const Lines problems = readProblems(text, "bad.xml");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], "bad.xml:2: malformed XML: elements are nested more than " +
                            std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) + " deep");  // 100 in tinyxml2 9
}

TEST(DiagnosticsTest, EmptyFile) {
  const Lines expected{"bad.xml: empty file: expected an XML document with <root> or <BehaviorTree>"};
  EXPECT_EQ(readProblems("", "bad.xml"), expected);
  EXPECT_EQ(readProblems("  \n\n\t", "bad.xml"), expected);
}

TEST(DiagnosticsTest, AFileWithoutAnElement) {
  // tinyxml2 parses these without an error and without a document element.
  const Lines expected{"bad.xml: no element in the file: expected <root> or <BehaviorTree>"};
  EXPECT_EQ(readProblems("<!-- only a comment -->\n", "bad.xml"), expected);
  EXPECT_EQ(readProblems("<?xml version=\"1.0\"?>\n", "bad.xml"), expected);
}

TEST(DiagnosticsTest, MissingFile) {
  const std::string path = (std::filesystem::temp_directory_path() / "swarmbt-no-such-dir/none.xml").string();
  bt::Diagnostics out;
  EXPECT_FALSE(xml::readTreeFile(path, shippedLibrary(), out));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].format(), path + ": cannot read the file: No such file or directory");
}

TEST(DiagnosticsTest, ReadTreeFileNamesTheFileInEveryDiagnostic) {
  const auto dir = std::filesystem::temp_directory_path() / ("swarmbt-xmltests-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "tree.xml").string();
  ASSERT_TRUE(bt::writeFileAtomic(path, "<BehaviorTree>\n  <Mulav arg0=\"{vvote}\" arg1=\"{vhome}\" arg2=\"{vprox}\" "
                                        "arg3=\"{vprox}\"/>\n</BehaviorTree>\n"));
  bt::Diagnostics out;
  EXPECT_FALSE(xml::readTreeFile(path, shippedLibrary(), out));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].format(), path + ":2: /BehaviorTree[MainTree]/Mulav: arg2 must be a real number, got \"{vprox}\"");
  std::filesystem::remove_all(dir);
}

TEST(DiagnosticsTest, TheDocumentElementMustBeRootOrBehaviorTree) {
  EXPECT_EQ(readProblems("<tree><AlwaysSuccess/></tree>", "bad.xml"),
            Lines{"bad.xml:1: /tree: expected <root> or <BehaviorTree> as the document element, got <tree>"});
}

TEST(DiagnosticsTest, NoTreeInTheRoot) {
  EXPECT_EQ(readProblems("<root main_tree_to_execute=\"A\">\n</root>\n", "bad.xml"),
            Lines{"bad.xml:1: no <BehaviorTree> in the file"});
}

TEST(DiagnosticsTest, NoMainTree) {
  EXPECT_EQ(readProblems("<root>\n  <BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n  <BehaviorTree "
                         "ID=\"B\"><AlwaysSuccess/></BehaviorTree>\n</root>\n",
                         "bad.xml"),
            Lines{"bad.xml:1: several trees, no main_tree_to_execute, no MainTree and not exactly one tree that no "
                  "other uses: say which tree runs"});
}

TEST(DiagnosticsTest, WithoutMainTreeToExecuteTheTreeNoOtherUsesRuns) {
  // Groot 2 saves a file of several trees without main_tree_to_execute (issue 30 item 1).
  const std::string groot2 = "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Search\"><Stop/></BehaviorTree>\n"
                             "  <BehaviorTree ID=\"Top\"><Sequence><SubTree ID=\"Search\"/><SubTree ID=\"Other\"/></Sequence></BehaviorTree>\n"
                             "  <BehaviorTree ID=\"Other\"><Stop/></BehaviorTree>\n</root>\n";
  auto doc = test_support::readGood(groot2);
  ASSERT_TRUE(doc);
  EXPECT_EQ(doc->mainTreeId(), "Top");
  // Two unused trees: MainTree if there is one.
  const std::string two = "<root>\n  <BehaviorTree ID=\"A\"><Stop/></BehaviorTree>\n"
                          "  <BehaviorTree ID=\"MainTree\"><Stop/></BehaviorTree>\n</root>\n";
  doc = test_support::readGood(two);
  ASSERT_TRUE(doc);
  EXPECT_EQ(doc->mainTreeId(), "MainTree");
}

TEST(DiagnosticsTest, UnknownMainTreeToExecute) {
  const Lines expected{"bad.xml:1: main_tree_to_execute names no tree: \"C\""};
  EXPECT_EQ(readProblems("<root main_tree_to_execute=\"C\">\n  <BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n"
                         "  <BehaviorTree ID=\"B\"><AlwaysSuccess/></BehaviorTree>\n</root>\n",
                         "bad.xml"),
            expected);
  // Version 4 root, one tree.
  EXPECT_EQ(readProblems("<root BTCPP_format=\"4\" main_tree_to_execute=\"C\">\n  <BehaviorTree "
                         "ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n</root>\n",
                         "bad.xml"),
            expected);
}

TEST(DiagnosticsTest, BadTreesAndRootContents) {
  EXPECT_EQ(readProblems("<root BTCPP_format=\"5\"><BehaviorTree><AlwaysSuccess/></BehaviorTree></root>", "bad.xml"),
            Lines{"bad.xml:1: BTCPP_format must be 3 or 4, got \"5\""});
  EXPECT_EQ(readProblems("<root><BehaviorTree ID=\"A\"><AlwaysSuccess/><AlwaysFailure/></BehaviorTree></root>", "bad.xml"),
            Lines{"bad.xml:1: /BehaviorTree[A]: <BehaviorTree> must have exactly one child node, has 2"});
  EXPECT_EQ(readProblems("<root><BehaviorTree ID=\"A\"></BehaviorTree></root>", "bad.xml"),
            Lines{"bad.xml:1: /BehaviorTree[A]: <BehaviorTree> must have exactly one child node, has 0"});
  EXPECT_EQ(readProblems("<root main_tree_to_execute=\"A\">\n<BehaviorTree ID=\"A\"><Stop/></BehaviorTree>\n"
                         "<BehaviorTree ID=\"A\"><Stop/></BehaviorTree>\n<Foo/>\n</root>",
                         "bad.xml"),
            (Lines{"bad.xml:4: /Foo: unexpected element <Foo> in <root>: expected <BehaviorTree>",
                   "bad.xml:3: /BehaviorTree[A]: two trees have the ID \"A\""}));
  EXPECT_EQ(readProblems("<root main_tree_to_execute=\"A\">\n<BehaviorTree ID=\"A\"><SubTree ID=\"B\"/></BehaviorTree>\n"
                         "<BehaviorTree><Stop/></BehaviorTree>\n</root>",
                         "bad.xml"),
            (Lines{"bad.xml:3: /BehaviorTree: <BehaviorTree> needs an ID when the file has several trees",
                   "bad.xml:2: /BehaviorTree[A]/SubTree: SubTree names no tree: \"B\""}));
  // A problem with the file's structure does not hide the problems inside its trees.
  EXPECT_EQ(readProblems("<root main_tree_to_execute=\"X\">\n<BehaviorTree ID=\"A\">\n<Mulav arg0=\"{vprox}\" arg1=\"{vzero}\" "
                         "arg2=\"1.000\" arg3=\"{vzero}\"/>\n</BehaviorTree>\n</root>",
                         "bad.xml"),
            (Lines{"bad.xml:1: main_tree_to_execute names no tree: \"X\"",
                   "bad.xml:3: /BehaviorTree[A]/Mulav: arg0 is written, but {vprox} is read-only"}));
  EXPECT_EQ(readProblems("<BehaviorTree ID=\"A\" foo=\"1\"><Stop/></BehaviorTree>", "bad.xml"),
            Lines{"bad.xml:1: /BehaviorTree[A]: unknown attribute foo on <BehaviorTree>"});
}

TEST(DiagnosticsTest, ASecondDocumentElementIsAnError) {
  // XML allows one document element; a second tree after a bare <BehaviorTree> would be lost.
  EXPECT_EQ(readProblems("<BehaviorTree><Stop/></BehaviorTree>\n<BehaviorTree><Home/></BehaviorTree>\n", "bad.xml"),
            Lines{"bad.xml:2: malformed XML: a second document element <BehaviorTree> (a file holds one <root> or one "
                  "<BehaviorTree>)"});
  EXPECT_EQ(readProblems("<root><BehaviorTree><Stop/></BehaviorTree></root>\n<!-- c -->\n<root/>\n", "bad.xml"),
            Lines{"bad.xml:3: malformed XML: a second document element <root> (a file holds one <root> or one "
                  "<BehaviorTree>)"});
}

// ---------------------------------------------------------------- nodes

TEST(DiagnosticsTest, UnknownNodeName) {
  EXPECT_EQ(bad("<Mulavv/>"), one("Mulavv", "unknown node <Mulavv> (did you mean Mulav?)"));
  EXPECT_EQ(bad("<mulav/>"), one("mulav", "unknown node <mulav> (did you mean Mulav?)"));
  EXPECT_EQ(bad("<Atraction arg0=\"1\"/>"), one("Atraction", "unknown node <Atraction> (did you mean Attraction?)"));
  EXPECT_EQ(bad("<Zorglub/>"), one("Zorglub", "unknown node <Zorglub>"));
  // Two swapped letters are one edit (issue 30 item 6: "Itme" used to suggest Home).
  EXPECT_EQ(bad("<Itme arg0=\"1\"/>"), one("Itme", "unknown node <Itme> (did you mean Item?)"));
  EXPECT_EQ(bad("<Ssequence/>"), one("Ssequence", "unknown node <Ssequence> (did you mean Sequence?)"));
  EXPECT_EQ(bad("<Parallel><Stop/></Parallel>"), one("Parallel", "Parallel nodes are not supported (SPEC §2)"));
  // The children of an unknown node are still checked.
  EXPECT_EQ(bad("<Sequense><Movcs arg0=\"{vvote}\" arg1=\"1\"/></Sequense>"),
            (Lines{"bad.xml:2: /BehaviorTree[MainTree]/Sequense: unknown node <Sequense> (did you mean Sequence?)",
                   "bad.xml:2: /BehaviorTree[MainTree]/Sequense/Movcs: arg0 must be a scalar entry, but {vvote} is a vector"}));
}

TEST(DiagnosticsTest, MisspeltEntriesAndMainTreesGetASuggestion) {
  EXPECT_EQ(bad("<Mulav arg0=\"{vvote}\" arg1=\"{vlfit}\" arg2=\"1\" arg3=\"{vzero}\"/>"),
            one("Mulav", "arg1: unknown blackboard entry {vlfit} (did you mean vlift?)"));
  EXPECT_EQ(bad("<Movcs arg0=\"{pvot}\" arg1=\"1\"/>"), one("Movcs", "arg0: unknown blackboard entry {pvot} (did you mean pvote?)"));
  EXPECT_EQ(bad("<Movcs arg0=\"{zorglub}\" arg1=\"1\"/>"), one("Movcs", "arg0: unknown blackboard entry {zorglub}"));
  EXPECT_EQ(readProblems("<root main_tree_to_execute=\"Mian\">\n<BehaviorTree ID=\"Main\"><Stop/></BehaviorTree>\n"
                         "<BehaviorTree ID=\"Other\"><Stop/></BehaviorTree>\n</root>\n",
                         "bad.xml"),
            Lines{"bad.xml:1: main_tree_to_execute names no tree: \"Mian\" (did you mean Main?)"});
}

TEST(DiagnosticsTest, EditDistanceCountsSwapsAsOneAndIgnoresCase) {
  EXPECT_EQ(xml::editDistance("Itme", "Item"), 1u);
  EXPECT_EQ(xml::editDistance("Itme", "Home"), 2u);
  EXPECT_EQ(xml::editDistance("mulav", "Mulav"), 0u);
  EXPECT_EQ(xml::editDistance("", "abc"), 3u);
  EXPECT_EQ(xml::editDistance("ca", "abc"), 3u);  // optimal string alignment: no edit of a swapped pair
  EXPECT_EQ(xml::closestName("Stpo", {"Home", "Stop", "Step"}), "Stop");
  EXPECT_EQ(xml::closestName(std::string(1000000, 'x'), {"Stop"}), "");  // measured only when near in length
}

TEST(DiagnosticsTest, WrongNumberOfArguments) {
  EXPECT_EQ(bad("<Movcs arg0=\"{pvote}\"/>"), one("Movcs", "missing arg1: Movcs takes 2 arguments (arg0..arg1)"));
  EXPECT_EQ(bad("<Movcs arg0=\"{pvote}\" arg1=\"3\" arg2=\"4\"/>"),
            one("Movcs", "unexpected attribute arg2: Movcs takes 2 arguments (arg0..arg1)"));
  EXPECT_EQ(bad("<Mulav/>"), (Lines{"bad.xml:2: /BehaviorTree[MainTree]/Mulav: missing arg0: Mulav takes 4 arguments (arg0..arg3)",
                                   "bad.xml:2: /BehaviorTree[MainTree]/Mulav: missing arg1: Mulav takes 4 arguments (arg0..arg3)",
                                   "bad.xml:2: /BehaviorTree[MainTree]/Mulav: missing arg2: Mulav takes 4 arguments (arg0..arg3)",
                                   "bad.xml:2: /BehaviorTree[MainTree]/Mulav: missing arg3: Mulav takes 4 arguments (arg0..arg3)"}));
  EXPECT_EQ(bad("<AlwaysSuccess arg0=\"1\"/>"), one("AlwaysSuccess", "unexpected attribute arg0: AlwaysSuccess takes no arguments"));
  EXPECT_EQ(bad("<Repeat><Stop/></Repeat>"), one("Repeat", "missing arg0: Repeat takes 1 argument (arg0)"));
}

TEST(DiagnosticsTest, AMissingOrExtraArgN) {
  EXPECT_EQ(bad("<Mulav arg0=\"{vvote}\" arg1=\"{vzero}\" arg3=\"{vprox}\"/>"),
            one("Mulav", "missing arg2: Mulav takes 4 arguments (arg0..arg3)"));
  EXPECT_EQ(bad("<Movcv arg0=\"{vvote}\" arg1=\"0\" arg7=\"0\"/>"),
            one("Movcv", "unexpected attribute arg7: Movcv takes 2 arguments (arg0..arg1)"));
  EXPECT_EQ(bad("<Movcv arg0=\"{vvote}\" arg1=\"0\" foo=\"0\"/>"),
            one("Movcv", "unknown attribute foo (Movcv takes 2 arguments (arg0..arg1))"));
  EXPECT_EQ(bad("<Movcv arg0=\"{vvote}\" arg1=\"0\" ID=\"x\"/>"),
            one("Movcv", "unknown attribute ID (Movcv takes 2 arguments (arg0..arg1))"));
}

TEST(DiagnosticsTest, ABlackboardNameWhereALiteralIsNeeded) {
  EXPECT_EQ(bad("<Mulav arg0=\"{vvote}\" arg1=\"{vhome}\" arg2=\"{vprox}\" arg3=\"{vprox}\"/>"),
            one("Mulav", "arg2 must be a real number, got \"{vprox}\""));
  EXPECT_EQ(bad("<Movcs arg0=\"{pvote}\" arg1=\"{sn}\"/>"), one("Movcs", "arg1 must be an integer in -128..127, got \"{sn}\""));
  EXPECT_EQ(bad("<Ifprob arg0=\"{sn}\" arg1=\"{sn}\" arg2=\"0\"/>"),
            one("Ifprob", "arg1 must be a 5.3 fixed-point number (a multiple of 0.125 in -16.000..15.875), got \"{sn}\""));
  EXPECT_EQ(bad("<Repeat arg0=\"{sscr}\"><Stop/></Repeat>"), one("Repeat", "arg0 must be an integer in 1..100, got \"{sscr}\""));
}

TEST(DiagnosticsTest, ALiteralWhereABlackboardNameIsNeeded) {
  EXPECT_EQ(bad("<Mulav arg0=\"1\" arg1=\"{vhome}\" arg2=\"1\" arg3=\"{vprox}\"/>"),
            one("Mulav", "arg0 must be a blackboard vector entry such as {vvote}, got \"1\""));
  EXPECT_EQ(bad("<Mulav arg0=\"{vvote}\" arg1=\"{vhome}\" arg2=\"1\" arg3=\"[1;0]\"/>"),
            one("Mulav", "arg3 must be a blackboard vector entry such as {vvote}, got \"[1;0]\""));
  EXPECT_EQ(bad("<Ifprob arg0=\"2\" arg1=\"1\" arg2=\"0\"/>"),
            one("Ifprob", "arg0 must be a blackboard scalar entry such as {pvote}, got \"2\""));
  EXPECT_EQ(bad("<Movcs arg0=\"vvote\" arg1=\"1\"/>"),
            one("Movcs", "arg0 must be a blackboard scalar entry such as {pvote}, got \"vvote\""));
}

TEST(DiagnosticsTest, NotAValueAtAll) {
  EXPECT_EQ(bad("<Mulav arg0=\"{vvote}\" arg1=\"{vhome}\" arg2=\"abc\" arg3=\"{vprox}\"/>"),
            one("Mulav", "arg2 must be a real number, got \"abc\""));
  EXPECT_EQ(bad("<Mulav arg0=\"{vvote}\" arg1=\"{vhome}\" arg2=\"\" arg3=\"{vprox}\"/>"),
            one("Mulav", "arg2 must be a real number, got \"\""));
  EXPECT_EQ(bad("<Mulav arg0=\"{vvote}\" arg1=\"{vhome}\" arg2=\"nan\" arg3=\"{vprox}\"/>"),
            one("Mulav", "arg2 must be a real number, got \"nan\""));
  EXPECT_EQ(bad("<Mulav arg0=\"{vvote\" arg1=\"{vhome}\" arg2=\"1\" arg3=\"{vprox}\"/>"),
            one("Mulav", "arg0 must be a blackboard vector entry such as {vvote}, got \"{vvote\""));
}

TEST(DiagnosticsTest, AnUnknownEntry) {
  EXPECT_EQ(bad("<Ifprob arg0=\"{snn}\" arg1=\"1\" arg2=\"0\"/>"), one("Ifprob", "arg0: unknown blackboard entry {snn} (did you mean sn?)"));
  EXPECT_EQ(bad("<Mulav arg0=\"{vvote}\" arg1=\"{Vhome}\" arg2=\"1\" arg3=\"{vprox}\"/>"),
            one("Mulav", "arg1: unknown blackboard entry {Vhome} (did you mean vhome?)"));
}

TEST(DiagnosticsTest, AScalarEntryWhereAVectorIsNeededAndTheReverse) {
  EXPECT_EQ(bad("<Mulav arg0=\"{vvote}\" arg1=\"{vhome}\" arg2=\"1\" arg3=\"{sn}\"/>"),
            one("Mulav", "arg3 must be a vector entry, but {sn} is a scalar"));
  EXPECT_EQ(bad("<Movcv arg0=\"{pvote}\" arg1=\"0\"/>"), one("Movcv", "arg0 must be a vector entry, but {pvote} is a scalar"));
  EXPECT_EQ(bad("<Ifprob arg0=\"{vprox}\" arg1=\"1\" arg2=\"0\"/>"),
            one("Ifprob", "arg0 must be a scalar entry, but {vprox} is a vector"));
  EXPECT_EQ(bad("<Movcs arg0=\"{vscr}\" arg1=\"1\"/>"), one("Movcs", "arg0 must be a scalar entry, but {vscr} is a vector"));
}

TEST(DiagnosticsTest, WritingAReadOnlyEntry) {
  EXPECT_EQ(bad("<Mulav arg0=\"{vprox}\" arg1=\"{vhome}\" arg2=\"-5.000\" arg3=\"{vprox}\"/>"),
            one("Mulav", "arg0 is written, but {vprox} is read-only"));
  EXPECT_EQ(bad("<Movcs arg0=\"{szero}\" arg1=\"1\"/>"), one("Movcs", "arg0 is written, but {szero} is read-only"));
  EXPECT_EQ(bad("<Movcv arg0=\"{vzero}\" arg1=\"1\"/>"), one("Movcv", "arg0 is written, but {vzero} is read-only"));
  EXPECT_EQ(bad("<Mulas arg0=\"{sn}\" arg1=\"{sn}\" arg2=\"1\" arg3=\"{sn}\"/>"),
            one("Mulas", "arg0 is written, but {sn} is read-only"));
}

TEST(DiagnosticsTest, I8OutOfRange) {
  EXPECT_EQ(bad("<Ifsect arg0=\"{vprox}\" arg1=\"0\" arg2=\"128\"/>"), one("Ifsect", "arg2 must be an integer in -128..127, got \"128\""));
  EXPECT_EQ(bad("<Movcv arg0=\"{vvote}\" arg1=\"-129\"/>"), one("Movcv", "arg1 must be an integer in -128..127, got \"-129\""));
  EXPECT_EQ(bad("<Movcs arg0=\"{pvote}\" arg1=\"1.5\"/>"), one("Movcs", "arg1 must be an integer in -128..127, got \"1.5\""));
  EXPECT_EQ(bad("<Movcs arg0=\"{pvote}\" arg1=\"2.0\"/>"), one("Movcs", "arg1 must be an integer in -128..127, got \"2.0\""));
  EXPECT_EQ(bad("<Movcs arg0=\"{pvote}\" arg1=\"1e2\"/>"), one("Movcs", "arg1 must be an integer in -128..127, got \"1e2\""));
  EXPECT_EQ(bad("<Repeat arg0=\"0\"><Stop/></Repeat>"), one("Repeat", "arg0 must be an integer in 1..100, got \"0\""));
  EXPECT_EQ(bad("<Repeat arg0=\"101\"><Stop/></Repeat>"), one("Repeat", "arg0 must be an integer in 1..100, got \"101\""));
}

TEST(DiagnosticsTest, AFixedPointValueThatIsNotAMultipleOfOneEighth) {
  EXPECT_EQ(bad("<Ifprob arg0=\"{sn}\" arg1=\"5.3\" arg2=\"0\"/>"),
            one("Ifprob", "arg1 must be a multiple of 0.125 (5.3 fixed point), got \"5.3\"; the nearest legal values are 5.250 and 5.375"));
  EXPECT_EQ(bad("<Ifprob arg0=\"{sn}\" arg1=\"1\" arg2=\"-2.2\"/>"),
            one("Ifprob", "arg2 must be a multiple of 0.125 (5.3 fixed point), got \"-2.2\"; the nearest legal values are -2.250 and -2.125"));
  EXPECT_EQ(bad("<Ifprob arg0=\"{sn}\" arg1=\"-0.06\" arg2=\"0\"/>"),
            one("Ifprob", "arg1 must be a multiple of 0.125 (5.3 fixed point), got \"-0.06\"; the nearest legal values are -0.125 and 0.000"));
  EXPECT_EQ(bad("<NeighbourCount arg0=\"0.3\" arg1=\"1\"/>"),
            one("NeighbourCount", "arg0 must be a multiple of 0.125 (5.3 fixed point), got \"0.3\"; the nearest legal values are 0.250 and 0.375"));
}

TEST(DiagnosticsTest, AFixedPointValueOutOfRange) {
  EXPECT_EQ(bad("<Ifprob arg0=\"{sn}\" arg1=\"16\" arg2=\"0\"/>"),
            one("Ifprob", "arg1 must be in -16.000..15.875 (5.3 fixed point), got \"16\"; the nearest legal value is 15.875"));
  EXPECT_EQ(bad("<Ifprob arg0=\"{sn}\" arg1=\"1\" arg2=\"-16.5\"/>"),
            one("Ifprob", "arg2 must be in -16.000..15.875 (5.3 fixed point), got \"-16.5\"; the nearest legal value is -16.000"));
  EXPECT_EQ(bad("<Ifprob arg0=\"{sn}\" arg1=\"1e9\" arg2=\"0\"/>"),
            one("Ifprob", "arg1 must be in -16.000..15.875 (5.3 fixed point), got \"1e9\"; the nearest legal value is 15.875"));
}

TEST(DiagnosticsTest, DecoratorChildren) {
  EXPECT_EQ(bad("<Inverter/>"), one("Inverter", "Inverter is a decorator and must have exactly one child, has 0"));
  EXPECT_EQ(bad("<ForceSuccess><Stop/><Home/></ForceSuccess>"),
            one("ForceSuccess", "ForceSuccess is a decorator and must have exactly one child, has 2"));
  EXPECT_EQ(bad("<Repeat arg0=\"2\"></Repeat>"), one("Repeat", "Repeat is a decorator and must have exactly one child, has 0"));
}

TEST(DiagnosticsTest, AControlNodeWithNoChild) {
  EXPECT_EQ(bad("<Sequence/>"), one("Sequence", "Sequence is a control node and must have at least one child"));
  EXPECT_EQ(bad("<ReactiveFallback><!-- nothing --></ReactiveFallback>"),
            one("ReactiveFallback", "ReactiveFallback is a control node and must have at least one child"));
}

TEST(DiagnosticsTest, LeavesAndBehavioursTakeNoChildren) {
  EXPECT_EQ(bad("<Mulav arg0=\"{vvote}\" arg1=\"{vzero}\" arg2=\"1\" arg3=\"{vzero}\"><Stop/></Mulav>"),
            one("Mulav", "Mulav takes no children, has 1"));
  EXPECT_EQ(bad("<Stop><Home/></Stop>"), one("Stop", "behaviour Stop takes no children, has 1"));
}

// ---------------------------------------------------------------- subtrees

TEST(DiagnosticsTest, ASubTreeThatNamesNoTree) {
  EXPECT_EQ(readProblems(R"(<root main_tree_to_execute="A">
  <BehaviorTree ID="A">
    <Sequence>
      <SubTree ID="B"/>
      <SubTree ID="Z"/>
      <SubTree/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="B">
    <Stop/>
  </BehaviorTree>
</root>
)",
                         "bad.xml"),
            (Lines{"bad.xml:5: /BehaviorTree[A]/Sequence/SubTree[2]: SubTree names no tree: \"Z\"",
                   "bad.xml:6: /BehaviorTree[A]/Sequence/SubTree[3]: SubTree needs an ID naming a BehaviorTree of this file"}));
  // A behaviour's name is no tree.
  EXPECT_EQ(bad("<SubTree ID=\"Exploration\"/>"), one("SubTree", "SubTree names no tree: \"Exploration\""));
}

TEST(DiagnosticsTest, ASubTreeThatRecurses) {
  EXPECT_EQ(readProblems(R"(<root main_tree_to_execute="A">
  <BehaviorTree ID="A">
    <SubTree ID="A"/>
  </BehaviorTree>
</root>
)",
                         "bad.xml"),
            Lines{"bad.xml:3: /BehaviorTree[A]/SubTree: SubTree A recurses (A -> A)"});
  EXPECT_EQ(readProblems(R"(<root main_tree_to_execute="A">
  <BehaviorTree ID="A">
    <Sequence>
      <SubTree ID="B"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="B">
    <Fallback>
      <Stop/>
      <SubTree ID="C"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="C">
    <Inverter>
      <SubTree ID="A"/>
    </Inverter>
  </BehaviorTree>
</root>
)",
                         "bad.xml"),
            Lines{"bad.xml:15: /BehaviorTree[C]/Inverter/SubTree: SubTree A recurses (A -> B -> C -> A)"});
  // A cycle among trees that the main tree does not use is an error too.
  EXPECT_EQ(readProblems(R"(<root main_tree_to_execute="A">
  <BehaviorTree ID="A"><Stop/></BehaviorTree>
  <BehaviorTree ID="B"><SubTree ID="C"/></BehaviorTree>
  <BehaviorTree ID="C"><SubTree ID="B"/></BehaviorTree>
</root>
)",
                         "bad.xml"),
            Lines{"bad.xml:4: /BehaviorTree[C]/SubTree: SubTree B recurses (B -> C -> B)"});
}

TEST(DiagnosticsTest, SubTreePortRemappingIsRefused) {
  EXPECT_EQ(readProblems("<root main_tree_to_execute=\"A\">\n<BehaviorTree ID=\"A\"><SubTree ID=\"B\" goal=\"{vhome}\"/>"
                         "</BehaviorTree>\n<BehaviorTree ID=\"B\"><Stop/></BehaviorTree>\n</root>",
                         "bad.xml"),
            Lines{"bad.xml:2: /BehaviorTree[A]/SubTree: unknown attribute goal on SubTree (port remapping is not supported; "
                  "every tree shares the robot's blackboard)"});
}

// ---------------------------------------------------------------- behaviours

TEST(DiagnosticsTest, ABehaviourWithWrongArguments) {
  EXPECT_EQ(bad("<Attraction/>"), one("Attraction", "missing arg0: Attraction takes 1 argument (arg0)"));
  EXPECT_EQ(bad("<Attraction arg0=\"1\" arg1=\"2\"/>"), one("Attraction", "unexpected attribute arg1: Attraction takes 1 argument (arg0)"));
  EXPECT_EQ(bad("<Attraction arg0=\"7\"/>"), one("Attraction", "arg0 must be a real number in [-5.000, 5.000], got \"7\""));
  EXPECT_EQ(bad("<Attraction arg0=\"{sn}\"/>"), one("Attraction", "arg0 must be a real number, got \"{sn}\""));
  EXPECT_EQ(bad("<NeighbourCount arg0=\"1\"/>"), one("NeighbourCount", "missing arg1: NeighbourCount takes 2 arguments (arg0..arg1)"));
  EXPECT_EQ(bad("<FixedProbability arg0=\"0.3\"/>"),
            one("FixedProbability", "arg0 must be a multiple of 0.125 (5.3 fixed point), got \"0.3\"; the nearest legal values are 0.250 and 0.375"));
  EXPECT_EQ(bad("<Porter arg0=\"abc\"/>"),
            one("Porter", "arg0 must be a 5.3 fixed-point number (a multiple of 0.125 in -16.000..15.875), got \"abc\""));
  EXPECT_EQ(bad("<Exploration arg0=\"1\"/>"), one("Exploration", "unexpected attribute arg0: Exploration takes no arguments"));
  EXPECT_EQ(bad("<Stop foo=\"1\"/>"), one("Stop", "unknown attribute foo (Stop takes no arguments)"));
}

// ---------------------------------------------------------------- explicit syntax

TEST(DiagnosticsTest, ExplicitSyntaxWithAMissingOrWrongId) {
  EXPECT_EQ(readProblems(R"(<root main_tree_to_execute="A">
  <BehaviorTree ID="A">
    <Control ID="ReactiveSequence">
      <Action/>
      <Action ID="ReactiveSequence"><AlwaysSuccess/></Action>
      <Decorator ID="Sequence"><AlwaysSuccess/></Decorator>
      <Control ID="Mulav" arg0="{vvote}" arg1="{vzero}" arg2="1" arg3="{vzero}"/>
      <Condition ID="Attraction" arg0="1"/>
      <Decorator ID="Attraction" arg0="1"/>
    </Control>
  </BehaviorTree>
</root>
)",
                         "bad.xml"),
            (Lines{"bad.xml:4: /BehaviorTree[A]/ReactiveSequence/Action[1]: <Action> needs an ID naming the node",
                   "bad.xml:5: /BehaviorTree[A]/ReactiveSequence/Action[2]: <Action ID=\"ReactiveSequence\">: ReactiveSequence is a Control node",
                   "bad.xml:6: /BehaviorTree[A]/ReactiveSequence/Decorator[1]: <Decorator ID=\"Sequence\">: Sequence is a Control node",
                   "bad.xml:7: /BehaviorTree[A]/ReactiveSequence/Control: <Control ID=\"Mulav\">: Mulav is an Action or Condition node",
                   // The path is taken as the elements are rewritten: the first <Decorator> is a <Sequence> by now.
                   "bad.xml:9: /BehaviorTree[A]/ReactiveSequence/Decorator: <Decorator ID=\"Attraction\">: Attraction is an Action or Condition node"}));
  EXPECT_EQ(bad("<Action ID=\"Nothing\"/>"), one("Nothing", "unknown node <Nothing>"));
}

// ---------------------------------------------------------------- all at once

TEST(DiagnosticsTest, AllProblemsOfAFileAreReportedAtOnce) {
  const std::string text = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveFallback>
      <Avoidance/>
      <ReactiveSequence>
        <Mulav arg0="{vprox}" arg1="{vhome}" arg2="-5.000" arg3="{vprox}"/>
        <Ifprob arg0="{sn}" arg1="5.3" arg2="16"/>
        <SubTree ID="Helper"/>
      </ReactiveSequence>
      <Attraction arg0="9"/>
    </ReactiveFallback>
  </BehaviorTree>
  <BehaviorTree ID="Helper">
    <Sequence>
      <Inverter/>
      <Movcs arg0="{pvote}" arg1="300"/>
      <Unknown/>
    </Sequence>
  </BehaviorTree>
</root>
)";
  const Lines expected{
      "bad.xml:6: /BehaviorTree[Main]/ReactiveFallback/ReactiveSequence/Mulav: arg0 is written, but {vprox} is read-only",
      "bad.xml:7: /BehaviorTree[Main]/ReactiveFallback/ReactiveSequence/Ifprob: arg1 must be a multiple of 0.125 (5.3 fixed "
      "point), got \"5.3\"; the nearest legal values are 5.250 and 5.375",
      "bad.xml:7: /BehaviorTree[Main]/ReactiveFallback/ReactiveSequence/Ifprob: arg2 must be in -16.000..15.875 (5.3 fixed "
      "point), got \"16\"; the nearest legal value is 15.875",
      "bad.xml:10: /BehaviorTree[Main]/ReactiveFallback/Attraction: arg0 must be a real number in [-5.000, 5.000], got \"9\"",
      "bad.xml:15: /BehaviorTree[Helper]/Sequence/Inverter: Inverter is a decorator and must have exactly one child, has 0",
      "bad.xml:16: /BehaviorTree[Helper]/Sequence/Movcs: arg1 must be an integer in -128..127, got \"300\"",
      "bad.xml:17: /BehaviorTree[Helper]/Sequence/Unknown: unknown node <Unknown>",
  };
  EXPECT_EQ(readProblems(text, "bad.xml"), expected);
}

TEST(DiagnosticsTest, ProblemsAreAppendedToWhatIsAlreadyThere) {
  bt::Diagnostics out{{"earlier.xml", 1, "", "an earlier problem"}};
  EXPECT_FALSE(xml::readTreeText("<BehaviorTree><Zorglub/></BehaviorTree>", "bad.xml", shippedLibrary(), out));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].message, "an earlier problem");
  EXPECT_EQ(out[1].format(), "bad.xml:1: /BehaviorTree[MainTree]/Zorglub: unknown node <Zorglub>");
  // And a good file after a bad one is still read.
  EXPECT_TRUE(xml::readTreeText("<BehaviorTree><Stop/></BehaviorTree>", "good.xml", shippedLibrary(), out));
  EXPECT_EQ(out.size(), 2u);
}

// ---------------------------------------------------------------- checkElement and buildTree

TEST(DiagnosticsTest, CheckElementAndBuildTreeReportTheSameProblems) {
  // A detached element (a GP offspring) has line 0 after a clone; the path still locates it.
  tinyxml2::XMLDocument dom;
  ASSERT_EQ(dom.Parse("<Sequence><Movcs arg0=\"{pvote}\" arg1=\"300\"/><Ifsect arg0=\"{sn}\" arg1=\"0\" arg2=\"1\"/></Sequence>"),
            tinyxml2::XML_SUCCESS);
  tinyxml2::XMLDocument clone;
  clone.InsertEndChild(dom.RootElement()->DeepClone(&clone));
  const Lines expected{"gen.xml: /Sequence/Movcs: arg1 must be an integer in -128..127, got \"300\"",
                       "gen.xml: /Sequence/Ifsect: arg0 must be a vector entry, but {sn} is a scalar"};
  bt::Diagnostics checked;
  EXPECT_FALSE(xml::checkElement(*clone.RootElement(), shippedLibrary(), checked, "gen.xml"));
  bt::Diagnostics built;
  EXPECT_EQ(xml::buildTree(*clone.RootElement(), shippedLibrary(), 1, built, "gen.xml"), nullptr);
  Lines a, b;
  for (const auto& d : checked) a.push_back(d.format());
  for (const auto& d : built) b.push_back(d.format());
  EXPECT_EQ(a, expected);
  EXPECT_EQ(b, expected);
}

TEST(DiagnosticsTest, ProblemsInsideAUserBehaviourPointAtTheCall) {
  xml::BehaviourLibrary library = xml::BehaviourLibrary::shipped();
  bt::Diagnostics out;
  ASSERT_TRUE(library.load(R"(<root>
  <BehaviorTree ID="Crowded" kind="Condition" arg0="i8: centre">
    <Ifprob arg0="{sn}" arg1="1" arg2="$arg0"/>
  </BehaviorTree>
  <BehaviorTree ID="VeryCrowded" kind="Condition" arg0="i8: centre">
    <Sequence>
      <Crowded arg0="$arg0"/>
    </Sequence>
  </BehaviorTree>
</root>
)",
                           "mine.xml", out))
      << bt::formatAll(out);
  // 100 is a legal i8 but not a legal 5.3 value, which only the substitution shows.
  EXPECT_EQ(readProblems("<BehaviorTree>\n<Sequence>\n<Crowded arg0=\"3\"/>\n<Crowded arg0=\"100\"/>\n<VeryCrowded "
                         "arg0=\"-100\"/>\n</Sequence>\n</BehaviorTree>\n",
                         "bad.xml", library),
            (Lines{"bad.xml:4: /BehaviorTree[MainTree]/Sequence/Crowded[2]: in behaviour Crowded: arg2 must be in "
                   "-16.000..15.875 (5.3 fixed point), got \"100\"; the nearest legal value is 15.875",
                   "bad.xml:5: /BehaviorTree[MainTree]/Sequence/VeryCrowded: in behaviour VeryCrowded: in behaviour "
                   "Crowded: arg2 must be in -16.000..15.875 (5.3 fixed point), got \"-100\"; the nearest legal value is "
                   "-16.000"}));
}

}  // namespace
}  // namespace swarmbt
