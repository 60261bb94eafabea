// Genomes as tinyxml2 element subtrees: parsing, canonical text, node lists, subtree moves
// between documents, and the fixed frame.
#include "gp/genome.h"

#include <gtest/gtest.h>

#include "gp/frame.h"
#include "gp_fixture.h"
#include "xml/builder.h"
#include "xml/tree_document.h"
#include "xml/writer.h"

namespace swarmbt {
namespace {

using gp::Genome;
using test_support::library;

const char* kTree =
    "<Sequence>\n"
    "  <ReactiveFallback>\n"
    "    <Nest arg0=\"1.5\"/>\n"
    "    <Home/>\n"
    "  </ReactiveFallback>\n"
    "  <Mulav arg3=\"{vprox}\" arg0=\"{vvote}\" arg1=\"{vlift}\" arg2=\"-5\"/>\n"
    "</Sequence>\n";

Genome parsed(const char* text) {
  std::string error;
  auto g = Genome::parse(text, &error);
  EXPECT_TRUE(g) << error;
  return g ? *g : Genome();
}

TEST(GenomeTest, ParsesOneElementAndCountsLikeTheBuilder) {
  const Genome g = parsed(kTree);
  EXPECT_STREQ(g.top().Name(), "Sequence");
  EXPECT_EQ(g.size(), 5);
  EXPECT_EQ(g.depth(), 2);
}

TEST(GenomeTest, RejectsTextThatIsNotOneElement) {
  std::string error;
  EXPECT_FALSE(Genome::parse("<A/><B/>", &error));
  EXPECT_EQ(error, "a genome is exactly one element, found 2");
  EXPECT_FALSE(Genome::parse("<A>\n<B>", &error));
  EXPECT_EQ(error.rfind("line 2: ", 0), 0u) << error;
}

TEST(GenomeTest, CanonicalTextOrdersArgumentsAndFormatsLiterals) {
  Genome g = parsed(kTree);
  g.canonicalise(library());
  EXPECT_EQ(g.text(library()),
            "<Sequence>\n"
            "  <ReactiveFallback>\n"
            "    <Nest arg0=\"1.500\"/>\n"
            "    <Home/>\n"
            "  </ReactiveFallback>\n"
            "  <Mulav arg0=\"{vvote}\" arg1=\"{vlift}\" arg2=\"-5.000\" arg3=\"{vprox}\"/>\n"
            "</Sequence>\n");
  // The DOM itself is canonical now: its first attribute is arg0.
  const tinyxml2::XMLElement* mulav = g.top().LastChildElement();
  EXPECT_STREQ(mulav->FirstAttribute()->Name(), "arg0");
  EXPECT_STREQ(mulav->Attribute("arg2"), "-5.000");
}

TEST(GenomeTest, CopiesAreDeepAndIndependent) {
  Genome a = parsed(kTree);
  Genome b = a;
  b.top().SetName("Fallback");
  EXPECT_STREQ(a.top().Name(), "Sequence");
  EXPECT_NE(&a.document(), &b.document());
  a = b;
  EXPECT_STREQ(a.top().Name(), "Fallback");
  EXPECT_NE(&a.document(), &b.document());
}

TEST(GenomeTest, ListsNodesInPreorderWithDepthHeightAndChildren) {
  Genome g = parsed(kTree);
  const auto nodes = gp::listNodes(g.top());
  ASSERT_EQ(nodes.size(), 5u);
  const char* names[] = {"Sequence", "ReactiveFallback", "Nest", "Home", "Mulav"};
  const int depth[] = {0, 1, 2, 2, 1}, height[] = {2, 1, 0, 0, 0}, children[] = {2, 2, 0, 0, 0};
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    EXPECT_STREQ(nodes[i].element->Name(), names[i]);
    EXPECT_EQ(nodes[i].depth, depth[i]) << i;
    EXPECT_EQ(nodes[i].height, height[i]) << i;
    EXPECT_EQ(nodes[i].children, children[i]) << i;
  }
}

TEST(GenomeTest, ASubtreeCopiedIntoAnotherDocumentKeepsItsContent) {
  Genome target = parsed("<Fallback><Stop/><Exploration/></Fallback>");
  const Genome source = parsed(kTree);
  const std::string before = source.text(library());
  const tinyxml2::XMLElement* fallback = source.top().FirstChildElement();
  tinyxml2::XMLElement* stop = target.top().FirstChildElement();
  tinyxml2::XMLElement* copy = gp::replaceWithCopy(*stop, *fallback);
  EXPECT_EQ(copy->GetDocument(), &target.document());
  EXPECT_EQ(xml::writeCanonicalElement(*copy, library()), xml::writeCanonicalElement(*fallback, library()));
  EXPECT_EQ(target.text(library()),
            "<Fallback>\n"
            "  <ReactiveFallback>\n"
            "    <Nest arg0=\"1.500\"/>\n"
            "    <Home/>\n"
            "  </ReactiveFallback>\n"
            "  <Exploration/>\n"
            "</Fallback>\n");
  EXPECT_EQ(source.text(library()), before);  // the source is untouched
  EXPECT_EQ(copy->GetLineNum(), 0);           // a clone has no line: diagnostics need its path
}

TEST(GenomeTest, ReplacingTheTopElementReplacesTheWholeGenome) {
  Genome target = parsed("<Stop/>");
  const Genome source = parsed("<Inverter><Item arg0=\"-2.000\"/></Inverter>");
  gp::replaceWithCopy(target.top(), source.top());
  EXPECT_EQ(target.text(library()), source.text(library()));
  EXPECT_EQ(target.size(), 2);
}

TEST(GenomeTest, ASubtreeMovedBetweenDocumentsLeavesTheSourceAndKeepsItsContent) {
  Genome source = parsed(kTree);
  Genome target = parsed("<ReactiveSequence><Stop/></ReactiveSequence>");
  tinyxml2::XMLElement* fallback = source.top().FirstChildElement();
  const std::string moved = xml::writeCanonicalElement(*fallback, library());
  tinyxml2::XMLElement* stop = target.top().FirstChildElement();
  tinyxml2::XMLElement* landed = gp::moveSubtree(*fallback, target.top(), stop);
  EXPECT_EQ(xml::writeCanonicalElement(*landed, library()), moved);
  EXPECT_EQ(landed->PreviousSiblingElement(), stop);
  EXPECT_EQ(target.size(), 5);
  EXPECT_EQ(source.size(), 2);  // Sequence and Mulav remain
  EXPECT_STREQ(source.top().FirstChildElement()->Name(), "Mulav");
  // At the end when no sibling is given.
  gp::moveSubtree(*source.top().FirstChildElement(), target.top());
  EXPECT_STREQ(target.top().LastChildElement()->Name(), "Mulav");
  EXPECT_EQ(source.size(), 1);
  bt::Diagnostics out;
  EXPECT_TRUE(xml::checkElement(target.top(), library(), out)) << bt::formatAll(out);
}

TEST(FrameTest, FramedDocumentIsReactiveFallbackOfAvoidanceAndTheGenome) {
  const Genome g = parsed("<Sequence><Position/><Home/></Sequence>");
  const xml::TreeDocument doc = gp::framedDocument(g, "best.xml");
  EXPECT_EQ(xml::writeCanonical(doc, library()),
            "<root main_tree_to_execute=\"MainTree\">\n"
            "  <BehaviorTree ID=\"MainTree\">\n"
            "    <ReactiveFallback>\n"
            "      <Avoidance/>\n"
            "      <Sequence>\n"
            "        <Position/>\n"
            "        <Home/>\n"
            "      </Sequence>\n"
            "    </ReactiveFallback>\n"
            "  </BehaviorTree>\n"
            "</root>\n");
  bt::Diagnostics out;
  const auto reread = xml::readTreeText(xml::writeCanonical(doc, library()), "best.xml", library(), out);
  ASSERT_TRUE(reread) << bt::formatAll(out);
  EXPECT_TRUE(xml::buildTree(*reread, library(), 1, out)) << bt::formatAll(out);
  const tinyxml2::XMLElement* evolved = gp::evolvedPart(*reread->mainBody());
  ASSERT_NE(evolved, nullptr);
  EXPECT_EQ(xml::writeCanonicalElement(*evolved, library()), g.text(library()));
}

TEST(FrameTest, OnlyTheExactFrameIsRecognised) {
  auto evolved = [](const char* text) {
    const Genome g = parsed(text);
    return gp::evolvedPart(g.top()) != nullptr;
  };
  EXPECT_TRUE(evolved("<ReactiveFallback><Avoidance/><Stop/></ReactiveFallback>"));
  EXPECT_TRUE(evolved("<ReactiveFallback><Avoidance name=\"safety\"/><Stop/></ReactiveFallback>"));
  EXPECT_FALSE(evolved("<ReactiveFallback><Stop/><Avoidance/></ReactiveFallback>"));
  EXPECT_FALSE(evolved("<ReactiveFallback><Avoidance/><Stop/><Home/></ReactiveFallback>"));
  EXPECT_FALSE(evolved("<ReactiveFallback><Avoidance/></ReactiveFallback>"));
  EXPECT_FALSE(evolved("<Fallback><Avoidance/><Stop/></Fallback>"));
  EXPECT_FALSE(evolved("<Avoidance/>"));
}

}  // namespace
}  // namespace swarmbt
