// swarmbt groot / compact: exact output for a sample, the ID scheme of the subtree view, Repeat,
// files saved back from Groot 1, errors, strict XML, and the command-line programs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "bt/file_io.h"
#include "tests/groot/groot_checks.h"
#include "xml/groot_names.h"

namespace swarmbt::testing {
namespace {

using xml::BehaviourView;
using xml::GrootVersion;

const std::string kData = SWARMBT_SOURCE_DIR "/tests/data/groot/";

std::string readData(const std::string& name) {
  const auto text = bt::readTextFile(kData + name);
  EXPECT_TRUE(text) << name;
  return text ? *text : std::string();
}

struct CommandRun {
  int status = -1;
  std::string out, err;
};

/// Runs the swarmbt program in tests/data/groot/ (so that diagnostics name files as given).
/// A scratch folder of this test process (ctest runs the tests of one program in parallel).
std::filesystem::path scratchDir() {
  struct Scratch {
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("swarmbt_groot_test_" + std::to_string(::getpid()));
    Scratch() { std::filesystem::create_directories(dir); }
    ~Scratch() {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  };
  static const Scratch scratch;
  return scratch.dir;
}

CommandRun runSwarmbt(const std::string& args) {
  const std::filesystem::path dir = scratchDir();
  const std::string out = (dir / "stdout").string(), err = (dir / "stderr").string();
  const std::string command = "cd '" + kData + "' && '" SWARMBT_EXE "' " + args + " >'" + out + "' 2>'" + err + "'";
  CommandRun r;
  const int raw = std::system(command.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = bt::readTextFile(out).value_or("");
  r.err = bt::readTextFile(err).value_or("");
  return r;
}

std::string goldenName(const xml::GrootOptions& o) {
  return "sample.groot" + std::to_string(static_cast<int>(o.version)) + "." + std::string(xml::toString(o.behaviours)) +
         ".xml";
}

TEST(GrootExport, SampleGivesTheCommittedFiles) {
  const std::string sample = readData("sample.xml");
  for (const xml::GrootOptions& mode : allGrootModes())
    EXPECT_EQ(grootText(sample, mode, "sample.xml"), readData(goldenName(mode))) << modeName(mode);
}

TEST(GrootExport, Groot1UsesExplicitSyntaxAndSharedBlackboards) {
  const std::string out = readData("sample.groot1.leaf.xml");
  EXPECT_NE(out.find("<root main_tree_to_execute=\"MainTree\">"), std::string::npos);
  EXPECT_EQ(out.find("BTCPP_format=\""), std::string::npos);
  EXPECT_NE(out.find("<Action ID=\"Mulav\" arg0=\"{vvote}\" arg1=\"{vlift}\" arg2=\"-5.000\" arg3=\"{vprox}\"/>"),
            std::string::npos);
  EXPECT_NE(out.find("<Condition ID=\"Ifsect\" arg0=\"{vattr}\" arg1=\"0\" arg2=\"64\"/>"), std::string::npos);
  EXPECT_NE(out.find("<Action ID=\"Attraction\" name=\"towards &amp; with\" arg0=\"2.500\"/>"), std::string::npos);
  EXPECT_NE(out.find("<Condition ID=\"Porter\" arg0=\"1.000\"/>"), std::string::npos);
  EXPECT_NE(out.find("<SubTree ID=\"Search\" name=\"search\" __shared_blackboard=\"true\"/>"), std::string::npos);
  EXPECT_NE(out.find("<ReactiveFallback name=\"top\">"), std::string::npos);
  EXPECT_NE(out.find("<AlwaysSuccess/>"), std::string::npos);
}

TEST(GrootExport, Groot2UsesCompactSyntaxAndAutoremap) {
  const std::string file = readData("sample.groot2.leaf.xml");
  const std::string out = file.substr(0, file.find("<TreeNodesModel>"));  // the trees
  EXPECT_NE(out.find("<root BTCPP_format=\"4\" main_tree_to_execute=\"MainTree\">"), std::string::npos);
  EXPECT_EQ(out.find("<Action ID="), std::string::npos);
  EXPECT_EQ(out.find("<Condition ID="), std::string::npos);
  EXPECT_NE(out.find("<Attraction name=\"towards &amp; with\" arg0=\"2.500\"/>"), std::string::npos);
  EXPECT_NE(out.find("<Mulav arg0=\"{vvote}\" arg1=\"{vlift}\" arg2=\"-5.000\" arg3=\"{vprox}\"/>"), std::string::npos);
  EXPECT_NE(out.find("<SubTree ID=\"Search\" name=\"search\" _autoremap=\"true\"/>"), std::string::npos);
}

TEST(GrootExport, RepeatIsWrittenRepeatiAndComesBack) {
  const std::string tree =
      "<root><BehaviorTree ID=\"T\"><Repeat name=\"thrice\" arg0=\"3\"><Movcs arg0=\"{pvote}\" arg1=\"5\"/></Repeat>"
      "</BehaviorTree></root>";
  const std::string g1 = grootText(tree, {GrootVersion::Groot1, BehaviourView::Leaf});
  const std::string g2 = grootText(tree, {GrootVersion::Groot2, BehaviourView::Leaf});
  EXPECT_NE(g1.find("<Decorator ID=\"Repeati\" name=\"thrice\" arg0=\"3\">"), std::string::npos) << g1;
  EXPECT_NE(g2.find("<Repeati name=\"thrice\" arg0=\"3\">"), std::string::npos) << g2;
  const std::string model =
      "    <Decorator ID=\"Repeati\">\n"
      "      <input_port name=\"arg0\" type=\"int\">arg0: n, number of child successes (n100)</input_port>\n";
  EXPECT_NE(g1.find(model), std::string::npos) << g1;
  EXPECT_NE(g2.find(model), std::string::npos) << g2;
  EXPECT_EQ(g1.find("num_cycles="), std::string::npos);  // the model of Repeati names it, as another node's
  const std::string expected =
      "<root main_tree_to_execute=\"T\">\n"
      "  <BehaviorTree ID=\"T\">\n"
      "    <Repeat name=\"thrice\" arg0=\"3\">\n"
      "      <Movcs arg0=\"{pvote}\" arg1=\"5\"/>\n"
      "    </Repeat>\n"
      "  </BehaviorTree>\n"
      "</root>\n";
  EXPECT_EQ(compactText(g1), expected);
  EXPECT_EQ(compactText(g2), expected);
}

TEST(GrootExport, ModelOfAPrimitiveNode) {
  const std::string out = grootText("<BehaviorTree><Rotav arg0=\"{vscr}\" arg1=\"{vhome}\" arg2=\"-3\" arg3=\"{vprox}\"/></BehaviorTree>",
                                    {GrootVersion::Groot1, BehaviourView::Leaf});
  EXPECT_EQ(out,
            "<!-- Written by swarmbt groot for Groot 1 (behaviours: leaf; source BTCPP_format: none). Convert back "
            "with: swarmbt compact FILE -->\n"
            "<root main_tree_to_execute=\"MainTree\">\n"
            "  <BehaviorTree ID=\"MainTree\">\n"
            "    <Action ID=\"Rotav\" arg0=\"{vscr}\" arg1=\"{vhome}\" arg2=\"-3\" arg3=\"{vprox}\"/>\n"
            "  </BehaviorTree>\n"
            "  <TreeNodesModel>\n"
            "    <Action ID=\"Rotav\">\n"
            "      <output_port name=\"arg0\" type=\"Vector\">arg0: d, vector entry written (V!)</output_port>\n"
            "      <input_port name=\"arg1\" type=\"Vector\">arg1: s1, vector entry read (V)</input_port>\n"
            "      <input_port name=\"arg2\" type=\"int\">arg2: i, rotation pi*i/128 (angle8)</input_port>\n"
            "      <input_port name=\"arg3\" type=\"Vector\">arg3: s2, vector entry read (V)</input_port>\n"
            "      <MetadataFields>\n"
            "        <Metadata description=\"d &lt;- s1 + R(s2, pi*i/128)\"/>\n"
            "      </MetadataFields>\n"
            "    </Action>\n"
            "  </TreeNodesModel>\n"
            "</root>\n");
}

TEST(GrootExport, EveryReferencedTreeIsDeclared) {
  // Groot 1 builds the model of an undeclared SubTree from its attributes, which would make
  // __shared_blackboard a port to edit; a declared model has only the ports it declares.
  const std::string tree =
      "<root main_tree_to_execute=\"A\"><BehaviorTree ID=\"A\"><ReactiveSequence><SubTree ID=\"B\"/><SubTree ID=\"B\"/>"
      "<Home/></ReactiveSequence></BehaviorTree><BehaviorTree ID=\"B\"><Stop/></BehaviorTree></root>";
  for (const xml::GrootOptions& mode : allGrootModes()) {
    if (mode.behaviours == BehaviourView::Inline) continue;  // inline has no SubTree left
    const std::string out = grootText(tree, mode);
    const std::string model = out.substr(out.find("<TreeNodesModel>"));
    EXPECT_NE(model.find("    <SubTree ID=\"B\"/>\n"), std::string::npos) << modeName(mode) << out;
    EXPECT_EQ(model.find("__shared_blackboard"), std::string::npos) << modeName(mode);
    EXPECT_EQ(model.find("<SubTree ID=\"B\"/>"), model.rfind("<SubTree ID=\"B\"/>")) << "declared once";
    // A behaviour's tree, with its description (and its parameters as ports: none here).
    if (mode.behaviours == BehaviourView::Subtree)
      EXPECT_NE(model.find("    <SubTree ID=\"Home\">\n      <MetadataFields>\n"), std::string::npos) << modeName(mode) << out;
    else
      EXPECT_EQ(model.find("<SubTree ID=\"Home\""), std::string::npos) << modeName(mode);
  }
}

TEST(GrootExport, BuiltinNodesAreNotDeclared) {
  const std::string out = grootText(
      "<BehaviorTree><Fallback><ForceSuccess><AlwaysFailure/></ForceSuccess><ForceFailure><AlwaysSuccess/>"
      "</ForceFailure><Inverter><AlwaysSuccess/></Inverter><ReactiveFallback><AlwaysSuccess/></ReactiveFallback>"
      "</Fallback></BehaviorTree>",
      {GrootVersion::Groot1, BehaviourView::Leaf});
  EXPECT_NE(out.find("  <TreeNodesModel>\n  </TreeNodesModel>\n"), std::string::npos) << out;
}

TEST(GrootExport, FormatOfTheSourceIsRecordedAndRestored) {
  for (const char* format : {"", " BTCPP_format=\"3\"", " BTCPP_format=\"4\""}) {
    const std::string tree = std::string("<root") + format + " project=\"p\"><BehaviorTree ID=\"T\"><Stop/></BehaviorTree></root>";
    for (const xml::GrootOptions& mode : allGrootModes()) {
      const std::string g = grootText(tree, mode);
      checkGrootFile(g, mode.version, modeName(mode));
      EXPECT_EQ(compactText(g), mode.behaviours == BehaviourView::Inline ? expandText(tree) : fmtText(tree))
          << format << " " << modeName(mode);
    }
  }
}

TEST(GrootHeader, TextAndParse) {
  xml::GrootHeader h{GrootVersion::Groot2, BehaviourView::Subtree, std::string("3")};
  const std::string text = xml::grootHeaderText(h);
  EXPECT_EQ(text,
            " Written by swarmbt groot for Groot 2 (behaviours: subtree; source BTCPP_format: 3). Convert back with: "
            "swarmbt compact FILE ");
  const auto back = xml::parseGrootHeader(text);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->version, GrootVersion::Groot2);
  EXPECT_EQ(back->behaviours, BehaviourView::Subtree);
  EXPECT_EQ(back->source_format, std::optional<std::string>("3"));
  EXPECT_FALSE(xml::parseGrootHeader(" a comment "));
  EXPECT_FALSE(xml::parseGrootHeader(" Written by swarmbt groot for Groot 3 (behaviours: leaf; source BTCPP_format: none). "));
  EXPECT_FALSE(xml::parseGrootHeader(text + "\n second line"));  // the header is one line
  const auto v1 = xml::parseGrootHeader("\t Written by swarmbt groot for Groot 1 (behaviours: inline; source BTCPP_format: none).");
  ASSERT_TRUE(v1);
  EXPECT_EQ(v1->version, GrootVersion::Groot1);
  EXPECT_EQ(v1->behaviours, BehaviourView::Inline);
  EXPECT_FALSE(v1->source_format);
}

// Issue 29, item 2: a comment of 50 KB or more overflowed the stack (std::regex recursed once
// per character). Megabyte comments are read in one pass.
TEST(GrootHeader, AMegabyteCommentIsReadWithoutRecursion) {
  const std::string header = xml::grootHeaderText({GrootVersion::Groot1, BehaviourView::Leaf, std::nullopt});
  const auto long_ = xml::parseGrootHeader(header + std::string(1 << 20, 'x'));
  ASSERT_TRUE(long_);
  EXPECT_EQ(long_->behaviours, BehaviourView::Leaf);
  EXPECT_FALSE(xml::parseGrootHeader(std::string(1 << 20, ' ')));
  EXPECT_FALSE(xml::parseGrootHeader(std::string(1 << 20, 'W')));
}

TEST(GrootComments, WhatXmlForbidsInCommentsIsEscapedAndComesBack) {
  EXPECT_EQ(xml::escapeComment(" plain - text "), " plain - text ");
  EXPECT_EQ(xml::escapeComment(" run --seed 3 & go "), "[escaped by swarmbt] run &#45;-seed 3 &amp; go ");
  EXPECT_EQ(xml::escapeComment("ends -"), "[escaped by swarmbt]ends &#45;");
  EXPECT_EQ(xml::escapeComment("---"), "[escaped by swarmbt]&#45;&#45;&#45;");
  for (const char* text : {" plain ", " run --seed 3 & go ", "ends -", "---", "-", "[escaped by swarmbt]x", "&#45;--"}) {
    const std::string escaped = xml::escapeComment(text);
    EXPECT_EQ(escaped.find("--"), std::string::npos) << text;
    EXPECT_NE(escaped.back(), '-') << text;
    EXPECT_EQ(xml::unescapeComment(escaped), text);
  }
  const std::string tree = "<!-- swarmbt evolve --seed-tree x.xml -->\n<BehaviorTree><!--a--b---><Stop/></BehaviorTree>";
  for (const xml::GrootOptions& mode : allGrootModes()) {
    if (mode.behaviours == BehaviourView::Inline) continue;
    const std::string g = grootText(tree, mode);
    EXPECT_NE(g.find("<!--[escaped by swarmbt] swarmbt evolve &#45;-seed-tree x.xml -->"), std::string::npos) << g;
    EXPECT_EQ(compactText(g), fmtText(tree));
  }
}

TEST(GrootIds, BehaviourTreeIds) {
  const auto& lib = shippedLibrary();
  EXPECT_EQ(xml::behaviourTreeId({lib.find("Exploration"), {}}), "Exploration");
  EXPECT_EQ(xml::behaviourTreeId({lib.find("Attraction"), {"2.5"}}), "Attraction_2_500");
  EXPECT_EQ(xml::behaviourTreeId({lib.find("Attraction"), {"-0.0995"}}), "Attraction_m0_0995");
  EXPECT_EQ(xml::behaviourTreeId({lib.find("NeighbourCount"), {"-1.5", "2"}}), "NeighbourCount_m1_500_2_000");

  auto parse = [&](const char* id) {
    std::string s;
    for (const xml::BehaviourCall& c : xml::parseBehaviourTreeId(id, lib)) {
      s += c.behaviour->name + "(";
      for (std::size_t i = 0; i < c.args.size(); ++i) s += (i ? "," : "") + c.args[i];
      s += ")";
    }
    return s;
  };
  EXPECT_EQ(parse("Exploration"), "Exploration()");
  EXPECT_EQ(parse("Attraction_2_500"), "Attraction(2.500)");
  EXPECT_EQ(parse("Attraction_m0_0995"), "Attraction(-0.0995)");
  EXPECT_EQ(parse("Attraction_2_500__3"), "Attraction(2.500)");
  EXPECT_EQ(parse("NeighbourCount_m1_500_2_000"), "NeighbourCount(-1.500,2.000)");
  EXPECT_EQ(parse("Exploration_1"), "");           // Exploration takes no argument
  EXPECT_EQ(parse("Attraction_2"), "");            // a real has a '.'
  EXPECT_EQ(parse("Attraction_9_000"), "");        // out of [-5, 5]
  EXPECT_EQ(parse("NeighbourCount_1_300_2_000"), "");  // not a multiple of 0.125
  EXPECT_EQ(parse("Attraction_2_500_1"), "");      // one token too many
  EXPECT_EQ(parse("MainTree"), "");
}

TEST(GrootSubtreeView, TakenIdsGetASuffix) {
  const std::string tree = readData("taken_id.xml");
  const std::string g = grootText(tree, {GrootVersion::Groot2, BehaviourView::Subtree}, "taken_id.xml");
  EXPECT_NE(g.find("<SubTree ID=\"Exploration__2\" _autoremap=\"true\"/>"), std::string::npos) << g;
  EXPECT_NE(g.find("<BehaviorTree ID=\"Exploration__2\">"), std::string::npos);
  EXPECT_NE(g.find("<SubTree ID=\"Attraction__2\" arg0=\"1.000\" _autoremap=\"true\"/>"), std::string::npos);
  EXPECT_NE(g.find("<SubTree ID=\"Attraction__2\" arg0=\"-1.000\" _autoremap=\"true\"/>"), std::string::npos);
  EXPECT_NE(g.find("<BehaviorTree ID=\"Attraction__2\">"), std::string::npos);
  EXPECT_NE(g.find("<SubTree ID=\"Attraction\" _autoremap=\"true\"/>"), std::string::npos);  // the user's tree
  EXPECT_EQ(compactText(g), fmtText(tree, "taken_id.xml"));
  const std::string g1 = grootText(tree, {GrootVersion::Groot1, BehaviourView::Subtree}, "taken_id.xml");
  EXPECT_NE(g1.find("<SubTreePlus ID=\"Attraction__2\" arg0=\"1.000\" __autoremap=\"true\"/>"), std::string::npos)
      << g1;
  EXPECT_NE(g1.find("<SubTree ID=\"Attraction\" __shared_blackboard=\"true\"/>"), std::string::npos);
  EXPECT_EQ(compactText(g1), fmtText(tree, "taken_id.xml"));
}

TEST(GrootSubtreeView, OneTreePerBehaviourWithItsParametersAsPorts) {
  const std::string g = readData("sample.groot1.subtree.xml");
  // Each use passes its arguments; the tree reads them from its ports, and passes them on.
  EXPECT_NE(g.find("<SubTreePlus ID=\"Porter\" arg0=\"1.000\" __autoremap=\"true\"/>"), std::string::npos) << g;
  EXPECT_NE(g.find("<SubTreePlus ID=\"Attraction\" name=\"towards &amp; with\" arg0=\"2.500\" __autoremap=\"true\"/>"),
            std::string::npos);
  EXPECT_NE(g.find("<SubTreePlus ID=\"Attraction\" arg0=\"-1.250\" __autoremap=\"true\"/>"), std::string::npos);
  EXPECT_NE(g.find("<SubTreePlus ID=\"FixedProbability\" arg0=\"{arg0}\" __autoremap=\"true\"/>"), std::string::npos);
  EXPECT_NE(g.find("<Condition ID=\"Ifprob\" arg0=\"{szero}\" arg1=\"-0.250\" arg2=\"{arg0}\"/>"), std::string::npos);
  EXPECT_NE(g.find("<SubTree ID=\"Search\" name=\"search\" __shared_blackboard=\"true\"/>"), std::string::npos);
  for (const char* id : {"Porter", "Attraction", "FixedProbability", "NeighbourCount", "Avoidance"}) {
    const std::string tree = std::string("<BehaviorTree ID=\"") + id + "\">";
    EXPECT_NE(g.find(tree), std::string::npos) << id;
    EXPECT_EQ(g.find(tree), g.rfind(tree)) << id << ": one tree per behaviour";
  }
  EXPECT_EQ(g.find("Attraction_"), std::string::npos);
  // The model declares each tree with its parameters as ports, and no __shared_blackboard.
  const std::string model = g.substr(g.find("<TreeNodesModel>"));
  EXPECT_NE(model.find("    <SubTree ID=\"Porter\">\n"
                       "      <input_port name=\"arg0\" type=\"double\">arg0: b of FixedProbability (fx53)</input_port>\n"),
            std::string::npos)
      << model;
  EXPECT_NE(model.find("    <SubTree ID=\"Search\"/>\n"), std::string::npos);
  EXPECT_NE(model.find("    <SubTree ID=\"Avoidance\">\n      <MetadataFields>"), std::string::npos);
  EXPECT_EQ(model.find("__shared_blackboard"), std::string::npos);
  // Groot 2: the same trees, with SubTree's own remapping.
  const std::string g2 = readData("sample.groot2.subtree.xml");
  EXPECT_NE(g2.find("<SubTree ID=\"Porter\" arg0=\"1.000\" _autoremap=\"true\"/>"), std::string::npos) << g2;
  EXPECT_NE(g2.find("<SubTree ID=\"FixedProbability\" arg0=\"{arg0}\" _autoremap=\"true\"/>"), std::string::npos);
  EXPECT_EQ(g2.find("SubTreePlus"), std::string::npos);
}

TEST(GrootSubtreeView, AnArgumentEditedAsASubTreePortComesBack) {
  const std::string sample = readData("sample.xml");
  std::string edited = sample;
  const std::string porter = "<Porter arg0=\"1.000\"/>";
  ASSERT_NE(edited.find(porter), std::string::npos);
  edited.replace(edited.find(porter), porter.size(), "<Porter arg0=\"1.500\"/>");
  const std::string expected = fmtText(edited, "sample.xml");
  const std::string use = "<SubTreePlus ID=\"Porter\" arg0=\"1.000\" __autoremap=\"true\"/>";
  // In Groot 1's port field, kept as SubTreePlus, or as Groot 1 saves it: a SubTree with the
  // model's ports only (Groot issue #90), and the value as typed.
  for (const char* now : {"<SubTreePlus ID=\"Porter\" arg0=\"1.500\" __autoremap=\"true\"/>", "<SubTree ID=\"Porter\" arg0=\"1.5\"/>"}) {
    std::string g = readData("sample.groot1.subtree.xml");
    ASSERT_NE(g.find(use), std::string::npos);
    g.replace(g.find(use), use.size(), now);
    EXPECT_EQ(compactText(g), expected) << now;
  }
  // A whole file as Groot 1 saves it, with two ports edited.
  EXPECT_EQ(compactText(readData("saved_by_groot1.ports.xml"), "saved_by_groot1.ports.xml"),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<root main_tree_to_execute=\"MainTree\">\n"
            "  <BehaviorTree ID=\"MainTree\">\n"
            "    <ReactiveSequence>\n"
            "      <Porter arg0=\"0.500\"/>\n"
            "      <Repeat arg0=\"2\">\n"
            "        <Attraction name=\"towards\" arg0=\"-1.000\"/>\n"
            "      </Repeat>\n"
            "      <Attraction arg0=\"2.500\"/>\n"
            "    </ReactiveSequence>\n"
            "  </BehaviorTree>\n"
            "</root>\n");
  // A value a behaviour cannot take is reported as in a compact file.
  std::string bad = readData("sample.groot1.subtree.xml");
  const std::size_t at = bad.find(use);
  bad.replace(at, use.size(), "<SubTree ID=\"Porter\" arg0=\"{sscr}\"/>");
  const std::string line = std::to_string(1 + std::count(bad.begin(), bad.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  bt::Diagnostics d;
  EXPECT_FALSE(xml::readGrootText(bad, "bad.xml", shippedLibrary(), d));
  EXPECT_EQ(bt::formatAll(d).rfind("bad.xml:" + line + ": /BehaviorTree[MainTree]/ReactiveFallback/ReactiveSequence/Porter: arg0", 0), 0u)
      << bt::formatAll(d);
}

TEST(GrootSubtreeView, ATreeThatLooksGeneratedIsRefused) {
  const std::string tree = readData("reserved_id.xml");
  auto doc = readOrFail(tree, "reserved_id.xml");
  ASSERT_TRUE(doc);
  bt::Diagnostics d;
  EXPECT_FALSE(xml::writeGroot(*doc, shippedLibrary(), {GrootVersion::Groot1, BehaviourView::Subtree}, d));
  EXPECT_EQ(bt::formatAll(d),
            "reserved_id.xml:8: /BehaviorTree[Home]: tree Home has the ID and the body that --behaviours subtree "
            "gives behaviour Home, so swarmbt compact would turn it back into <Home/>: rename the tree, or use "
            "--behaviours leaf\n");
  // The leaf view has no such problem.
  for (GrootVersion v : {GrootVersion::Groot1, GrootVersion::Groot2})
    EXPECT_EQ(compactText(grootText(tree, {v, BehaviourView::Leaf})), fmtText(tree));
}

TEST(GrootSubtreeView, EditedBehaviourTreesStayTrees) {
  // A user changed the body of a behaviour's tree in Groot: it is no longer the behaviour. Its
  // one set of arguments goes into its body, as swarmbt trees have no ports.
  std::string g = readData("sample.groot2.subtree.xml");
  const std::string from = "<Ifprob arg0=\"{szero}\" arg1=\"-0.250\" arg2=\"{arg0}\"/>";
  const std::size_t at = g.find(from);
  ASSERT_NE(at, std::string::npos);
  g.replace(at, from.size(), "<Ifprob arg0=\"{szero}\" arg1=\"-0.500\" arg2=\"{arg0}\"/>");
  const std::string back = compactText(g);
  EXPECT_NE(back.find("<BehaviorTree ID=\"FixedProbability\">\n    <Ifprob arg0=\"{szero}\" arg1=\"-0.500\" arg2=\"1.000\"/>"),
            std::string::npos)
      << back;
  EXPECT_NE(back.find("<BehaviorTree ID=\"Porter\">"), std::string::npos) << back;  // uses the edited tree
  EXPECT_NE(back.find("<SubTree ID=\"Porter\"/>"), std::string::npos) << back;
  EXPECT_NE(back.find("<SubTree ID=\"FixedProbability\"/>"), std::string::npos) << back;
  EXPECT_NE(back.find("<Attraction arg0=\"-1.250\"/>"), std::string::npos) << back;  // the others fold
  EXPECT_EQ(back.find("{arg0}"), std::string::npos) << back;
  // Used with two sets of arguments, it cannot stay a tree: compact says why.
  std::string twice = readData("sample.groot2.subtree.xml");
  const std::string body = "<Mulav arg0=\"{vscr}\" arg1=\"{vzero}\" arg2=\"{arg0}\" arg3=\"{vattr}\"/>";
  ASSERT_NE(twice.find(body), std::string::npos);
  twice.replace(twice.find(body), body.size(), "<Mulav arg0=\"{vscr}\" arg1=\"{vzero}\" arg2=\"{arg0}\" arg3=\"{vlift}\"/>");
  bt::Diagnostics d;
  EXPECT_FALSE(xml::readGrootText(twice, "twice.xml", shippedLibrary(), d));
  EXPECT_NE(bt::formatAll(d).find("{arg0}"), std::string::npos) << bt::formatAll(d);
}

TEST(GrootImport, FileSavedByGroot1) {
  // Groot 1 re-orders attributes and trees, indents by four, adds name="ID" to every node,
  // separator comments, its own TreeNodesModel and an XML declaration, and drops comments.
  EXPECT_EQ(compactText(readData("saved_by_groot1.xml"), "saved_by_groot1.xml"),
            readData("saved_by_groot1.expected.xml"));
  // A leaf view saved by Groot 1.
  const std::string leaf =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<root main_tree_to_execute=\"MainTree\">\n"
      "    <!-- ////////// -->\n"
      "    <BehaviorTree ID=\"MainTree\">\n"
      "        <ReactiveSequence name=\"ReactiveSequence\">\n"
      "            <Action ID=\"Attraction\" arg0=\"2.500\" name=\"Attraction\"/>\n"
      "            <Condition ID=\"Nest\" arg0=\"-2.000\" name=\"at the nest\"/>\n"
      "            <Decorator ID=\"Repeati\" arg0=\"2\" name=\"Repeati\">\n"
      "                <Action ID=\"Home\" name=\"Home\"/>\n"
      "            </Decorator>\n"
      "        </ReactiveSequence>\n"
      "    </BehaviorTree>\n"
      "    <!-- ////////// -->\n"
      "    <TreeNodesModel>\n"
      "        <Action ID=\"Attraction\">\n"
      "            <input_port name=\"arg0\" type=\"double\">strength (f5)</input_port>\n"
      "        </Action>\n"
      "    </TreeNodesModel>\n"
      "    <!-- ////////// -->\n"
      "</root>\n";
  EXPECT_EQ(compactText(leaf),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<root main_tree_to_execute=\"MainTree\">\n"
            "  <BehaviorTree ID=\"MainTree\">\n"
            "    <ReactiveSequence>\n"
            "      <Attraction arg0=\"2.500\"/>\n"
            "      <Nest name=\"at the nest\" arg0=\"-2.000\"/>\n"
            "      <Repeat arg0=\"2\">\n"
            "        <Home/>\n"
            "      </Repeat>\n"
            "    </ReactiveSequence>\n"
            "  </BehaviorTree>\n"
            "</root>\n");
}

TEST(GrootImport, ErrorsAreReportedAsByTheReader) {
  for (const char* name : {"bad_argument.xml", "bad_syntax.xml"}) {
    bt::Diagnostics core, groot;
    EXPECT_FALSE(xml::readTreeFile(kData + name, shippedLibrary(), core));
    EXPECT_FALSE(xml::readGrootFile(kData + name, shippedLibrary(), groot));
    EXPECT_EQ(bt::formatAll(groot), bt::formatAll(core));
    EXPECT_FALSE(groot.empty());
  }
}

TEST(GrootCommands, ErrorsInTheInput) {
  const std::string argument =
      "bad_argument.xml:4: /BehaviorTree[MainTree]/ReactiveSequence/Mulav: arg2 must be a real number, got "
      "\"{vprox}\"\n"
      "bad_argument.xml:5: /BehaviorTree[MainTree]/ReactiveSequence/Mulavv: unknown node <Mulavv> (did you mean "
      "Mulav?)\n";
  const std::string syntax = "bad_syntax.xml:4: malformed XML: a closing tag does not match its opening tag\n";
  for (const char* command : {"compact", "groot", "check"}) {
    const CommandRun a = runSwarmbt(std::string(command) + " bad_argument.xml");
    EXPECT_EQ(a.status, 1) << command;
    EXPECT_EQ(a.err, argument) << command;
    EXPECT_EQ(a.out, "") << command;
    const CommandRun s = runSwarmbt(std::string(command) + " bad_syntax.xml");
    EXPECT_EQ(s.status, 1) << command;
    EXPECT_EQ(s.err, syntax) << command;
  }
  const CommandRun reserved = runSwarmbt("groot reserved_id.xml --behaviours subtree");
  EXPECT_EQ(reserved.status, 1);
  EXPECT_EQ(reserved.out, "");
  EXPECT_EQ(reserved.err.rfind("reserved_id.xml:8: /BehaviorTree[Home]: tree Home has the ID", 0), 0u) << reserved.err;
  const CommandRun missing = runSwarmbt("compact no_such_file.xml");
  EXPECT_EQ(missing.status, 1);
  EXPECT_EQ(missing.err.rfind("no_such_file.xml: cannot read the file", 0), 0u) << missing.err;
}

TEST(GrootCommands, GrootAndCompactPrograms) {
  for (const xml::GrootOptions& mode : allGrootModes()) {
    const CommandRun g = runSwarmbt("groot sample.xml " + modeName(mode));
    EXPECT_EQ(g.status, 0) << g.err;
    EXPECT_EQ(g.err, "");
    EXPECT_EQ(g.out, readData(goldenName(mode))) << modeName(mode);
    const CommandRun c = runSwarmbt("compact " + goldenName(mode));
    EXPECT_EQ(c.status, 0) << c.err;
    EXPECT_EQ(c.out, compactText(readData(goldenName(mode))));
  }
  EXPECT_EQ(runSwarmbt("groot sample.xml").out, readData("sample.groot1.leaf.xml"));  // the defaults
  const CommandRun back = runSwarmbt("compact saved_by_groot1.xml");
  EXPECT_EQ(back.out, readData("saved_by_groot1.expected.xml"));
  // -o writes the file.
  const std::string out = (scratchDir() / "o.xml").string();
  EXPECT_EQ(runSwarmbt("groot sample.xml --groot 2 -o '" + out + "'").status, 0);
  EXPECT_EQ(bt::readTextFile(out).value_or(""), readData("sample.groot2.leaf.xml"));
  const std::string back_out = (scratchDir() / "back.xml").string();
  EXPECT_EQ(runSwarmbt("compact '" + out + "' -o '" + back_out + "'").status, 0);
  EXPECT_EQ(bt::readTextFile(back_out).value_or(""), fmtText(readData("sample.xml")));
  // Never over its own input (docs/reliability.md, "Files"): refused, the file kept.
  EXPECT_EQ(runSwarmbt("compact '" + out + "' -o '" + out + "'").status, 1);
  EXPECT_EQ(bt::readTextFile(out).value_or(""), readData("sample.groot2.leaf.xml"));
  // Bad flags are refused.
  EXPECT_NE(runSwarmbt("groot sample.xml --groot 3").status, 0);
  EXPECT_NE(runSwarmbt("groot sample.xml --behaviours tree").status, 0);
  EXPECT_NE(runSwarmbt("groot sample.xml --palette").status, 0);
  const CommandRun nothing = runSwarmbt("groot");
  EXPECT_EQ(nothing.status, 1);
  EXPECT_EQ(nothing.err, "swarmbt groot: give a tree FILE, or --palette\n");
}

TEST(GrootStrictXml, XmllintAcceptsEveryOutput) {
  if (std::system("xmllint --version >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "xmllint not installed (Debian package libxml2-utils)";
  std::vector<std::string> files;
  for (const xml::GrootOptions& mode : allGrootModes()) files.push_back(kData + goldenName(mode));
  files.push_back(kData + "saved_by_groot1.xml");
  files.push_back(SWARMBT_SOURCE_DIR "/groot_templates/palette_groot1.xml");
  files.push_back(SWARMBT_SOURCE_DIR "/groot_templates/palette_groot2.xml");
  // And the Groot forms of a few random trees, with names that need escaping.
  const std::filesystem::path dir = scratchDir();
  const std::string tricky =
      "<root><BehaviorTree ID=\"T\"><Sequence name=\"a &lt;b&gt; &amp; &quot;c&quot; 'd'\"><Stop name=\"&#233;t&#233;\"/>"
      "</Sequence></BehaviorTree></root>";
  for (const xml::GrootOptions& mode : allGrootModes()) {
    const std::string path = (dir / ("tricky" + std::to_string(files.size()) + ".xml")).string();
    ASSERT_TRUE(bt::writeFileAtomic(path, grootText(tricky, mode)));
    files.push_back(path);
  }
  for (const std::string& f : files)
    EXPECT_EQ(std::system(("xmllint --noout '" + f + "'").c_str()), 0) << f;
}

}  // namespace
}  // namespace swarmbt::testing
