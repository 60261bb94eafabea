#pragma once
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "gp/genome.h"
#include "xml/behaviour_library.h"

namespace swarmbt::gp {

/// What one evaluation run gives: the value of the run's objective, normalised, and deliveries.
struct FitnessResult {
  double fitness = 0.0;     ///< the objective the run optimises (F, or the task objective)
  double normalised = 0.0;  ///< its normalised form in [0, 1]
  double delivered = 0.0;   ///< loads delivered (reported, never selected on)
};

/// The fitness of a framed controller (ReactiveFallback(Avoidance, evolved), a compact element
/// of a document that lives while the call runs) for one evaluation seed. It is called from
/// several threads at once, so it must be thread-safe, and its result must depend only on
/// its arguments. The GP has no physics: the app injects the simulator here, tests a stub.
using FitnessFunction = std::function<FitnessResult(const tinyxml2::XMLElement& controller, std::uint64_t seed)>;

/// One member of a population.
struct Individual {
  Genome genome;
  std::string origin;       ///< how it was made: random, seed, variant, elite, crossover, reproduction
  double fitness = 0.0;     ///< mean F over the generation's evaluations
  double normalised = 0.0;  ///< mean normalised F
  double delivered = 0.0;   ///< mean loads delivered per run
  int size = 0;             ///< l: nodes, a behaviour counting one (SPEC §12)
  int depth = 0;            ///< edges of the evolved subtree
};

class SimulationFarm;  // gp/simulation_farm.h

/// The seeds of generation g's evaluations: the same n_evals seeds for every individual of
/// that generation, derived from the master seed and g alone.
std::vector<std::uint64_t> evaluationSeeds(std::uint64_t master_seed, int generation, int evals);

/// Evaluates every individual on every seed, framed, on `threads` threads (0: one per
/// hardware thread), and sets fitness and normalised to the means over the seeds (summed in
/// seed order, so the result does not depend on the threads) and size and depth. Individuals
/// with the same canonical text are simulated once. `delivered` is averaged likewise. Returns the number of fitness calls
/// made. An exception thrown by the fitness function, or a non-finite fitness, is rethrown /
/// thrown (std::runtime_error) after all threads have stopped.
/// `per_seed` (optional) gets, for every individual, its fitness on each seed in seed order.
/// With a `farm` the simulations run there instead of on `threads` threads (and `fitness` is
/// not called); the results are the same.
std::uint64_t evaluatePopulation(std::vector<Individual>& population, const FitnessFunction& fitness,
                                 std::span<const std::uint64_t> seeds, int threads,
                                 const xml::BehaviourLibrary& library,
                                 std::vector<std::vector<double>>* per_seed = nullptr,
                                 SimulationFarm* farm = nullptr);

}  // namespace swarmbt::gp
