// One tick of the Exploration behaviour (SPEC §6), built by hand through the manifest
// factories on a robot blackboard:
//   ReactiveFallback(ReactiveSequence(Ifsect {vprox} 0 127, Mulav {vscr} {vzero} -1 {vprox},
//                                     Movpv {vvote} {vscr} 64),
//                    Movcv {vvote} 0)
// Variants: no obstacle (vprox = (0, 0): Ifsect fails, Movcv runs) and an obstacle ahead
// (vprox = (0.5, ∠0.3): the whole sequence runs, with one random draw). One iteration is one
// bt::Tree::tick (reset of the per-tick entries, then the tree), so the time per iteration
// is the cost of a tick.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "bt/tree.h"
#include "nodes/manifest.h"
#include "nodes/robot_blackboard.h"

namespace {

using namespace swarmbt;

/// Makes a node through its manifest factory, resolving "{entry}" and literal arguments by the
/// types the manifest declares (as the XML builder does once per tree).
bt::Node& make(bt::Tree& tree, const char* name, const std::vector<std::string>& args) {
  const nodes::NodeSpec* spec = nodes::findNode(name);
  if (spec == nullptr || spec->args.size() != args.size()) {
    std::fprintf(stderr, "bench_tick: bad node %s\n", name);
    std::exit(1);
  }
  bt::Blackboard& bb = tree.blackboard();
  std::vector<nodes::Arg> resolved;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const nodes::ArgTypeInfo& info = nodes::info(spec->args[i].type);
    if (!info.entry) {
      resolved.emplace_back(std::stod(args[i]));
      continue;
    }
    const auto entry = bb.find(args[i].substr(1, args[i].size() - 2));
    if (!entry) {
      std::fprintf(stderr, "bench_tick: no entry %s\n", args[i].c_str());
      std::exit(1);
    }
    if (info.write)
      resolved.push_back(info.vector ? nodes::Arg(bb.vectorOut(*entry)) : nodes::Arg(bb.scalarOut(*entry)));
    else
      resolved.push_back(info.vector ? nodes::Arg(bb.vectorIn(*entry)) : nodes::Arg(bb.scalarIn(*entry)));
  }
  return spec->make(nodes::BuildContext{resolved, tree});
}

std::unique_ptr<bt::Tree> explorationTree(std::uint64_t seed) {
  auto tree = std::make_unique<bt::Tree>(nodes::robotBlackboardLayout(), seed);
  bt::Node& root = make(*tree, "ReactiveFallback", {});
  bt::Node& seq = make(*tree, "ReactiveSequence", {});
  seq.addChild(&make(*tree, "Ifsect", {"{vprox}", "0", "127"}));
  seq.addChild(&make(*tree, "Mulav", {"{vscr}", "{vzero}", "-1", "{vprox}"}));
  seq.addChild(&make(*tree, "Movpv", {"{vvote}", "{vscr}", "64"}));
  root.addChild(&seq);
  root.addChild(&make(*tree, "Movcv", {"{vvote}", "0"}));
  tree->setRoot(root);
  return tree;
}

void tickExploration(benchmark::State& state, bt::Vec2 vprox, bool obstacleBranch) {
  auto tree = explorationTree(1);
  bt::Blackboard& bb = tree->blackboard();
  bb.vector(nodes::kVprox) = vprox;
  // Check once that the intended branch runs: the obstacle branch writes vscr = -vprox.
  if (tree->tick() != bt::Status::Success || (bb.vector(nodes::kVscr).length() > 0) != obstacleBranch) {
    state.SkipWithError("the tree did not take the intended branch");
    return;
  }
  for (auto _ : state) {
    bt::Status s = tree->tick();
    benchmark::DoNotOptimize(s);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
  benchmark::DoNotOptimize(bb.vector(nodes::kVvote));
}

void BM_TickExplorationNoObstacle(benchmark::State& state) {
  tickExploration(state, {0, 0}, false);
}
BENCHMARK(BM_TickExplorationNoObstacle);

void BM_TickExplorationObstacleAhead(benchmark::State& state) {
  tickExploration(state, bt::Vec2::polar(0.5, 0.3), true);
}
BENCHMARK(BM_TickExplorationObstacleAhead);

}  // namespace
