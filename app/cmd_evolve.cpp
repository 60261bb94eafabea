// swarmbt evolve --out DIR: genetic programming of behaviour-tree controllers (gp/), with the
// collective-transport simulator (sim/) as the fitness. One progress line per generation on
// stderr; results in DIR (docs/evolution.md). A run killed at any moment continues with --resume.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "app/command.h"
#include "app/number_options.h"
#include "app/common.h"
#include "app/mpi_farm.h"
#include "app/simulator_fitness.h"
#include "bt/file_io.h"
#include "gp/config.h"
#include "gp/primitive_set.h"
#include "gp/run.h"
#include "sim/evaluation.h"
#include "sim/scenario.h"
#include "xml/controller.h"

namespace swarmbt::app {
namespace {

namespace fs = std::filesystem;

struct EvolveOptions {
  std::string out;
  std::string config;
  std::string seed_tree;
  std::optional<int> generations, population, evals, threads;
  std::optional<std::uint64_t> seed;
  bool resume = false;
  std::vector<std::string> libraries;
  double mpi_timeout_s = 600;  ///< under MPI: a rank holding work this long without answering is an error
};

std::string fixed(double v, int decimals = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v == 0.0 ? 0.0 : v);
  return buf;
}

std::string duration(double seconds) {
  if (seconds < 90) return fixed(seconds, 0) + " s";
  if (seconds < 5400) return fixed(seconds / 60, 0) + " min";
  return fixed(seconds / 3600, 1) + " h";
}

int fail(const std::string& message) {
  std::cerr << "swarmbt evolve: " << message << "\n";
  return 1;
}

/// A configuration made ready to run: libraries loaded, the seed tree read, prepared and
/// checked, the primitive set made, the scenario read with the time overrides, and the paths
/// as they go into DIR/config.xml. nullopt after printing the problems.
struct Prepared {
  gp::GpConfig config;
  std::shared_ptr<const xml::BehaviourLibrary> library;
  std::optional<gp::PrimitiveSet> primitives;
  sim::Scenario scenario;
};

std::optional<Prepared> prepare(gp::GpConfig config, const std::string& configName, const std::string& seedName) {
  bt::Diagnostics problems;
  for (auto& l : config.libraries) l = fs::absolute(l).lexically_normal().string();
  if (!gp::checkConfig(config, problems, configName)) {
    printDiagnostics(problems);
    return std::nullopt;
  }
  Prepared p;
  auto loaded = loadLibrary(config.libraries);
  if (!loaded) return std::nullopt;
  p.library = std::make_shared<const xml::BehaviourLibrary>(std::move(*loaded));
  if (!config.seed_tree_file.empty()) {
    auto seed = gp::readSeedTree(config.seed_tree_file, *p.library, problems);
    printDiagnostics(problems);
    if (!seed) return std::nullopt;
    config.seed_tree = std::move(*seed);
    config.seed_tree_file.clear();
  } else if (config.seed_tree) {
    config.seed_tree = gp::prepareSeedTree(config.seed_tree->top(), *p.library);
  }
  if (config.seed_tree && !gp::checkSeedTree(*config.seed_tree, config, *p.library, problems, seedName)) {
    printDiagnostics(problems);
    return std::nullopt;
  }
  p.primitives = gp::PrimitiveSet::make(config.primitives, *p.library, problems, configName);
  if (!p.primitives) {
    printDiagnostics(problems);
    return std::nullopt;
  }
  p.scenario = sim::thesisScenario();
  if (!config.scenario_file.empty()) {
    auto s = sim::readScenarioFile(config.scenario_file, problems);
    printDiagnostics(problems);
    if (!s) return std::nullopt;
    p.scenario = std::move(*s);
  }
  if (config.t_sim_s) p.scenario.t_sim_s = *config.t_sim_s;
  if (config.t_explore_s) p.scenario.t_explore_s = *config.t_explore_s;
  if (!sim::checkScenario(p.scenario, problems, config.scenario_file)) {
    printDiagnostics(problems);
    return std::nullopt;
  }
  config.t_sim_s = p.scenario.t_sim_s;
  config.t_explore_s = p.scenario.t_explore_s;
  config.scenario_file = "scenario.xml";  // a copy in the run folder, relative to it
  p.config = std::move(config);
  return p;
}

/// The configuration the options ask for: --config (or the thesis setup) with the flags over it.
std::optional<gp::GpConfig> fromOptions(const EvolveOptions& o) {
  gp::GpConfig config = gp::thesisConfig();
  if (!o.config.empty()) {
    bt::Diagnostics problems;
    auto c = gp::readConfigFile(o.config, problems);
    printDiagnostics(problems);
    if (!c) return std::nullopt;
    config = std::move(*c);
  }
  if (o.generations) config.generations = *o.generations;
  if (o.population) config.population = *o.population;
  if (o.evals) config.evals = *o.evals;
  if (o.threads) config.threads = *o.threads;
  if (o.seed) config.seed = *o.seed;
  if (!o.seed_tree.empty()) {
    config.seed_tree_file = o.seed_tree;
    config.seed_tree.reset();
  }
  for (const auto& l : o.libraries) config.libraries.push_back(l);
  return config;
}

/// The first line where two texts differ, from each ("" past the end).
std::pair<std::string, std::string> firstDifference(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    const std::size_t ie = std::min(a.find('\n', i), a.size()), je = std::min(b.find('\n', j), b.size());
    std::string la = a.substr(i, ie - i), lb = b.substr(j, je - j);
    if (la != lb) {
      auto trim = [](std::string s) { return s.erase(0, std::min(s.find_first_not_of(' '), s.size())); };
      return {trim(la), trim(lb)};
    }
    i = ie + 1, j = je + 1;
  }
  return {};
}

