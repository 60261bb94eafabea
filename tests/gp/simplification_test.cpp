// Simplification (gp/simplification.h): exact rewrites of hand-built genomes, the outcome
// analysis it rests on, and the property that matters: a simplified genome behaves exactly
// as the original, tick for tick, with the same random draws.
#include <gtest/gtest.h>

#include <string>

#include "gp/generation.h"
#include "gp/initialisation.h"
#include "gp/simplification.h"
#include "gp_fixture.h"
#include "nodes/robot_io.h"
#include "xml/controller.h"

namespace swarmbt {
namespace {

using gp::Genome;
using test_support::library;

Genome parsed(const std::string& text) {
  std::string error;
  auto g = Genome::parse(text, &error);
  EXPECT_TRUE(g) << error;
  g->canonicalise(library());
  return *g;
}

using Result = std::pair<std::string, int>;

/// The canonical text of `text` simplified, and the nodes it lost.
Result simplified(const std::string& text) {
  Genome g = parsed(text);
  const int removed = gp::simplify(g, library());
  return {g.text(library()), removed};
}
/// What simplification should give: `text` in canonical form, and `removed` nodes lost.
Result expected(const std::string& text, int removed) { return {parsed(text).text(library()), removed}; }

unsigned outcomesOf(const std::string& text) { return gp::outcomes(parsed(text).top(), library()); }

TEST(Outcomes, ExecutionNodesBehavioursAndDecorators) {
  using gp::kMayFail, gp::kMayRun, gp::kMaySucceed;
  EXPECT_EQ(outcomesOf(R"(<Movcs arg0="{pvote}" arg1="5"/>)"), kMaySucceed | kMayRun);
  EXPECT_EQ(outcomesOf(R"(<Ifprob arg0="{sn}" arg1="1.000" arg2="0.500"/>)"), kMaySucceed | kMayFail);
  EXPECT_EQ(outcomesOf("<Exploration/>"), kMaySucceed | kMayRun);  // its body ends in an action
  EXPECT_EQ(outcomesOf(R"(<Porter arg0="1.000"/>)"), kMaySucceed | kMayFail);
  EXPECT_EQ(outcomesOf("<Inverter><Home/></Inverter>"), kMayFail | kMayRun);
  EXPECT_EQ(outcomesOf(R"(<ForceSuccess><Nest arg0="1.000"/></ForceSuccess>)"), kMaySucceed);
  EXPECT_EQ(outcomesOf(R"(<ForceFailure><Nest arg0="1.000"/></ForceFailure>)"), kMayFail);
  EXPECT_EQ(outcomesOf(R"(<Repeat arg0="2"><Nest arg0="1.000"/></Repeat>)"), kMaySucceed | kMayFail | kMayRun);
  // A sequence of conditions may do what they may; one action makes a fallback never fail.
  EXPECT_EQ(outcomesOf(R"(<ReactiveSequence><Nest arg0="1.000"/><Stop/></ReactiveSequence>)"),
            kMaySucceed | kMayFail | kMayRun);
  EXPECT_EQ(outcomesOf(R"(<ReactiveFallback><Nest arg0="1.000"/><Stop/></ReactiveFallback>)"), kMaySucceed | kMayRun);
  EXPECT_EQ(outcomesOf(R"(<Fallback><ForceFailure><Stop/></ForceFailure><Nest arg0="1.000"/></Fallback>)"),
            kMaySucceed | kMayFail | kMayRun);
}

TEST(Simplify, SingleChildCompositesGiveWayToTheirChild) {
  EXPECT_EQ(simplified("<ReactiveSequence><Home/></ReactiveSequence>"), expected("<Home/>", 1));
  EXPECT_EQ(simplified("<Sequence><ReactiveFallback><Fallback><Stop/></Fallback></ReactiveFallback></Sequence>"),
            expected("<Stop/>", 3));
}

TEST(Simplify, BranchesBehindAnActionInAFallbackAreRemoved) {
  EXPECT_EQ(simplified(R"(<ReactiveFallback><Nest arg0="1.000"/><Home/><Porter arg0="2.000"/><Stop/></ReactiveFallback>)"),
            expected(R"(<ReactiveFallback><Nest arg0="1.000"/><Home/></ReactiveFallback>)", 2));
  // Everything behind the action goes, and the fallback with it.
  EXPECT_EQ(simplified(R"(<ReactiveFallback><Position/><ReactiveSequence><Nest arg0="1.000"/><Stop/></ReactiveSequence></ReactiveFallback>)"),
            expected("<Position/>", 4));
}

TEST(Simplify, BranchesBehindWhatNeverSucceedsInASequenceAreRemoved) {
  EXPECT_EQ(simplified(R"(<ReactiveSequence><Nest arg0="1.000"/><Inverter><Home/></Inverter><Stop/></ReactiveSequence>)"),
            expected(R"(<ReactiveSequence><Nest arg0="1.000"/><Inverter><Home/></Inverter></ReactiveSequence>)", 1));
  EXPECT_EQ(simplified(R"(<Sequence><ForceFailure><Stop/></ForceFailure><Home/></Sequence>)"),
            expected("<ForceFailure><Stop/></ForceFailure>", 2));
}

TEST(Simplify, DoubleInvertersCancel) {
  EXPECT_EQ(simplified(R"(<Inverter><Inverter><Nest arg0="1.000"/></Inverter></Inverter>)"),
            expected(R"(<Nest arg0="1.000"/>)", 2));
  EXPECT_EQ(simplified(R"(<Inverter><Inverter><Inverter><Nest arg0="1.000"/></Inverter></Inverter></Inverter>)"),
            expected(R"(<Inverter><Nest arg0="1.000"/></Inverter>)", 2));
}

TEST(Simplify, LeavesWhatMayRunAlone) {
  for (const char* text : {
           R"(<ReactiveFallback><Nest arg0="1.000"/><Home/></ReactiveFallback>)",
           R"(<ReactiveSequence><Nest arg0="1.000"/><Item arg0="-2.000"/><Position/></ReactiveSequence>)",
           R"(<ReactiveFallback><Repeat arg0="3"><Home/></Repeat><Stop/></ReactiveFallback>)",
           R"(<ReactiveSequence><ForceSuccess><Nest arg0="1.000"/></ForceSuccess><Home/></ReactiveSequence>)",
           R"(<Inverter><ForceFailure><Nest arg0="1.000"/></ForceFailure></Inverter>)",
           "<Stop/>"}) {
    EXPECT_EQ(simplified(text), expected(text, 0)) << text;
  }
}

std::unique_ptr<bt::Tree> built(const Genome& g, std::uint64_t seed) {
  const std::string text = "<root main_tree_to_execute=\"MainTree\"><BehaviorTree ID=\"MainTree\">" +
                           g.text(library()) + "</BehaviorTree></root>";
  bt::Diagnostics out;
  auto controller = xml::Controller::readText(text, "genome", out);
  EXPECT_TRUE(controller) << bt::formatAll(out) << text;
  return controller ? controller->build(seed) : nullptr;
}

nodes::RobotInputs randomInputs(bt::Rng& rng) {
  auto vec = [&] { return bt::Vec2::polar(rng.bernoulli(0.3) ? 0.0 : rng.uniform(0, 1.2), rng.uniform(-3.2, 3.2)); };
  nodes::RobotInputs in;
  in.vprox = vec(), in.vattr = vec(), in.vrecr = vec(), in.vhome = vec(), in.vlift = vec();
  in.sn = static_cast<double>(rng.uniformInt(0, 6));
  in.sr = static_cast<double>(rng.uniformInt(0, 2));
  in.sp = static_cast<double>(rng.uniformInt(0, 3));
  return in;
}

// Random genomes over every control node, decorator and execution node and the thesis'
// behaviours (conditions drawing random numbers among them): each simplified genome, built with the same generator
// seed and fed the same inputs, returns the same status and votes on every tick.
TEST(Simplify, ASimplifiedGenomeBehavesExactlyAsTheOriginal) {
  gp::PrimitiveSelection selection = gp::thesisConfig().primitives;
  selection.functions = {"ReactiveSequence", "ReactiveFallback", "Sequence", "Fallback", "Inverter",
                         "ForceSuccess", "ForceFailure", "Repeat"};
  selection.terminals = {"Movcs", "Movcv", "Movpv", "Mulas", "Mulav", "Rotav", "Ifsect", "Ifprob", "AlwaysSuccess",
                         "AlwaysFailure", "Exploration", "Stop", "Attraction", "Position", "Home", "NeighbourCount",
                         "FixedProbability", "Porter", "Nest", "LiftingPoint", "Item"};
  bt::Diagnostics out;
  const auto set = gp::PrimitiveSet::make(selection, library(), out);
  ASSERT_TRUE(set) << bt::formatAll(out);
  bt::Rng rng(20261215);
  int changed = 0, removed = 0;
  for (Genome& original : gp::rampedHalfAndHalf(*set, 400, 2, 5, rng)) {
    Genome simple = original;
    const int lost = gp::simplify(simple, library());
    ASSERT_EQ(simple.size(), original.size() - lost);
    if (lost == 0) continue;
    ++changed, removed += lost;
    auto a = built(original, 7), b = built(simple, 7);
    ASSERT_TRUE(a && b);
    bt::Rng inputs(static_cast<std::uint64_t>(changed));
    for (int tick = 0; tick < 300; ++tick) {
      const nodes::RobotInputs in = randomInputs(inputs);
      bt::Status sa{}, sb{};
      const nodes::RobotVotes va = nodes::tickRobot(*a, in, &sa), vb = nodes::tickRobot(*b, in, &sb);
      ASSERT_EQ(sa, sb) << "tick " << tick << "\n" << original.text(library()) << "\n" << simple.text(library());
      ASSERT_EQ(va.pvote, vb.pvote) << "tick " << tick << "\n" << original.text(library());
      ASSERT_EQ(va.vvote.x, vb.vvote.x) << "tick " << tick << "\n" << original.text(library());
      ASSERT_EQ(va.vvote.y, vb.vvote.y) << "tick " << tick << "\n" << original.text(library());
    }
    // Simplifying again finds nothing more.
    EXPECT_EQ(gp::simplify(simple, library()), 0) << simple.text(library());
  }
  EXPECT_GT(changed, 100);  // the property was tried on many genomes that did change
  EXPECT_GT(removed, 3 * changed / 2);
}

// Breeding with simplify="true": generation 0 and every offspring of later generations is
// simplified; without it, the same breeding leaves introns in place.
TEST(Simplify, BreedingSimplifiesEveryNewGenomeWhenAsked) {
  bt::Diagnostics out;
  auto config = gp::readConfigFile(std::string(SWARMBT_SOURCE_DIR) + "/examples/gp/deliver.xml", out);
  ASSERT_TRUE(config) << bt::formatAll(out);
  const auto set = gp::PrimitiveSet::make(config->primitives, library(), out);
  ASSERT_TRUE(set) << bt::formatAll(out);
  auto introns = [&](bool simplify) {
    config->simplify = simplify;
    config->init_depth_max = 4;  // deeper random trees, with introns to find
    config->max_depth = 8;
    config->max_size = 0;
    bt::Rng rng(3);
    std::vector<gp::Individual> population = gp::initialPopulation(*config, *set, rng);
    int found = 0;
    for (int generation = 0; generation < 5; ++generation) {
      for (std::size_t i = 0; i < population.size(); ++i) {
        population[i].fitness = static_cast<double>(population[i].size % 7);  // any ranking will do
        Genome copy = population[i].genome;
        found += gp::simplify(copy, library());
      }
      population = gp::nextGeneration(population, *config, *set, rng);
    }
    return found;
  };
  EXPECT_EQ(introns(true), 0);
  EXPECT_GT(introns(false), 50);
}

}  // namespace
}  // namespace swarmbt
