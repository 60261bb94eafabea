#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "bt/tree.h"
#include "sim/scenario.h"
#include "sim/stage_times.h"

namespace swarmbt::sim {

class TraceSink;
class World;

/// Makes one robot's tree: a robot blackboard (nodes::robotBlackboardSchema) and a generator
/// seeded with `seed`. Called once per robot and phase of every evaluation, possibly from
/// several threads at once (evaluateMany): it must be thread-safe. A null tree votes nothing.
using ControllerFactory = std::function<std::unique_ptr<bt::Tree>(std::size_t robot, std::uint64_t seed)>;

/// One load's outcome (SPEC §10). In the continuous task (Scenario::loads_return) everything
/// but `deliveries` is of the load's first life, up to its first delivery (docs/simulator.md).
struct LoadResult {
  int id = 0;
  int porters = 0;
  double f1 = 0;  ///< (X_final − X_initial) / (t_life · V_max)
  double f2 = 0;  ///< −1 if never lifted, else 0
  double f3 = 0;  ///< t_cover / t_life
  bool lifted = false;
  bool delivered = false;
  int deliveries = 0;         ///< times delivered (more than once only in the continuous task)
  double delivered_at_s = 0;  ///< controller time of the (first) delivery (valid when delivered)
  double t_life_s = 0;        ///< delivered_at_s, else t_sim
  double t_cover_s = 0;       ///< mean over the lifting points of the time a robot was under it
  double x_initial_m = 0, x_final_m = 0;
  double nest_gap_initial_m = 0;  ///< nestGap_m of the centre at the start of the scoring
  double nest_gap_final_m = 0;    ///< the same now (at the delivery, for a delivered load)
  double progress = 0;            ///< 1 − final/initial gap, in [0, 1] (1 if it started in the nest zone)
  double task = 0;                ///< this load's share of the task objective (sim/task_objective.h)
};

/// The outcome of one run.
struct Evaluation {
  std::uint64_t seed = 0;
  double fitness = 0;     ///< F = Σ (f1 + f2 + f3), in [−n, 2n]
  double normalised = 0;  ///< (F + n) / (3n), in [0, 1]
  int lifted = 0;         ///< loads ever lifted
  int delivered = 0;      ///< loads delivered
  int deliveries = 0;     ///< deliveries of all loads (the continuous task: unbounded)
  bool continuous = false;  ///< the scenario's continuous task: output shows the deliveries
  double task = 0;        ///< the task objective: the mean of the loads' task scores, in [0, 1]
  std::vector<LoadResult> loads;  ///< in id order
};

/// The fitness of a world's current state as if the run ended now (t_sim = the controller
/// time simulated so far, at least one step).
Evaluation fitnessOf(const World& world, std::uint64_t seed);

/// Seeds of run `seed` (docs/simulator.md): robot i's controller tree gets derive(seed, i),
/// its exploration tree derive(derive(seed, kExplorationStream), i).
inline constexpr std::uint64_t kExplorationStream = 0x4558504c4f524531ULL;  // "EXPLORE1"
std::uint64_t controllerSeed(std::uint64_t run_seed, std::size_t robot);
std::uint64_t explorationSeed(std::uint64_t run_seed, std::size_t robot);

/// One run (SPEC §11): robots placed from `seed`, t_explore with `explore`'s trees (not
/// scored), then t_sim with `controller`'s trees; it ends early once every load is
/// delivered (never in the continuous task). Re-entrant: no global state, safe to call from many threads at once.
/// `trace` (optional) gets every control step; `times` (optional) accumulates stage timing.
Evaluation evaluate(const Scenario& scenario, const ControllerFactory& explore, const ControllerFactory& controller,
                    std::uint64_t seed, TraceSink* trace = nullptr, StageTimes* times = nullptr);

/// Called after each finished run with (runs done, runs in all); never concurrently.
using Progress = std::function<void(std::size_t done, std::size_t total)>;

/// evaluate() for each seed, on `threads` threads (0: one per hardware thread). The result i
/// belongs to seeds[i] and does not depend on the number of threads.
std::vector<Evaluation> evaluateMany(const Scenario& scenario, const ControllerFactory& explore,
                                     const ControllerFactory& controller, std::span<const std::uint64_t> seeds,
                                     unsigned threads = 1, const Progress& progress = {});

/// The mean of several runs: fitness, normalised, lifted, delivered, deliveries and task
/// averaged; continuous if any run is.
struct MeanEvaluation {
  double fitness = 0, normalised = 0, lifted = 0, delivered = 0, deliveries = 0, task = 0;
  bool continuous = false;
};
MeanEvaluation mean(std::span<const Evaluation> runs);

/// One run as a JSON object, the one place that says what a run's JSON holds (the shape of
/// `swarmbt simulate --json`'s runs, and the trace summary's fields):
/// {"seed":1,"fitness":F,"normalised":x,"lifted":n,"delivered":n,"loads":[...]}.
/// `decimals` < 0 writes the shortest exact form of every number, else rounds (bt/json.h).
/// `with_task` adds the task objective: "task" after "delivered", and "progress" and "task" at
/// the end of each load (`simulate --json` has them; the trace summary leaves them out).
/// A continuous run adds "deliveries" after "delivered", in the run and in each load.
nlohmann::ordered_json toJsonValue(const Evaluation& evaluation, int decimals = -1, bool with_task = false);
/// toJsonValue() as one line of text.
std::string toJson(const Evaluation& evaluation, int decimals = -1);

/// The mean as a JSON object {"fitness":..,"normalised":..,"lifted":..,"delivered":..,"task":..},
/// numbers exact; "deliveries" after "delivered" when continuous.
nlohmann::ordered_json toJsonValue(const MeanEvaluation& mean);

}  // namespace swarmbt::sim
