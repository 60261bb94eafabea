#pragma once
// Final validation: a sharper, more honest best.xml. Validation (gp/validation.h) keeps the
// best of dozens of genomes on the same 16 seeds, and that maximum is flattered by luck (the
// winner's curse). So a run also keeps its leaders, the few genomes with the highest
// validation fitness (and a seeded run's seed), and when the run is complete simulates them on
// seeds of their own that neither selection nor validation has seen. best.xml is then the
// leader with the highest mean over its validation and final seeds together, and its final
// figures alone, on seeds nothing was chosen on, are reported beside the validation ones.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "gp/evaluation.h"
#include "gp/validation.h"
#include "xml/behaviour_library.h"

namespace swarmbt::gp {

/// A validated individual and where it came from.
struct Leader {
  Individual individual;
  int generation = -1;
  int index = -1;
  Validated validation;  ///< its figures on the validation seeds
  bool pinned = false;   ///< a seeded run's seed: always a finalist, never pushed out
};

/// The final seeds of a run: `count` seeds derived from the master seed alone, a stream of
/// their own (disjoint in practice from the evaluation and validation seeds; runEvolution
/// checks it).
std::vector<std::uint64_t> finalSeeds(std::uint64_t master_seed, int count);

/// Adds `candidate` to `leaders` when its validation fitness is among the `top` highest of the
/// unpinned leaders (strictly higher than the last to enter; ties keep the earlier one) and its
/// genome is not there yet. Unpinned leaders stay sorted best first; pinned ones stay where
/// they are and do not count towards `top`.
void admitLeader(std::vector<Leader>& leaders, Leader candidate, int top, const xml::BehaviourLibrary& library);

/// Simulates the leaders that `record` does not hold yet on the final seeds and adds them to it
/// (as validate() does). Returns the simulations run.
std::uint64_t validateFinalists(const std::vector<Leader>& leaders, ValidationRecord& record,
                                const FitnessFunction& fitness, std::span<const std::uint64_t> seeds, int threads,
                                const xml::BehaviourLibrary& library, SimulationFarm* farm = nullptr);

/// The mean fitness of a leader over its validation and final runs together.
double pooledFitness(const Validated& validation, const Validated& final_runs);

/// The index of the leader with the highest pooled fitness (ties to the earlier leader); every
/// leader must be in `record`. nullopt when there are no leaders.
std::optional<std::size_t> finalChoice(const std::vector<Leader>& leaders, const ValidationRecord& record,
                                       const xml::BehaviourLibrary& library);

}  // namespace swarmbt::gp
