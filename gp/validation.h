#pragma once
// Validation: an honest best. Each generation the top few individuals (by the fitness the GP
// selects on) are simulated again on a fixed set of validation seeds that no selection ever
// sees, and best.xml is the individual with the best validation figure so far. Every genome
// is validated once (a record keyed by its canonical text), so long-lived elites cost nothing.

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "gp/evaluation.h"
#include "xml/behaviour_library.h"

namespace swarmbt::gp {

/// A genome's means over the validation seeds.
struct Validated {
  double fitness = 0, normalised = 0, delivered = 0;
  std::vector<double> runs;  ///< the fitness on each validation seed, in seed order
};

/// Whether `a` is better than `b` on the validation seeds beyond their noise: the mean of the
/// paired differences a_k − b_k exceeds `z` times its standard error sd/√V (sample standard
/// deviation), or, when every difference is the same, is above 0. Without per-seed values (a
/// state written before they were kept), whether a's mean is higher.
bool clearlyBetter(const Validated& a, const Validated& b, double z);

/// The z a candidate needs to replace best.xml in a seeded run. A run validates dozens of
/// genomes, so a threshold of one or two standard errors is passed by luck: at z = 2, 30
/// generations from examples/gp/seed.xml replaced the seed by a variant 0.036 better on the 16
/// validation seeds that was 0.016 worse on 20 others.
inline constexpr double kSeedReplacementZ = 3.0;

/// Validation results by canonical genome text.
using ValidationRecord = std::map<std::string, Validated>;

/// `count` seeds derived from the master seed and a stream tag alone: the seeds of one purpose
/// (validation, final validation), the same in every generation.
std::vector<std::uint64_t> seedStream(std::uint64_t master_seed, std::uint64_t stream, int count);

/// The validation seeds of a run: `count` seeds derived from the master seed alone (a stream
/// of their own), the same in every generation.
std::vector<std::uint64_t> validationSeeds(std::uint64_t master_seed, int count);

/// Whether any of `seeds` is a validation seed.
bool overlaps(std::span<const std::uint64_t> seeds, std::span<const std::uint64_t> validation);

/// The indices of an evaluated generation to validate: the indices in `always` first (a seeded
/// run's seed, the baseline that later candidates are compared with), then the `top` highest
/// fitness values with genome texts not yet chosen (ties to the lower index), best first.
std::vector<std::size_t> validationCandidates(const std::vector<Individual>& evaluated, int top,
                                              std::span<const std::size_t> always,
                                              const xml::BehaviourLibrary& library);

/// Simulates the candidates that `record` does not hold yet on the validation seeds (in
/// parallel, as evaluatePopulation) and adds them to it. Returns the simulations run.
std::uint64_t validate(const std::vector<Individual>& evaluated, std::span<const std::size_t> candidates,
                       ValidationRecord& record, const FitnessFunction& fitness,
                       std::span<const std::uint64_t> seeds, int threads, const xml::BehaviourLibrary& library,
                       SimulationFarm* farm = nullptr);

}  // namespace swarmbt::gp
