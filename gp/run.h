#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gp/config.h"
#include "gp/evaluation.h"
#include "gp/final_validation.h"
#include "gp/fitness_memory.h"
#include "gp/primitive_set.h"
#include "gp/validation.h"

namespace swarmbt::gp {

/// One row of generations.csv.
struct GenerationSummary {
  int generation = 0;
  double best_fitness = 0;     ///< the highest mean F of the generation
  double best_normalised = 0;  ///< that individual's normalised F
  double mean_fitness = 0;
  double mean_normalised = 0;
  int best_size = 0;           ///< that individual's node count
  double mean_size = 0;
  double parsimony_c = 0;      ///< c of this generation (guides the breeding of the next one)
  std::uint64_t evaluations = 0;  ///< fitness calls of the run so far (simulations)
  double seconds = 0;          ///< wall time of the run so far, over all sessions
  double best_delivered = 0;   ///< mean loads delivered per run of the generation's best
  bool validation = false;     ///< whether the run validates (the fields below are set)
  double validation_fitness = 0;     ///< the best so far (best.xml) on the validation seeds
  double validation_normalised = 0;
  double validation_delivered = 0;
  std::uint64_t validation_evaluations = 0;  ///< validation simulations of the run so far (final ones included)
  /// The spread of the population: standard deviation (over the N individuals, dividing by N),
  /// least and greatest of the individuals' mean fitness and mean normalised fitness.
  double fitness_sd = 0, fitness_min = 0, fitness_max = 0;
  double normalised_sd = 0, normalised_min = 0, normalised_max = 0;
  // Not in generations.csv: for the progress line.
  bool seeded = false;               ///< a seeded run that validates: the seed's figures below are set
  Validated seed_validation;         ///< the seed tree on the validation seeds
  bool finalised = false;            ///< the run is complete and best.xml is the final choice
  int finalists = 0;                 ///< how many leaders the final validation compared
  Validated final_runs;              ///< best.xml on the final seeds
  std::optional<Validated> seed_final;  ///< the seed tree on the final seeds (a seeded run)
};

/// The header line of generations.csv (without the newline).
inline constexpr const char* kGenerationsCsvHeader =
    "generation,best_fitness,best_normalised,mean_fitness,mean_normalised,best_size,mean_size,parsimony_c,"
    "evaluations,seconds,best_delivered,validation_fitness,validation_normalised,validation_delivered,"
    "validation_evaluations,fitness_sd,fitness_min,fitness_max,normalised_sd,normalised_min,normalised_max";
/// One data line of generations.csv (without the newline); without validation the three
/// validation figures are empty.
std::string csvRow(const GenerationSummary& summary);

/// What the output folder's state.xml holds: everything needed to continue after the last
/// completed generation, and nothing that depends on the number of threads.
struct RunState {
  int generation = -1;             ///< last completed generation; -1 before generation 0
  std::uint64_t seed = 0;          ///< the master seed it belongs to
  std::uint64_t evaluations = 0;
  double seconds = 0;
  std::vector<Individual> population;  ///< generation `generation`, evaluated
  std::optional<Individual> best;      ///< the best so far: highest validation fitness, or, without
                                       ///< validation, highest mean fitness of its generation
  int best_generation = -1;
  int best_index = -1;
  std::vector<std::string> csv_rows;   ///< generations.csv lines 0..generation
  std::uint64_t validation_evaluations = 0;
  ValidationRecord validated;          ///< every genome validated so far
  Validated best_validation;           ///< best's validation figures (with validation)
  FitnessMemory lifetimes;             ///< with lifetime fitness: the last generation's genomes
  // With final validation (gp/final_validation.h):
  std::vector<Leader> leaders;         ///< the finalists so far
  ValidationRecord final_validated;    ///< every leader simulated on the final seeds so far
  int final_choice = -1;               ///< when the run is complete: best.xml is leaders[final_choice]
};

/// Reads DIR/state.xml; nullopt when there is none; an error message when it is unreadable.
std::optional<RunState> readRunState(const std::string& dir, const xml::BehaviourLibrary& library,
                                     std::string* error);

/// Whether DIR already holds a run (a config.xml or a state.xml).
bool runExists(const std::string& dir);

/// File names inside the output folder.
std::string populationFileName(int generation);  ///< "population/gen-0012.xml"

struct RunSettings {
  GpConfig config;                       ///< written to DIR/config.xml as it is
  const PrimitiveSet* primitives = nullptr;
  FitnessFunction fitness;
  std::string out_dir;
  bool resume = false;                   ///< continue DIR's run from its state.xml
  /// Called after every generation, once its files are written; false stops the run there
  /// (it can be resumed later).
  std::function<bool(const GenerationSummary&)> on_generation;
  /// Where the simulations run (an MPI farm); null: config.threads threads of this process.
  SimulationFarm* farm = nullptr;
};

struct RunOutcome {
  bool ok = false;
  std::string error;             ///< why not, one line
  int first_generation = 0;      ///< the first generation this session computed
  int last_generation = -1;      ///< the last completed generation
  bool budget_reached = false;   ///< stopped before a generation that could exceed the budget
};

/// Runs (or continues) an evolution into the output folder, generation by generation (thesis
/// §9): create or breed, evaluate on the generation's seeds, then write
/// population/gen-NNNN.xml, best.xml (when the best improved), generations.csv and last
/// state.xml, each atomically. state.xml is the commit point: a run killed at any moment
/// resumes from the last state.xml, redoing at most one generation, and gives exactly the
/// files of an uninterrupted run (the seconds column aside). Without `resume`, a folder that
/// already holds a run is an error. With a budget, the run ends before the first generation
/// whose simulations (N · n_evals, plus top · seeds validation runs) could take the run's total
/// past it. With final validation, the last generation of a complete run (its `generations`, or
/// the last within the budget, which then keeps room for the final simulations) also simulates
/// the leaders on the final seeds, and best.xml becomes the final choice.
RunOutcome runEvolution(const RunSettings& settings);

}  // namespace swarmbt::gp
