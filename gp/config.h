#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bt/diagnostic.h"
#include "gp/genome.h"
#include "gp/primitive_set.h"
#include "xml/behaviour_library.h"

namespace swarmbt::gp {

/// Everything that defines an evolution run (SPEC §12, thesis Table 9.1 and §10). The
/// defaults are the thesis' §10 setup; examples/gp/thesis.xml spells them out. The file
/// format is described in docs/evolution.md.
struct GpConfig {
  // <run>
  int generations = 200;      ///< populations evaluated: generations 0 .. generations−1
  int population = 20;        ///< N
  int evals = 4;              ///< n_evals: simulations per individual and generation
  int threads = 0;            ///< worker threads; 0: one per hardware thread (never changes results)
  std::uint64_t seed = 1;     ///< master seed of the run
  std::uint64_t budget = 0;   ///< simulations (training + validation) at most; 0: no limit

  // <breeding>
  int elite = 3;                     ///< n_elite
  double crossover_fraction = 0.7;   ///< f_crossover: round(f·N) offspring of crossover
  double p_inner = 0.9;              ///< a crossover point is an inner node
  double p_param = 0.05;             ///< parameter mutation of a crossover offspring
  double p_point = 0.05;             ///< point mutation of a crossover offspring
  double p_subtree = 0.1;            ///< subtree mutation of a crossover offspring

  double p_insert = 0.0;             ///< insertion mutation (structure_mutation.h) of a crossover offspring
  double p_delete = 0.0;             ///< deletion mutation of a crossover offspring
  std::string insert = "subtree";    ///< what insertion adds: "subtree" or "rule" (InsertShape)
  bool distinct = false;             ///< no two offspring of a generation alike (re-mutated until new)
  bool simplify = false;             ///< offspring simplified (simplification.h) before the size limit

  // <evaluation lifetime="true">: an individual's fitness is the mean over all the simulations
  // of its genome since it appeared (gp/fitness_memory.h), not just this generation's
  bool lifetime_fitness = false;

  // <objective>: what the simulator scores (the app maps the name to a fitness function)
  std::string objective = "thesis";  ///< "thesis" (SPEC §10 F) or "task" (sim/task_objective.h)

  // <bloat>
  std::string parsimony = "covariant";  ///< "covariant" (eq 5.1/5.2) or "none" (c = 0)
  int max_size = 0;                     ///< no offspring has more nodes (0: no limit)

  // <validation>: best.xml chosen on seeds the GP never selects on (off when top = 0)
  int validation_top = 0;     ///< the top few of each generation (by fitness) are re-simulated
  int validation_seeds = 0;   ///< on this many fixed validation seeds

  // <final_validation>: when the run is complete, its leaders are simulated on fresh seeds and
  // best.xml is chosen among them (gp/final_validation.h); off when top = 0
  int final_top = 0;          ///< the leaders: the genomes with the highest validation fitness
  int final_seeds = 0;        ///< simulated on this many final seeds

  // <depth> (edges of the evolved subtree; the frame adds one)
  int init_depth_min = 1;     ///< d_min of ramped half-and-half (thesis §10: [1, 5])
  int init_depth_max = 5;     ///< d_max
  int max_depth = 10;         ///< no offspring is deeper
  int subtree_depth_max = 2;  ///< depth limit of a subtree grown by subtree mutation

  // <scenario>
  std::string scenario_file;            ///< empty: the built-in thesis scenario (SPEC §11)
  std::optional<double> t_sim_s;        ///< overrides the scenario's controller time
  std::optional<double> t_explore_s;    ///< overrides the scenario's exploration time

  // <primitives>
  PrimitiveSelection primitives;

  // <library file=.../>: behaviour library files loaded after the shipped one
  std::vector<std::string> libraries;

  // <seed_tree>: the first population is this tree and variants of it (else random)
  std::string seed_tree_file;           ///< as given (resolved against the config's folder)
  std::optional<Genome> seed_tree;      ///< the evolved part (a framed tree's frame removed)
};

/// The thesis' §10 setup: Table 9.1 with depths [1, 5], and the primitive set without
/// Recruitment, RecruiterCount and the entries vrecr, sr.
GpConfig thesisConfig();

/// The objective and parsimony names a configuration may give.
inline constexpr const char* kObjectives[] = {"thesis", "task"};
inline constexpr const char* kParsimonyMethods[] = {"covariant", "none"};
inline constexpr const char* kInsertShapes[] = {"subtree", "rule"};

/// Reads a configuration file's text. Paths in it (scenario, library, seed tree files) are
/// resolved against `base_dir` (the config file's folder). Unknown elements or attributes and
/// malformed values are errors; every problem goes to `out`, nullopt when there was any. An
/// embedded <seed_tree> is read as it stands (see prepareSeedTree); a seed_tree file is only
/// named, for the caller to read with readSeedTree once the library is known.
std::optional<GpConfig> readConfigText(std::string_view text, const std::string& file, const std::string& base_dir,
                                       bt::Diagnostics& out);
/// The same for a file on disk (paths relative to its folder).
std::optional<GpConfig> readConfigFile(const std::string& path, bt::Diagnostics& out);

/// Checks the numbers of a configuration against each other (population ≥ 1, elite and
/// crossover offspring within it, probabilities in [0, 1], depths ordered and within
/// max_depth, ...). Appends every problem to `out`; true if there was none.
bool checkConfig(const GpConfig& config, bt::Diagnostics& out, const std::string& file = {});

/// The configuration as the text of a configuration file, every parameter written out; the
/// seed tree, if any, embedded. readConfigText(writeConfigText(c)) gives c back exactly.
std::string writeConfigText(const GpConfig& config, const xml::BehaviourLibrary& library);

/// The evolved part of a seed tree: the tree itself, or, for a framed controller, what is
/// inside the frame (gp/frame.h unframed: ReactiveFallback(Avoidance, a, b) gives
/// ReactiveFallback(a, b)). SubTree references are inlined (from the element's own document),
/// comments dropped, and the result canonicalised.
Genome prepareSeedTree(const tinyxml2::XMLElement& body, const xml::BehaviourLibrary& library);

/// Reads a seed tree file (any tree file `check` accepts) and prepares its main tree.
std::optional<Genome> readSeedTree(const std::string& path, const xml::BehaviourLibrary& library,
                                   bt::Diagnostics& out);

/// The node names of a seed tree that the primitive set does not have (each once, in the
/// order they first appear): operators keep such nodes where they are but never make new ones.
std::vector<std::string> outsidePrimitives(const Genome& seed, const PrimitiveSet& set);

/// Checks a seed tree against the rules of the builder and the run's depth limit.
bool checkSeedTree(const Genome& seed, const GpConfig& config, const xml::BehaviourLibrary& library,
                   bt::Diagnostics& out, const std::string& file = {});

}  // namespace swarmbt::gp
