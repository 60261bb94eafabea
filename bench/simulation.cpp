// One evaluation of the collective-transport simulator (sim/), as the GP's fitness runs it,
// and its split into the stages of the control loop.
//   bench_simulation --benchmark_filter=Evaluation
// Counters: ms per evaluation of each stage (sense, control, messaging, act, physics), the
// simulated seconds per evaluation and the simulated-to-wall-time ratio ("x_realtime").
#include <benchmark/benchmark.h>

#include <string>

#include "bt/file_io.h"
#include "sim/evaluation.h"
#include "sim/scenario.h"
#include "sim/world.h"
#include "xml/behaviour_library.h"
#include "xml/builder.h"
#include "xml/tree_document.h"

namespace {

using namespace swarmbt;

struct Controllers {
  xml::BehaviourLibrary library = xml::BehaviourLibrary::shipped();
  std::optional<xml::TreeDocument> explore, transport;

  Controllers() {
    bt::Diagnostics d;
    explore = xml::readTreeText(R"(<BehaviorTree ID="MainTree"><Exploration/></BehaviorTree>)", "", library, d);
    transport = xml::readTreeFile(std::string(SWARMBT_SOURCE_DIR) + "/examples/controllers/transport.xml", library, d);
  }
  sim::ControllerFactory factory(const xml::TreeDocument& doc) const {
    return [this, &doc](std::size_t, std::uint64_t seed) {
      bt::Diagnostics d;
      return xml::buildTree(doc, library, seed, d);
    };
  }
};

const Controllers& controllers() {
  static const Controllers c;
  return c;
}

void report(benchmark::State& state, const sim::StageTimes& t, double simulated_s, double evaluations) {
  const double perEval = 1e3 / evaluations;
  state.counters["sense_ms"] = t.sense_s * perEval;
  state.counters["control_ms"] = t.control_s * perEval;
  state.counters["messaging_ms"] = t.messaging_s * perEval;
  state.counters["act_ms"] = t.act_s * perEval;
  state.counters["physics_ms"] = t.physics_s * perEval;
  state.counters["sim_s"] = simulated_s / evaluations;
  state.counters["x_realtime"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}

// The reference controller on the thesis scenario (seed 1); the run ends when the last load
// is delivered (about 67 s of the 120 s).
void BM_EvaluationReference(benchmark::State& state) {
  const Controllers& c = controllers();
  if (!c.explore || !c.transport) {
    state.SkipWithError("cannot read examples/controllers/transport.xml");
    return;
  }
  const sim::Scenario scenario = sim::thesisScenario();
  const auto explore = c.factory(*c.explore), controller = c.factory(*c.transport);
  sim::StageTimes times;
  double simulated = 0, evaluations = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    sim::StageTimes t;
    const sim::Evaluation e = sim::evaluate(scenario, explore, controller, seed, nullptr, &t);
    benchmark::DoNotOptimize(e.fitness);
    times += t;
    simulated += static_cast<double>(t.steps) * 0.1;
    evaluations += 1;
  }
  report(state, times, simulated, evaluations);
}
BENCHMARK(BM_EvaluationReference)->Unit(benchmark::kMillisecond);

// A full-length evaluation (10 s + 120 s, nothing delivered): the reference controller with
// the nest moved out of reach, i.e. robots that find, lift and carry loads but never lower them.
void BM_EvaluationFullLength(benchmark::State& state) {
  const Controllers& c = controllers();
  if (!c.explore || !c.transport) {
    state.SkipWithError("cannot read examples/controllers/transport.xml");
    return;
  }
  sim::Scenario scenario = sim::thesisScenario();
  scenario.nest_radius_m = 0.01;  // no porter can be at the nest: loads are carried, never delivered
  const auto explore = c.factory(*c.explore), controller = c.factory(*c.transport);
  sim::StageTimes times;
  double simulated = 0, evaluations = 0;
  for (auto _ : state) {
    sim::StageTimes t;
    const sim::Evaluation e = sim::evaluate(scenario, explore, controller, 1, nullptr, &t);
    benchmark::DoNotOptimize(e.fitness);
    times += t;
    simulated += static_cast<double>(t.steps) * 0.1;
    evaluations += 1;
  }
  report(state, times, simulated, evaluations);
}
BENCHMARK(BM_EvaluationFullLength)->Unit(benchmark::kMillisecond);

// A full-length evaluation of robots that only explore (a typical early GP individual).
void BM_EvaluationExplorationOnly(benchmark::State& state) {
  const Controllers& c = controllers();
  const sim::Scenario scenario = sim::thesisScenario();
  const auto explore = c.factory(*c.explore);
  sim::StageTimes times;
  double simulated = 0, evaluations = 0;
  for (auto _ : state) {
    sim::StageTimes t;
    const sim::Evaluation e = sim::evaluate(scenario, explore, explore, 1, nullptr, &t);
    benchmark::DoNotOptimize(e.fitness);
    times += t;
    simulated += static_cast<double>(t.steps) * 0.1;
    evaluations += 1;
  }
  report(state, times, simulated, evaluations);
}
BENCHMARK(BM_EvaluationExplorationOnly)->Unit(benchmark::kMillisecond);

// Building the 32 trees of one evaluation (16 robots x exploration + controller).
void BM_BuildTrees(benchmark::State& state) {
  const Controllers& c = controllers();
  const auto explore = c.factory(*c.explore), controller = c.factory(*c.transport);
  for (auto _ : state)
    for (std::size_t i = 0; i < 16; ++i) {
      benchmark::DoNotOptimize(explore(i, i));
      benchmark::DoNotOptimize(controller(i, i));
    }
}
BENCHMARK(BM_BuildTrees)->Unit(benchmark::kMicrosecond);

// One control step of the world alone (sense .. physics), mid-run of the reference controller.
void BM_ControlStep(benchmark::State& state) {
  const Controllers& c = controllers();
  const sim::Scenario scenario = sim::thesisScenario();
  sim::World world(scenario, 1);
  std::vector<std::unique_ptr<bt::Tree>> trees;
  std::vector<bt::Tree*> ptrs;
  const auto controller = c.factory(*c.transport);
  for (std::size_t i = 0; i < world.robotCount(); ++i) {
    trees.push_back(controller(i, i));
    ptrs.push_back(trees.back().get());
  }
  for (int k = 0; k < 100; ++k) world.step(ptrs);
  for (auto _ : state) world.step(ptrs);
}
BENCHMARK(BM_ControlStep)->Unit(benchmark::kMicrosecond);

}  // namespace