int runEvolve(const EvolveOptions& o, [[maybe_unused]] MpiSession* mpi) {
  const fs::path dir(o.out);
  const fs::path savedConfig = dir / "config.xml";
  const std::string configName = o.config.empty() ? "the default configuration" : o.config;
  const std::string seedName = o.seed_tree.empty() ? configName : o.seed_tree;
  std::optional<Prepared> run;
  const bool continuing = o.resume && fs::exists(savedConfig);
  if (continuing) {
    bt::Diagnostics problems;
    auto saved = gp::readConfigFile(savedConfig.string(), problems);
    printDiagnostics(problems);
    if (!saved) return 1;
    if (o.generations) saved->generations = *o.generations;
    if (o.threads) saved->threads = *o.threads;
    run = prepare(std::move(*saved), savedConfig.string(), savedConfig.string());
    if (!run) return 1;
    // Options besides --generations and --threads must describe the same run: then the very
    // command that started it, with --resume added, continues it.
    if (!o.config.empty() || !o.seed_tree.empty() || !o.libraries.empty() || o.population || o.evals || o.seed) {
      auto asked = fromOptions(o);
      if (!asked) return 1;
      asked->generations = run->config.generations;
      asked->threads = run->config.threads;
      auto ready = prepare(std::move(*asked), configName, seedName);
      if (!ready) return 1;
      auto [given, has] = firstDifference(gp::writeConfigText(ready->config, *ready->library),
                                          gp::writeConfigText(run->config, *run->library));
      if (given.empty() && has.empty())
        std::tie(given, has) = firstDifference(sim::writeScenarioText(ready->scenario), sim::writeScenarioText(run->scenario));
      if (!given.empty() || !has.empty())
        return fail("the run in " + o.out + " was made with other options: they give " + given + " where " +
                    savedConfig.string() + " has " + has +
                    "; resume with the options that started it, or with --out and --resume alone");
    }
  } else {
    if (!o.resume && gp::runExists(o.out))
      return fail(o.out + " already holds a run; continue it with --resume or choose another --out");
    if (o.resume) std::cerr << "evolve: no run in " << o.out << " yet; starting one\n";
    auto asked = fromOptions(o);
    if (!asked) return 1;
    run = prepare(std::move(*asked), configName, seedName);
    if (!run) return 1;
  }
  const gp::GpConfig& config = run->config;
  const auto library = run->library;
  const sim::Scenario& scenario = run->scenario;

  // The scenario goes into the run folder too, so the folder alone describes the run.
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return fail("cannot create the run folder " + dir.string() + ": " + ec.message());
  std::string why;
  if (!bt::writeFileAtomic((dir / "scenario.xml").string(), sim::writeScenarioText(scenario), &why))
    return fail("cannot write " + (dir / "scenario.xml").string() + ": " + why);
  bt::Diagnostics problems;

  // The fitness: the simulator with every robot running the framed genome.
  const auto simulated = simulatorFitness(scenario, library, config.objective, problems);
  if (!simulated) {
    printDiagnostics(problems);
    return fail("the behaviour library has no usable Exploration behaviour");
  }
  const gp::FitnessFunction& fitness = *simulated;

  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const unsigned threads = config.threads > 0 ? static_cast<unsigned>(config.threads) : hardware;
#ifdef SWARMBT_WITH_MPI
  // Under MPI the other ranks get what they need to simulate, and simulations go to the farm.
  std::optional<MpiFarm> farm;
  if (mpi) {
    FarmSetup setup{sim::writeScenarioText(scenario), config.objective, config.libraries};
    broadcastSetup(setup, *mpi);
    farm.emplace(*mpi, fitness, static_cast<int>(threads), o.mpi_timeout_s);
    std::cerr << "evolve: MPI: " << mpi->size() << " ranks (rank 0 runs the GP and " << threads
              << " simulation thread" << (threads == 1 ? "" : "s") << ")\n";
  }
#endif
  std::cerr << "evolve: " << o.out << ": " << config.generations
            << (config.generations == 1 ? " generation of " : " generations of ") << config.population
            << ", " << config.evals << " simulations each (" << duration(scenario.t_explore_s) << " + "
            << duration(scenario.t_sim_s) << " simulated), seed " << config.seed << ", " << threads << " thread"
            << (threads == 1 ? "" : "s") << (config.seed_tree ? ", from a seed tree" : ", from random trees")
            << (continuing ? ", resuming" : "") << "; objective " << config.objective
            << (config.validation_top > 0 ? ", best.xml validated on " + std::to_string(config.validation_seeds) +
                                                " seeds"
                                          : std::string())
            << (config.final_top > 0 ? " and chosen at the end among " + std::to_string(config.final_top) +
                                           " leaders on " + std::to_string(config.final_seeds) + " fresh seeds"
                                     : std::string())
            << "\n";

  if (config.seed_tree) {
    const auto outside = gp::outsidePrimitives(*config.seed_tree, *run->primitives);
    std::string names;
    for (const auto& n : outside) names += (names.empty() ? "" : ", ") + n;
    if (!outside.empty())
      std::cerr << "evolve: warning: the seed tree uses " << names << ", which the primitive set does not have: "
                << "the operators keep them where they are but never make new ones\n";
  }

  const auto start = std::chrono::steady_clock::now();
  int done = 0;
  gp::RunSettings settings;
  settings.config = config;
  settings.primitives = &*run->primitives;
  settings.fitness = fitness;
  settings.out_dir = o.out;
  settings.resume = o.resume;
#ifdef SWARMBT_WITH_MPI
  if (farm) settings.farm = &*farm;
#endif
  settings.on_generation = [&](const gp::GenerationSummary& s) {
    ++done;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double perGeneration = elapsed / done;
    const int left = config.generations - 1 - s.generation;
    std::cerr << "evolve: generation " << s.generation << " (" << s.generation + 1 << "/" << config.generations
              << ")  best " << fixed(s.best_fitness)
              << " (" << fixed(s.best_normalised) << ")  mean " << fixed(s.mean_fitness) << " ("
              << fixed(s.mean_normalised) << ")  delivered " << fixed(s.best_delivered, 2)
              << (s.validation ? "  validated best " + fixed(s.validation_fitness) + ", delivered " +
                                     fixed(s.validation_delivered, 2)
                               : std::string())
              << (s.seeded ? " (seed " + fixed(s.seed_validation.fitness) + ", " + fixed(s.seed_validation.delivered, 2) + ")"
                           : std::string())
              << "  size " << s.best_size << "/" << fixed(s.mean_size, 1) << "  c "
              << fixed(s.parsimony_c, 4) << "  sims " << s.evaluations + s.validation_evaluations << "  "
              << fixed(perGeneration, 1) << " s/generation"
              << (left > 0 ? ", about " + duration(perGeneration * left) + " left" : "") << "\n";
    if (s.finalised)
      std::cerr << "evolve: final validation of " << s.finalists << " leaders on " << config.final_seeds
                << " fresh seeds: best.xml " << fixed(s.final_runs.fitness) << ", delivered "
                << fixed(s.final_runs.delivered, 2)
                << (s.seed_final ? " (seed " + fixed(s.seed_final->fitness) + ", " + fixed(s.seed_final->delivered, 2) + ")"
                                 : std::string())
                << "\n";
#ifdef SWARMBT_WITH_MPI
    if (farm)
      std::cerr << "evolve: MPI: " << mpi->size() << " ranks, " << fixed(farm->last().tasks / farm->last().seconds, 1)
                << " simulations/s in the last evaluation (" << farm->last().remote << " of " << farm->last().tasks
                << " on other ranks, " << fixed(farm->last().bytes / 1024.0, 1) << " KiB of messages)\n";
#endif
    return true;
  };
  const gp::RunOutcome outcome = gp::runEvolution(settings);
#ifdef SWARMBT_WITH_MPI
  if (farm) farm->stop();
#endif
  if (!outcome.ok) return fail(outcome.error);
  if (outcome.budget_reached) {
    std::cerr << "evolve: " << o.out << " is complete: another generation could take it past its budget of "
              << config.budget << " simulations (" << outcome.last_generation + 1 << " generations)\n";
  } else if (outcome.first_generation > outcome.last_generation) {
    std::cerr << "evolve: " << o.out << " is complete (" << outcome.last_generation + 1
              << " generations); give a larger --generations to continue it\n";
  }
  const std::string best = (dir / "best.xml").string();
  std::cerr << "evolve: done. The best controller so far is " << best << "; to look at it:\n"
            << "  swarmbt simulate " << best << " --runs 20   (its fitness on seeds 1..20)\n"
            << "  swarmbt simulate " << best << " --replay " << (dir / "best.html").string()
            << "   (a replay to open in a browser)\n"
            << "  swarmbt plot " << o.out << " -o " << (dir / "fitness.svg").string() << "   (fitness per generation)\n"
            << "  every genome: " << (dir / "population").string() << "/gen-NNNN.xml; the table: "
            << (dir / "generations.csv").string() << "\n";
  return 0;
}

