#include "sim/evaluation.h"

#include "bt/parallel.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include "bt/json.h"
#include "bt/parallel.h"
#include "bt/random.h"
#include "sim/constants.h"
#include "sim/task_objective.h"
#include "sim/trace.h"
#include "sim/world.h"

namespace swarmbt::sim {

std::uint64_t controllerSeed(std::uint64_t run_seed, std::size_t robot) { return bt::Rng::derive(run_seed, robot); }
std::uint64_t explorationSeed(std::uint64_t run_seed, std::size_t robot) {
  return bt::Rng::derive(bt::Rng::derive(run_seed, kExplorationStream), robot);
}

Evaluation fitnessOf(const World& world, std::uint64_t seed) {
  Evaluation e;
  e.seed = seed;
  e.continuous = world.scenario().loads_return;
  const double tSim = std::max(world.scoredTime_s(), kControlPeriod_s);
  for (std::size_t k = 0; k < world.loadCount(); ++k) {
    const LoadState& l = world.load(k);
    LoadResult r;
    r.id = l.id;
    r.porters = l.geometry.porters;
    r.lifted = l.lifted;
    r.delivered = l.deliveries > 0;
    r.deliveries = l.deliveries;
    r.delivered_at_s = r.delivered ? l.delivered_at_s : 0.0;
    r.t_life_s = r.delivered ? std::max(l.delivered_at_s, kControlPeriod_s) : tSim;
    double cover = 0;
    for (double c : l.cover_s) cover += c;
    r.t_cover_s = l.cover_s.empty() ? 0.0 : cover / static_cast<double>(l.cover_s.size());
    r.x_initial_m = l.x_initial_m;
    const bt::Vec2 last = r.delivered ? l.position_delivered_m : l.position_m;  // of the first life
    r.x_final_m = last.x;
    r.f1 = (r.x_final_m - r.x_initial_m) / (r.t_life_s * kRobotSpeedMax_mps);
    r.f2 = r.lifted ? 0.0 : -1.0;
    r.f3 = r.t_cover_s / r.t_life_s;
    r.nest_gap_initial_m = nestGap_m(world.scenario(), l.position_initial_m);
    r.nest_gap_final_m = nestGap_m(world.scenario(), last);
    r.progress = r.nest_gap_initial_m > 0
                     ? std::clamp(1.0 - r.nest_gap_final_m / r.nest_gap_initial_m, 0.0, 1.0)
                     : 1.0;
    r.task = loadTaskScore(r, static_cast<double>(world.scenario().controlSteps()) / kControlRate_hz);
    e.task += r.task;
    e.fitness += r.f1 + r.f2 + r.f3;
    e.lifted += r.lifted ? 1 : 0;
    e.delivered += r.delivered ? 1 : 0;
    e.deliveries += r.deliveries;
    e.loads.push_back(r);
  }
  const double n = static_cast<double>(e.loads.size());
  e.normalised = n > 0 ? (e.fitness + n) / (3.0 * n) : 0.0;
  e.task = n > 0 ? e.task / n : 0.0;
  return e;
}

Evaluation evaluate(const Scenario& scenario, const ControllerFactory& explore, const ControllerFactory& controller,
                    std::uint64_t seed, TraceSink* trace, StageTimes* times) {
  World world(scenario, seed);
  world.enableTiming(times != nullptr);
  const std::size_t n = world.robotCount();
  std::vector<std::unique_ptr<bt::Tree>> exploreTrees(n), controlTrees(n);
  std::vector<bt::Tree*> explorePtrs(n), controlPtrs(n);
  // All exploration trees, then all controller trees: each phase ticks trees that lie
  // together in memory (at a thousand robots they no longer fit the caches).
  for (std::size_t i = 0; i < n; ++i)
    if (explore) exploreTrees[i] = explore(i, explorationSeed(seed, i));
  for (std::size_t i = 0; i < n; ++i)
    if (controller) controlTrees[i] = controller(i, controllerSeed(seed, i));
  for (std::size_t i = 0; i < n; ++i) {
    explorePtrs[i] = exploreTrees[i].get();
    controlPtrs[i] = controlTrees[i].get();
  }
  if (trace) trace->begin(world, seed);
  for (int k = 0, steps = scenario.exploreSteps(); k < steps; ++k) {
    world.step(explorePtrs);
    if (trace) trace->step(world);
  }
  world.beginScoring();
  for (int k = 0, steps = scenario.controlSteps(); k < steps && !world.allDelivered(); ++k) {
    world.step(controlPtrs);
    if (trace) trace->step(world);
  }
  Evaluation e = fitnessOf(world, seed);
  if (trace) trace->end(e);
  if (times) *times += world.stageTimes();
  return e;
}

std::vector<Evaluation> evaluateMany(const Scenario& scenario, const ControllerFactory& explore,
                                     const ControllerFactory& controller, std::span<const std::uint64_t> seeds,
                                     unsigned threads, const Progress& progress) {
  std::vector<Evaluation> results(seeds.size());
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(seeds.size(), 1)));
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex progressMutex;
  auto work = [&] {
    for (std::size_t i = next++; i < seeds.size(); i = next++) {
      results[i] = evaluate(scenario, explore, controller, seeds[i]);
      if (progress) {
        std::lock_guard<std::mutex> lock(progressMutex);
        progress(++done, seeds.size());
      }
    }
  };
  bt::runInParallel(threads, work);  // fewer threads if the system has no more: the same results
  return results;
}

