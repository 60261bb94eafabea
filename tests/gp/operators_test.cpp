// The genetic operators on DOM subtrees: ramped half-and-half, crossover, point, subtree and
// parameter mutation. Over thousands of random operations every offspring must be a valid
// tree (it parses, checks and builds, framed), keep to the arity and depth limits and the
// argument types of the primitive set, and never touch the frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "gp/crossover.h"
#include "gp/frame.h"
#include "gp/initialisation.h"
#include "gp/mutation.h"
#include "gp/structure_mutation.h"
#include "gp_fixture.h"
#include "nodes/manifest.h"
#include "xml/builder.h"
#include "xml/tree_document.h"
#include "xml/values.h"
#include "xml/writer.h"

namespace swarmbt {
namespace {

using gp::Genome;
using test_support::library;
using test_support::thesisSet;

Genome parsed(const char* text) {
  std::string error;
  auto g = Genome::parse(text, &error);
  EXPECT_TRUE(g) << error;
  g->canonicalise(library());
  return *g;
}

std::vector<std::string> preorderNames(Genome& g) {
  std::vector<std::string> out;
  for (const auto& n : gp::listNodes(g.top())) out.emplace_back(n.element->Name());
  return out;
}

const gp::Primitive* findPrimitive(const gp::PrimitiveSet& set, std::string_view name) {
  for (const auto& p : set.functions())
    if (p.name == name) return &p;
  for (const auto& p : set.terminals())
    if (p.name == name) return &p;
  return nullptr;
}

/// Every invariant an offspring must keep; returns the first violation, empty if none.
std::string violation(const Genome& g, const gp::PrimitiveSet& set, int max_depth) {
  const std::string text = g.text(library());
  std::string error;
  const auto again = Genome::parse(text, &error);
  if (!again) return "does not parse back: " + error;
  if (again->text(library()) != text) return "canonical text does not round-trip";
  bt::Diagnostics out;
  if (!xml::checkElement(g.top(), library(), out, "offspring")) return "check: " + bt::formatAll(out);
  // Framed, written as a file and read back like `check` and `simulate` would.
  const xml::TreeDocument framed = gp::framedDocument(g);
  const auto file = xml::readTreeText(xml::writeCanonical(framed, library()), "offspring.xml", library(), out);
  if (!file) return "framed file: " + bt::formatAll(out);
  if (!xml::buildTree(*file, library(), 1, out)) return "build: " + bt::formatAll(out);
  const tinyxml2::XMLElement* body = file->mainBody();
  const tinyxml2::XMLElement* evolved = gp::evolvedPart(*body);
  if (!evolved) return "frame not recognised";
  if (xml::writeCanonicalElement(*evolved, library()) != text) return "frame changed the genome";
  if (g.depth() > max_depth) return "depth " + std::to_string(g.depth()) + " > " + std::to_string(max_depth);
  Genome copy = g;
  for (const auto& n : gp::listNodes(copy.top())) {
    const std::string name = n.element->Name();
    if (name == "Avoidance") return "the frame's Avoidance inside a genome";
    const gp::Primitive* p = findPrimitive(set, name);
    if (!p) return "not in the primitive set: " + name;
    if (n.children < p->min_children || n.children > p->max_children)
      return name + " has " + std::to_string(n.children) + " children";
    for (std::size_t i = 0; i < p->args.size(); ++i) {
      const char* v = n.element->Attribute(("arg" + std::to_string(i)).c_str());
      if (!v) return name + " lacks arg" + std::to_string(i);
      const auto& info = nodes::info(p->args[i]);
      if (info.entry) {
        const auto& allowed = set.entries(p->args[i]);
        const std::string entry = std::string(v).substr(1, std::strlen(v) - 2);
        if (std::find(allowed.begin(), allowed.end(), entry) == allowed.end())
          return name + " names an entry outside the set: " + v;
      } else {
        std::string why;
        const double x = std::get<double>(*xml::parseArgText(v, &why));
        if (x < info.gp_min || x > info.gp_max) return name + " argument outside the GP range: " + v;
      }
    }
  }
  return {};
}

TEST(InitialisationTest, FullTreesHaveEveryLeafAtTheDepthAndGrownTreesStayWithinIt) {
  const gp::PrimitiveSet& set = thesisSet();
  bt::Rng rng(3);
  for (int depth = 0; depth <= 5; ++depth) {
    for (int k = 0; k < 50; ++k) {
      Genome full = gp::randomGenome(set, depth, gp::GenMethod::Full, rng);
      for (const auto& n : gp::listNodes(full.top()))
        if (n.children == 0) {
          EXPECT_EQ(n.depth, depth);
        }
      EXPECT_EQ(full.depth(), depth);
      Genome grown = gp::randomGenome(set, depth, gp::GenMethod::Grow, rng);
      EXPECT_LE(grown.depth(), depth);
      EXPECT_EQ(violation(full, set, 10), "");
      EXPECT_EQ(violation(grown, set, 10), "");
    }
  }
}

TEST(InitialisationTest, RampedHalfAndHalfCyclesDepthsHalfFullHalfGrown) {
  const gp::PrimitiveSet& set = thesisSet();
  bt::Rng rng(11);
  const auto pop = gp::rampedHalfAndHalf(set, 20, 1, 5, rng);
  ASSERT_EQ(pop.size(), 20u);
  std::set<std::string> texts;
  for (int i = 0; i < 20; ++i) {
    const int depth = 1 + i % 5;
    const bool full = (i / 5) % 2 == 0;
    if (full) {
      EXPECT_EQ(pop[i].depth(), depth) << i;
    } else {
      EXPECT_LE(pop[i].depth(), depth) << i;
    }
    texts.insert(pop[i].text(library()));
  }
  EXPECT_EQ(texts.size(), 20u);  // no duplicates
  bt::Rng again(11);
  const auto same = gp::rampedHalfAndHalf(set, 20, 1, 5, again);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(same[i].text(library()), pop[i].text(library()));
}

TEST(CrossoverTest, LeafPointsOnlyReplaceALeafByALeaf) {
  bt::Rng rng(5);
  const Genome a = parsed("<Sequence><Stop/><Exploration/></Sequence>");
  const Genome b = parsed("<Fallback><Home/><Position/></Fallback>");
  std::set<std::string> children;
  for (int i = 0; i < 200; ++i) {
    Genome child = gp::crossover(a, b, 0.0, 10, rng);
    const auto names = preorderNames(child);
    ASSERT_EQ(names.size(), 3u);
    EXPECT_EQ(names[0], "Sequence");
    const bool firstReplaced = names[1] != "Stop";
    EXPECT_TRUE(firstReplaced ? names[2] == "Exploration" : names[2] != "Exploration");
    children.insert(names[1] + "," + names[2]);
  }
  EXPECT_EQ(children, (std::set<std::string>{"Home,Exploration", "Position,Exploration", "Stop,Home", "Stop,Position"}));
  EXPECT_EQ(a.text(library()), parsed("<Sequence><Stop/><Exploration/></Sequence>").text(library()));  // parents kept
}

TEST(CrossoverTest, InnerPointsExchangeWholeSubtrees) {
  bt::Rng rng(5);
  const Genome leaf = parsed("<Stop/>");
  const Genome b = parsed("<Fallback><Home/><Inverter><Nest arg0=\"1.000\"/></Inverter></Fallback>");
  std::set<std::string> children;
  for (int i = 0; i < 200; ++i) {
    Genome child = gp::crossover(leaf, b, 1.0, 10, rng);
    children.insert(preorderNames(child)[0]);
  }
  // A single-leaf first parent offers its leaf; the second point is inner and not the top:
  // the Inverter.
  EXPECT_EQ(children, (std::set<std::string>{"Inverter"}));
}

TEST(CrossoverTest, TopNodesAreNoCrossoverPoints) {
  bt::Rng rng(6);
  const Genome a = parsed("<Sequence><Stop/><Inverter><Home/></Inverter></Sequence>");
  const Genome b = parsed("<Fallback><Position/><Exploration/></Fallback>");
  std::set<std::string> children;
  for (int i = 0; i < 300; ++i) {
    Genome child = gp::crossover(a, b, 0.9, 10, rng);
    const auto names = preorderNames(child);
    EXPECT_EQ(names[0], "Sequence");
    EXPECT_EQ(std::count(names.begin(), names.end(), "Fallback"), 0);
    std::string all;
    for (const auto& n : names) all += n + " ";
    children.insert(all);
  }
  // The Inverter (inner) or a leaf of a is replaced by a leaf of b.
  EXPECT_EQ(children, (std::set<std::string>{"Sequence Position Inverter Home ", "Sequence Exploration Inverter Home ",
                                             "Sequence Stop Position ", "Sequence Stop Exploration ",
                                             "Sequence Stop Inverter Position ", "Sequence Stop Inverter Exploration "}));
}

TEST(CrossoverTest, TheSecondPointKeepsTheOffspringWithinTheDepthLimit) {
  bt::Rng rng(8);
  const Genome a = parsed("<Sequence><Inverter><Stop/></Inverter><Home/></Sequence>");                          // depth 2
  const Genome b = parsed("<Inverter><Inverter><Inverter><Inverter><Stop/></Inverter></Inverter></Inverter></Inverter>");  // 4
  for (int i = 0; i < 500; ++i) {
    const Genome child = gp::crossover(a, b, 0.9, 3, rng);
    EXPECT_LE(child.depth(), 3);
  }
}

TEST(MutationTest, PointMutationKeepsTheArity) {
  const gp::PrimitiveSet& set = thesisSet();
  bt::Rng rng(13);
  const Genome start = parsed(
      "<Sequence><Repeat arg0=\"3\"><Home/></Repeat><Mulav arg0=\"{vvote}\" arg1=\"{vlift}\" arg2=\"2.000\" "
      "arg3=\"{vprox}\"/><Stop/></Sequence>");
  std::set<std::string> tops, decorators;
  int keptFactor = 0, mulavReplaced = 0;
  for (int i = 0; i < 2000; ++i) {
    Genome g = start;
    ASSERT_TRUE(gp::mutatePoint(g, set, rng));
    const auto nodes = gp::listNodes(g.top());
    ASSERT_EQ(nodes.size(), 5u);
    EXPECT_EQ(nodes[0].children, 3);
    EXPECT_EQ(nodes[1].children, 1);
    tops.insert(nodes[0].element->Name());
    decorators.insert(nodes[1].element->Name());
    const std::string third = nodes[3].element->Name();
    if (third != "Mulav") {
      ++mulavReplaced;
      // Mulas / Rotav keep arguments of the same type at the same position.
      if (third == "Mulas" && std::string(nodes[3].element->Attribute("arg2")) == "2.000") ++keptFactor;
      if (third == "Rotav") {
        EXPECT_STREQ(nodes[3].element->Attribute("arg0"), "{vvote}");
      }
    }
    EXPECT_EQ(g.depth(), start.depth());
    EXPECT_EQ(violation(g, set, 10), "");
  }
  // A 3-child sequence becomes another composite, never a decorator.
  EXPECT_EQ(tops, (std::set<std::string>{"Sequence", "ReactiveSequence", "ReactiveFallback", "Fallback"}));
  // A 1-child node may become any other function.
  EXPECT_EQ(decorators, (std::set<std::string>{"Repeat", "Inverter", "ForceSuccess", "ForceFailure", "Sequence",
                                               "ReactiveSequence", "ReactiveFallback", "Fallback"}));
  EXPECT_GT(mulavReplaced, 0);
  EXPECT_GT(keptFactor, 0);
}

TEST(MutationTest, PointMutationOfALeafGivesAnotherTerminal) {
  const gp::PrimitiveSet& set = thesisSet();
  bt::Rng rng(17);
  std::set<std::string> seen;
  for (int i = 0; i < 3000; ++i) {
    Genome g = parsed("<Stop/>");
    ASSERT_TRUE(gp::mutatePoint(g, set, rng));
    seen.insert(g.top().Name());
    EXPECT_EQ(violation(g, set, 10), "");
  }
  EXPECT_EQ(seen.size(), set.terminals().size() - 1);  // every terminal but Stop itself
  EXPECT_EQ(seen.count("Stop"), 0u);
}

TEST(MutationTest, PointMutationWithoutAnotherPrimitiveOfThatArityChangesNothing) {
  gp::PrimitiveSelection sel = gp::thesisConfig().primitives;
  sel.terminals = {"Stop"};
  bt::Diagnostics out;
  const auto set = gp::PrimitiveSet::make(sel, library(), out);
  ASSERT_TRUE(set);
  bt::Rng rng(1);
  Genome g = parsed("<Stop/>");
  EXPECT_FALSE(gp::mutatePoint(g, *set, rng));
  EXPECT_EQ(g.text(library()), "<Stop/>\n");
}

TEST(MutationTest, ParameterMutationRedrawsTheArgumentsOfOneNodeOnly) {
  const gp::PrimitiveSet& set = thesisSet();
  bt::Rng rng(19);
  const Genome start = parsed("<Sequence><Attraction arg0=\"1.000\"/><Home/><Nest arg0=\"2.000\"/></Sequence>");
  int attraction = 0, nest = 0;
  for (int i = 0; i < 1000; ++i) {
    Genome g = start;
    ASSERT_TRUE(gp::mutateParameters(g, set, rng));
    Genome s = start;
    EXPECT_EQ(preorderNames(g), preorderNames(s));
    const bool a = std::string(g.top().FirstChildElement()->Attribute("arg0")) != "1.000";
    const bool n = std::string(g.top().LastChildElement()->Attribute("arg0")) != "2.000";
    EXPECT_FALSE(a && n);
    attraction += a, nest += n;
    EXPECT_EQ(violation(g, set, 10), "");
  }
  EXPECT_GT(attraction, 400);
  EXPECT_GT(nest, 400);
  Genome none = parsed("<Sequence><Home/><Stop/></Sequence>");
  EXPECT_FALSE(gp::mutateParameters(none, set, rng));
}

TEST(MutationTest, SubtreeMutationRespectsBothDepthLimits) {
  const gp::PrimitiveSet& set = thesisSet();
  bt::Rng rng(23);
  const Genome start = parsed("<Sequence><Inverter><Inverter><Stop/></Inverter></Inverter><Home/></Sequence>");
  int grew = 0;
  for (int i = 0; i < 2000; ++i) {
    Genome g = start;
    gp::mutateSubtree(g, set, 2, 4, rng);
    EXPECT_LE(g.depth(), 4);
    grew += g.depth() == 4;
    EXPECT_EQ(violation(g, set, 4), "");
  }
  EXPECT_GT(grew, 0);
}

/// Thousands of random operations on an evolving pool: every offspring keeps every invariant.
void stress(std::uint64_t seed, int init_min, int init_max, int max_depth) {
  const gp::PrimitiveSet& set = thesisSet();
  bt::Rng rng(seed);
  std::vector<Genome> pool = gp::rampedHalfAndHalf(set, 16, init_min, init_max, rng);
  for (const Genome& g : pool) ASSERT_EQ(violation(g, set, max_depth), "") << g.text(library());
  int counts[6] = {0, 0, 0, 0, 0, 0};
  for (int op = 0; op < 2500; ++op) {
    const auto i = static_cast<std::size_t>(rng.uniformInt(0, 15));
    const auto j = static_cast<std::size_t>(rng.uniformInt(0, 15));
    const std::string parentA = pool[i].text(library()), parentB = pool[j].text(library());
    Genome child;
    const auto kind = rng.uniformInt(0, 5);
    ++counts[kind];
    switch (kind) {
      case 0: child = gp::crossover(pool[i], pool[j], 0.9, max_depth, rng); break;
      case 1: child = pool[i], gp::mutatePoint(child, set, rng); break;
      case 2: child = pool[i], gp::mutateSubtree(child, set, 2, max_depth, rng); break;
      case 3: child = pool[i], gp::mutateParameters(child, set, rng); break;
      case 4: child = pool[i], gp::mutateInsert(child, set, 2, max_depth, rng); break;
      default: child = pool[i], gp::mutateDelete(child, set, rng); break;
    }
    ASSERT_EQ(violation(child, set, max_depth), "") << "seed " << seed << " op " << op << " kind " << kind << "\n"
                                                    << child.text(library());
    ASSERT_EQ(pool[i].text(library()), parentA);  // parents are never changed
    ASSERT_EQ(pool[j].text(library()), parentB);
    pool[static_cast<std::size_t>(rng.uniformInt(0, 15))] = std::move(child);
  }
  for (int k = 0; k < 6; ++k) EXPECT_GT(counts[k], 300);
}

/// The children counts of every node, in pre-order.
std::vector<int> shape(Genome& g) {
  std::vector<int> out;
  for (const auto& n : gp::listNodes(g.top())) out.push_back(n.children);
  return out;
}

TEST(StructureMutationTest, InsertionAddsOneNewBranchToANodeWithRoom) {
  const gp::PrimitiveSet& set = thesisSet();
  bt::Rng rng(5);
  int grewFallback = 0, grewSequence = 0;
  for (int k = 0; k < 200; ++k) {
    Genome g = parsed("<ReactiveFallback><ReactiveSequence><Nest arg0=\"1.000\"/><Home/></ReactiveSequence>"
                      "<Position/></ReactiveFallback>");
    ASSERT_TRUE(gp::mutateInsert(g, set, 1, 10, rng));
    const std::vector<int> s = shape(g);
    // The top (2 children) or the sequence (2 children) has one more; the old nodes are kept in order.
    if (s[0] == 3) ++grewFallback;
    else if (s[1] == 3) ++grewSequence;
    else FAIL() << g.text(library());
    EXPECT_LE(g.size(), 5 + 5);  // a new subtree of at most 1 edge: a node and at most 4 children
    EXPECT_EQ(violation(g, set, 10), "");
  }
  EXPECT_GT(grewFallback, 50);
  EXPECT_GT(grewSequence, 50);
}

TEST(StructureMutationTest, InsertionIntoALeafOrAFullTreeWrapsIt) {
  const gp::PrimitiveSet& set = thesisSet();
  bt::Rng rng(6);
  Genome leaf = parsed("<Home/>");
  ASSERT_TRUE(gp::mutateInsert(leaf, set, 0, 10, rng));
  ASSERT_EQ(leaf.size(), 3);  // a new two-child control node over the old leaf and a new leaf
  EXPECT_EQ(shape(leaf)[0], 2);
  const std::string text = leaf.text(library());
  EXPECT_NE(text.find("<Home/>"), std::string::npos) << text;
  // A leaf at the depth limit cannot be wrapped.
  Genome tight = parsed("<Home/>");
  EXPECT_FALSE(gp::mutateInsert(tight, set, 2, 0, rng));
  EXPECT_EQ(tight.text(library()), "<Home/>\n");
}

TEST(StructureMutationTest, RuleInsertionAddsASequenceOfAConditionAndAnAction) {
  const gp::PrimitiveSet& set = thesisSet();
  bt::Rng rng(8);
  std::set<std::string> conditions, actions;
  int asChild = 0, wrapping = 0;
  for (int k = 0; k < 400; ++k) {
    Genome g = parsed("<ReactiveFallback><Position/><Exploration/></ReactiveFallback>");
    ASSERT_TRUE(gp::mutateInsert(g, set, 2, 10, rng, gp::InsertShape::Rule));
    const auto nodes = gp::listNodes(g.top());
    const tinyxml2::XMLElement* rule = nullptr;
    for (const auto& n : nodes)
      if (n.children == 2 && n.height == 1 && gp::listNodes(*n.element).size() == 3 &&
          std::string(n.element->Name()).find("Sequence") != std::string::npos)
        rule = n.element;
    ASSERT_NE(rule, nullptr) << g.text(library());
    if (g.size() == 6) {
      // A third child of the top fallback.
      ++asChild;
      EXPECT_EQ(shape(g)[0], 3) << g.text(library());
    } else {
      // A new fallback in place of one node (the top, Position or Exploration), over the rule and it.
      ASSERT_EQ(g.size(), 7) << g.text(library());
      ++wrapping;
      const tinyxml2::XMLElement* wrapper = rule->Parent()->ToElement();
      const std::string w = wrapper->Name();
      EXPECT_TRUE(w == "ReactiveFallback" || w == "Fallback") << w;
      EXPECT_EQ(gp::listNodes(*const_cast<tinyxml2::XMLElement*>(wrapper)).front().children, 2);
    }
    const std::string top = rule->Name();
    EXPECT_TRUE(top == "ReactiveSequence" || top == "Sequence") << top;
    const std::string c = rule->FirstChildElement()->Name(), a = rule->LastChildElement()->Name();
    const gp::Primitive* cp = findPrimitive(set, c);
    const gp::Primitive* ap = findPrimitive(set, a);
    ASSERT_TRUE(cp && ap);
    EXPECT_TRUE(cp->condition) << c;
    EXPECT_FALSE(ap->condition) << a;
    EXPECT_TRUE(ap->terminal()) << a;
    conditions.insert(c), actions.insert(a);
    EXPECT_EQ(violation(g, set, 10), "");
  }
  EXPECT_GT(asChild, 150);
  EXPECT_GT(wrapping, 150);
  // Every condition and action of the thesis set turns up: 10 conditions (Ifprob, Ifsect,
  // AlwaysSuccess, AlwaysFailure, NeighbourCount, FixedProbability, Porter, Nest, LiftingPoint,
  // Item) and 11 actions (the six Mov/Mul/Rot nodes, Exploration, Stop, Attraction, Position, Home).
  EXPECT_EQ(conditions.size(), 10u);
  EXPECT_EQ(actions.size(), 11u);
  // A rule needs two edges below the node it goes into, and wrapping one more above a node.
  Genome flat = parsed("<ReactiveFallback><Position/></ReactiveFallback>");
  EXPECT_FALSE(gp::mutateInsert(flat, set, 2, 1, rng, gp::InsertShape::Rule));
  EXPECT_EQ(flat.size(), 2);
}

TEST(StructureMutationTest, DeletionRemovesOneChildOfANodeThatCanSpareIt) {
  const gp::PrimitiveSet& set = thesisSet();
  bt::Rng rng(7);
  for (int k = 0; k < 100; ++k) {
    Genome g = parsed("<ReactiveFallback><Inverter><Home/></Inverter><Position/><Stop/></ReactiveFallback>");
    ASSERT_TRUE(gp::mutateDelete(g, set, rng));
    EXPECT_EQ(shape(g)[0], 2) << g.text(library());  // the decorator keeps its only child
    EXPECT_EQ(violation(g, set, 10), "");
  }
  Genome single = parsed("<Inverter><Home/></Inverter>");
  EXPECT_FALSE(gp::mutateDelete(single, set, rng));
  EXPECT_EQ(single.size(), 2);
}

TEST(OperatorStressTest, ThesisDepthsKeepEveryInvariant) {
  for (std::uint64_t seed : {1, 2, 3}) stress(seed, 1, 5, 10);
}

TEST(OperatorStressTest, ATightDepthLimitIsNeverExceeded) {
  for (std::uint64_t seed : {4, 5}) stress(seed, 0, 3, 3);
}

TEST(OperatorStressTest, TheSameSeedGivesTheSameOffspring) {
  const gp::PrimitiveSet& set = thesisSet();
  auto run = [&](std::uint64_t seed) {
    bt::Rng rng(seed);
    auto pool = gp::rampedHalfAndHalf(set, 6, 1, 4, rng);
    std::string all;
    for (int k = 0; k < 50; ++k) {
      Genome c = gp::crossover(pool[k % 6], pool[(k + 1) % 6], 0.9, 10, rng);
      gp::mutatePoint(c, set, rng);
      gp::mutateSubtree(c, set, 2, 10, rng);
      gp::mutateParameters(c, set, rng);
      all += c.text(library());
      pool[k % 6] = c;
    }
    return all;
  };
  EXPECT_EQ(run(42), run(42));
  EXPECT_NE(run(42), run(43));
}

}  // namespace
}  // namespace swarmbt