const bool kRegistered = registerCommand(
    {"evolve", "Evolve controllers by genetic programming on XML subtrees, with the simulator as fitness",
     [](CLI::App& sub) -> std::function<int()> {
       auto o = std::make_shared<EvolveOptions>();
       sub.add_option("--out", o->out, "Output folder (config.xml, generations.csv, best.xml, population/)")
           ->required();
       sub.add_option("--config", o->config, "Configuration file (default: the thesis' §10 setup, "
                                             "examples/gp/thesis.xml)")
           ->check(CLI::ExistingFile);
       sub.add_option("--seed-tree", o->seed_tree,
                      "Start from this tree and variants of it (a bare tree or a framed controller)")
           ->check(CLI::ExistingFile);
       sub.add_option("--generations", o->generations, "Generations (overrides the configuration)")
           ->check(integerIn(1, 1000000));
       sub.add_option("--population", o->population, "Population size N")->check(integerIn(1, 1000000));
       sub.add_option("--evals", o->evals, "Simulations per individual and generation")->check(integerIn(1, 1000000));
       sub.add_option("--threads", o->threads, "Threads (0: one per hardware thread; results do not depend on it)")
           ->check(integerIn(0, 4096));
       sub.add_option("--seed", o->seed, "Master seed of the run")->check(unsignedInteger());
       sub.add_flag("--resume", o->resume,
                    "Continue the run in --out from its last completed generation (after a stop or a kill); "
                    "--generations may extend it");
       addLibraryOption(sub, o->libraries);
       sub.footer("Each generation is evaluated, then DIR/population/gen-NNNN.xml, DIR/best.xml (framed: "
                  "check, simulate and groot take it as it is), DIR/generations.csv and DIR/state.xml are "
                  "written atomically. See docs/evolution.md.");
       sub.add_option("--mpi-timeout", o->mpi_timeout_s,
                      "Under MPI: seconds a rank may hold simulations without answering before the run stops "
                      "with an error (default 600)")
           ->check(realNumber() & CLI::Range(1.0, 1e6));
       return [o] {
         if (!launchedByMpi()) return runEvolve(*o, nullptr);
         return runAsMpiRank(
             "evolve", [o](MpiSession* mpi) { return runEvolve(*o, mpi); },
             [o](MpiSession* mpi) { return serveEvolution(mpi, o->threads.value_or(0)); },
             "swarmbt evolve: the MPI job was stopped (a rank died, or the launcher was interrupted); every finished "
             "generation is saved in " + o->out + ": continue with --resume");
       };
     }});

}  // namespace
}  // namespace swarmbt::app