MeanEvaluation mean(std::span<const Evaluation> runs) {
  MeanEvaluation m;
  if (runs.empty()) return m;
  for (const Evaluation& e : runs) {
    m.fitness += e.fitness;
    m.normalised += e.normalised;
    m.lifted += e.lifted;
    m.delivered += e.delivered;
    m.deliveries += e.deliveries;
    m.continuous = m.continuous || e.continuous;
    m.task += e.task;
  }
  const double k = static_cast<double>(runs.size());
  m.fitness /= k;
  m.normalised /= k;
  m.lifted /= k;
  m.delivered /= k;
  m.deliveries /= k;
  m.task /= k;
  return m;
}

bt::Json toJsonValue(const Evaluation& e, int decimals, bool with_task) {
  auto num = [decimals](double v) { return decimals < 0 ? bt::jsonNumber(v) : bt::jsonRounded(v, decimals); };
  bt::Json loads = bt::Json::array();
  for (const LoadResult& l : e.loads) {
    bt::Json load;
    load["id"] = l.id;
    load["porters"] = l.porters;
    load["f1"] = num(l.f1);
    load["f2"] = num(l.f2);
    load["f3"] = num(l.f3);
    load["lifted"] = l.lifted;
    load["delivered"] = l.delivered;
    if (e.continuous) load["deliveries"] = l.deliveries;
    load["delivered_at"] = l.delivered ? num(l.delivered_at_s) : bt::Json(nullptr);
    load["t_cover"] = num(l.t_cover_s);
    load["x_initial"] = num(l.x_initial_m);
    load["x_final"] = num(l.x_final_m);
    if (with_task) {
      load["progress"] = num(l.progress);
      load["task"] = num(l.task);
    }
    loads.push_back(std::move(load));
  }
  bt::Json run;
  run["seed"] = e.seed;
  run["fitness"] = num(e.fitness);
  run["normalised"] = num(e.normalised);
  run["lifted"] = e.lifted;
  run["delivered"] = e.delivered;
  if (e.continuous) run["deliveries"] = e.deliveries;
  if (with_task) run["task"] = num(e.task);
  run["loads"] = std::move(loads);
  return run;
}

std::string toJson(const Evaluation& e, int decimals) { return bt::jsonText(toJsonValue(e, decimals)); }

bt::Json toJsonValue(const MeanEvaluation& m) {
  bt::Json out;
  out["fitness"] = bt::jsonNumber(m.fitness);
  out["normalised"] = bt::jsonNumber(m.normalised);
  out["lifted"] = bt::jsonNumber(m.lifted);
  out["delivered"] = bt::jsonNumber(m.delivered);
  if (m.continuous) out["deliveries"] = bt::jsonNumber(m.deliveries);
  out["task"] = bt::jsonNumber(m.task);
  return out;
}

}  // namespace swarmbt::sim
