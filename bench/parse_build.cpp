// Cost of reading and building trees from XML, and of one tick of a tree built from XML.
//   BM_ReadTreeText   xml::readTreeText of a ~50-node controller (parse, normalise, check)
//   BM_ParseAndBuild  readTreeText + xml::buildTree of the same text: what a GP evaluation or
//                     `swarmbt tick` pays once per tree
//   BM_TickExplorationFromXml/no_obstacle, /obstacle_ahead
//                     one bt::Tree::tick of <BehaviorTree><Exploration/></BehaviorTree>; with
//                     no obstacle Ifsect fails and Movcv votes; with one ahead the whole
//                     sequence runs, with one random draw in Movpv
// The shipped behaviour library is loaded once, outside the timed loops. Counters:
// xml_nodes (elements as `swarmbt check` counts them, a behaviour being one) and
// built_nodes (nodes of the executable tree, behaviours expanded).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "bt/tree.h"
#include "bt/vec2.h"
#include "nodes/robot_blackboard.h"
#include "xml/behaviour_library.h"
#include "xml/builder.h"
#include "xml/tree_document.h"

namespace {

using namespace swarmbt;

/// A controller of 49 elements (SubTree counted as the tree it names; 80 nodes once built): behaviours and
/// primitives, every control node and decorator, two trees.
const char* kController = R"(<root BTCPP_format="4" main_tree_to_execute="Controller">
  <BehaviorTree ID="Controller">
    <ReactiveFallback>
      <Avoidance/>
      <Sequence name="forage">
        <ReactiveFallback>
          <ReactiveSequence>
            <NeighbourCount arg0="2.000" arg1="3.500"/>
            <Attraction arg0="2.500"/>
          </ReactiveSequence>
          <ReactiveSequence>
            <RecruiterCount arg0="-1.000" arg1="1.000"/>
            <Recruitment arg0="-1.500"/>
          </ReactiveSequence>
          <Exploration/>
        </ReactiveFallback>
        <Repeat arg0="3">
          <ReactiveSequence>
            <Ifsect arg0="{vlift}" arg1="0" arg2="64"/>
            <Mulav arg0="{vscr}" arg1="{vlift}" arg2="0.500" arg3="{vprox}"/>
            <Rotav arg0="{vvote}" arg1="{vscr}" arg2="32" arg3="{vattr}"/>
          </ReactiveSequence>
        </Repeat>
        <Fallback>
          <ReactiveSequence>
            <LiftingPoint arg0="4.000"/>
            <Movcs arg0="{pvote}" arg1="127"/>
          </ReactiveSequence>
          <ReactiveSequence>
            <Porter arg0="-2.000"/>
            <Position/>
          </ReactiveSequence>
          <ReactiveSequence>
            <Inverter>
              <Item arg0="1.000"/>
            </Inverter>
            <Home/>
          </ReactiveSequence>
          <ReactiveSequence>
            <Nest arg0="8.000"/>
            <Movcs arg0="{pvote}" arg1="-128"/>
          </ReactiveSequence>
        </Fallback>
        <ForceSuccess>
          <ReactiveSequence>
            <Ifprob arg0="{sn}" arg1="1.500" arg2="2.000"/>
            <Mulas arg0="{sscr}" arg1="{sscr}" arg2="1.000" arg3="{sn}"/>
            <Movpv arg0="{vscr}" arg1="{vhome}" arg2="16"/>
          </ReactiveSequence>
        </ForceSuccess>
        <ForceFailure>
          <Sequence>
            <AlwaysSuccess/>
            <Movcv arg0="{vscr}" arg1="-32"/>
          </Sequence>
        </ForceFailure>
        <SubTree ID="Scan"/>
      </Sequence>
    </ReactiveFallback>
  </BehaviorTree>
  <BehaviorTree ID="Scan">
    <ReactiveFallback>
      <ReactiveSequence>
        <Ifsect arg0="{vprox}" arg1="64" arg2="32"/>
        <Rotav arg0="{vvote}" arg1="{vzero}" arg2="-64" arg3="{vprox}"/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Ifsect arg0="{vprox}" arg1="-64" arg2="32"/>
        <Rotav arg0="{vvote}" arg1="{vzero}" arg2="64" arg3="{vprox}"/>
      </ReactiveSequence>
      <FixedProbability arg0="0.000"/>
      <AlwaysFailure/>
      <Stop/>
    </ReactiveFallback>
  </BehaviorTree>
</root>
)";

const xml::BehaviourLibrary& library() {
  static const xml::BehaviourLibrary shipped = xml::BehaviourLibrary::shipped();
  return shipped;
}

[[noreturn]] void fail(const char* what, const bt::Diagnostics& d) {
  std::fprintf(stderr, "bench_parse_build: %s\n%s", what, bt::formatAll(d).c_str());
  std::exit(1);
}

std::unique_ptr<bt::Tree> build(const char* text, xml::TreeStats* stats = nullptr) {
  bt::Diagnostics d;
  const auto doc = xml::readTreeText(text, "bench.xml", library(), d);
  if (!doc) fail("the benchmark tree does not read", d);
  if (stats) *stats = xml::treeStats(*doc->mainBody());
  auto tree = xml::buildTree(*doc, library(), 1, d);
  if (!tree) fail("the benchmark tree does not build", d);
  return tree;
}

void setCounters(benchmark::State& state) {
  xml::TreeStats stats;
  const auto tree = build(kController, &stats);
  state.counters["xml_nodes"] = stats.nodes;
  state.counters["built_nodes"] = static_cast<double>(tree->size());
}

void BM_ReadTreeText(benchmark::State& state) {
  const xml::BehaviourLibrary& lib = library();
  for (auto _ : state) {
    bt::Diagnostics d;
    auto doc = xml::readTreeText(kController, "bench.xml", lib, d);
    benchmark::DoNotOptimize(doc);
  }
  setCounters(state);
}
BENCHMARK(BM_ReadTreeText);

void BM_ParseAndBuild(benchmark::State& state) {
  const xml::BehaviourLibrary& lib = library();
  std::uint64_t seed = 0;
  for (auto _ : state) {
    bt::Diagnostics d;
    const auto doc = xml::readTreeText(kController, "bench.xml", lib, d);
    auto tree = xml::buildTree(*doc, lib, ++seed, d);
    benchmark::DoNotOptimize(tree);
  }
  setCounters(state);
}
BENCHMARK(BM_ParseAndBuild);

void BM_TickExplorationFromXml(benchmark::State& state, bt::Vec2 vprox) {
  auto tree = build("<BehaviorTree><Exploration/></BehaviorTree>");
  tree->blackboard().vector(nodes::kVprox) = vprox;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tree->tick());
    benchmark::DoNotOptimize(tree->blackboard().vector(nodes::kVvote));
  }
  state.counters["built_nodes"] = static_cast<double>(tree->size());
}
BENCHMARK_CAPTURE(BM_TickExplorationFromXml, no_obstacle, bt::Vec2{0.0, 0.0});
BENCHMARK_CAPTURE(BM_TickExplorationFromXml, obstacle_ahead, bt::Vec2::polar(0.5, 0.3));

}  // namespace
