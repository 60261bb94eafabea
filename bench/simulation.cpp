// One evaluation of the collective-transport simulator (sim/), as the GP's fitness runs it,
// and its split into the stages of the control loop.
//   bench_simulation --benchmark_filter=Evaluation
// Counters: ms per evaluation of each stage (sense, control, messaging, act, physics), the
// simulated seconds per evaluation and the simulated-to-wall-time ratio ("x_realtime").
// Swarm size (issue 14): bench_simulation --benchmark_filter='SwarmSecond|Swarm1024'
//   BM_SwarmSecond/N: one simulated second (10 control steps) of N robots, the thesis scenario
//   scaled to the same density, robots spread over the arena; "robot_step" is the CPU time per
//   robot and control step. BM_SwarmSecondClustered/N: the same with the thesis' start region.
//   BM_Swarm1024Evaluation: a whole 130 s run of examples/scenarios/swarm1024.xml.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "bt/file_io.h"
#include "sim/evaluation.h"
#include "sim/scenario.h"
#include "sim/scenario_generation.h"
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

namespace {

// The thesis scenario (SPEC §11) scaled to N robots at the same density of robots and loads
// per m² of arena: an arena of side 5·sqrt(N/16) m (16 robots per 25 m²), 3·N/16 2-porter
// loads on a grid in the west (as the thesis' three at x = −1.5), markers every metre of the
// east wall. `spread`: the robots start anywhere in the arena (0.3 m from the walls), so every
// robot has the same neighbourhood on average at every N; otherwise they start, as in the
// thesis, in x in [0.1, 0.44] of the side east of the centre (a cluster 3.3 times as dense,
// whose inside robots have more neighbours the larger N is).
sim::Scenario scaledThesis(int robots, bool spread) {
  const double k = std::sqrt(robots / 16.0), half = 2.5 * k;
  sim::Scenario s = sim::thesisScenario();
  s.name = "thesis x" + std::to_string(robots / 16);
  s.arena_width_m = s.arena_height_m = 2 * half;
  s.robots = robots;
  s.start = spread ? sim::Region{-half + 0.3, half - 0.3, -half + 0.3, half - 0.3}
                   : sim::Region{0.5 * k, 2.2 * k, -2.2 * k, 2.2 * k};
  if (robots == 16) return s;  // the thesis' loads and nest
  s.nest_markers = sim::wallMarkers(s, {sim::WallSide::East, 1.0, -half, half});
  const int columns = static_cast<int>(std::lround(k)), rows = 3 * columns;
  s.loads = sim::gridLoads({{2}, columns, rows, {-half, -half + 2 * k, -2.25 * k, 2.25 * k}, 0.0});
  return s;
}

// One simulated second of N robots running the reference controller, after 10 s of exploration
// and 2 s of the controller (set up untimed in every iteration): seconds 12 to 13 of a run.
void swarmSecond(benchmark::State& state, bool spread, bool freeFlight = false) {
  const Controllers& c = controllers();
  const int n = static_cast<int>(state.range(0));
  sim::Scenario scenario = scaledThesis(n, spread);
  scenario.direct_free_robots = freeFlight;
  const auto explore = c.factory(*c.explore), controller = c.factory(*c.transport);
  std::uint64_t seed = 1;
  sim::StageTimes times;
  for (auto _ : state) {
    state.PauseTiming();
    auto world = std::make_unique<sim::World>(scenario, seed);
    std::vector<std::unique_ptr<bt::Tree>> exploreTrees, controlTrees;
    std::vector<bt::Tree*> explorePtrs, controlPtrs;
    // As evaluate() builds them: all exploration trees, then all controller trees.
    for (std::size_t i = 0; i < world->robotCount(); ++i) {
      exploreTrees.push_back(explore(i, sim::explorationSeed(seed, i)));
      explorePtrs.push_back(exploreTrees.back().get());
    }
    for (std::size_t i = 0; i < world->robotCount(); ++i) {
      controlTrees.push_back(controller(i, sim::controllerSeed(seed, i)));
      controlPtrs.push_back(controlTrees.back().get());
    }
    for (int k = 0; k < 100; ++k) world->step(explorePtrs);
    world->beginScoring();
    for (int k = 0; k < 20; ++k) world->step(controlPtrs);  // the controller's trees warm
    world->enableTiming(true);
    state.ResumeTiming();
    for (int k = 0; k < 10; ++k) world->step(controlPtrs);
    state.PauseTiming();
    times += world->stageTimes();
    world.reset();
    exploreTrees.clear();  // untimed: not at the end of the loop body, after ResumeTiming
    controlTrees.clear();
    ++seed;
    state.ResumeTiming();
  }
  state.counters["robots"] = n;
  const double perRobotStep = 1e9 / (static_cast<double>(times.steps) * n);  // ns
  state.counters["sense_ns"] = times.sense_s * perRobotStep;
  state.counters["control_ns"] = times.control_s * perRobotStep;
  state.counters["messaging_ns"] = times.messaging_s * perRobotStep;
  state.counters["act_ns"] = times.act_s * perRobotStep;
  state.counters["physics_ns"] = times.physics_s * perRobotStep;
  state.counters["robot_step"] =
      benchmark::Counter(10.0 * n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
// The robots spread over the arena: the same density everywhere, at every N.
void BM_SwarmSecond(benchmark::State& state) { swarmSecond(state, true); }
// The same with free flight (`<Physics free="direct"/>`): the robots clear of everything are
// not stepped by Box2D.
void BM_SwarmSecondFree(benchmark::State& state) { swarmSecond(state, true, true); }
// The robots starting in the thesis' start region, scaled: denser, the more so the larger N.
void BM_SwarmSecondClustered(benchmark::State& state) { swarmSecond(state, false); }
// Iterations: about 40,000 robot-steps timed at every size.
BENCHMARK(BM_SwarmSecond)->Arg(16)->Iterations(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwarmSecond)->Arg(64)->Iterations(64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwarmSecond)->Arg(256)->Iterations(16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwarmSecond)->Arg(1024)->Iterations(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwarmSecond)->Arg(4096)->Iterations(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwarmSecondFree)->Arg(16)->Iterations(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwarmSecondFree)->Arg(64)->Iterations(64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwarmSecondFree)->Arg(256)->Iterations(16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwarmSecondFree)->Arg(1024)->Iterations(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwarmSecondFree)->Arg(4096)->Iterations(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwarmSecondClustered)->Arg(16)->Iterations(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwarmSecondClustered)->Arg(64)->Iterations(64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwarmSecondClustered)->Arg(256)->Iterations(16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwarmSecondClustered)->Arg(1024)->Iterations(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwarmSecondClustered)->Arg(4096)->Iterations(2)->Unit(benchmark::kMillisecond);

// A whole run of the shipped 1,024-robot scenario (10 s exploration + 120 s reference
// controller, 216 loads): "x_realtime" is the simulated seconds per CPU second.
void BM_Swarm1024Evaluation(benchmark::State& state) {
  const Controllers& c = controllers();
  bt::Diagnostics d;
  const auto scenario = sim::readScenarioFile(std::string(SWARMBT_SOURCE_DIR) + "/examples/scenarios/swarm1024.xml", d);
  if (!scenario || !c.explore || !c.transport) {
    state.SkipWithError("cannot read examples/scenarios/swarm1024.xml or the controllers");
    return;
  }
  const auto explore = c.factory(*c.explore), controller = c.factory(*c.transport);
  sim::StageTimes times;
  double simulated = 0, evaluations = 0;
  for (auto _ : state) {
    sim::StageTimes t;
    sim::Scenario s = *scenario;
    s.direct_free_robots = state.range(0) != 0;
    const sim::Evaluation e = sim::evaluate(s, explore, controller, 1, nullptr, &t);
    benchmark::DoNotOptimize(e.fitness);
    times += t;
    simulated += static_cast<double>(t.steps) * 0.1;
    evaluations += 1;
  }
  report(state, times, simulated, evaluations);
}
BENCHMARK(BM_Swarm1024Evaluation)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
