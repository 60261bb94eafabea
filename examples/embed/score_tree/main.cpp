// score_tree: drive swarmbt's simulator from your own program. Reads a controller, runs the
// swarm with it on K seeds of a scenario (the thesis' by default) and prints the fitness of
// each run and the mean, as `swarmbt simulate` does. With --evolve DIR --config FILE it then
// evolves the tree further with that GP configuration (examples/gp/deliver.xml: the task
// objective, validation and final validation, the way that improves a seed tree), writing DIR
// as `swarmbt evolve` does, and scores the controller it chose on the same seeds.
//
//   score_tree TREE [--runs K] [--scenario FILE] [--evolve DIR --config FILE [--generations G]]
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "gp/config.h"
#include "gp/primitive_set.h"
#include "gp/run.h"
#include "sim/evaluation.h"
#include "sim/scenario.h"
#include "xml/builder.h"
#include "xml/controller.h"

namespace {

int fail(const swarmbt::bt::Diagnostics& problems, const std::string& message = {}) {
  for (const auto& d : problems) std::fprintf(stderr, "%s\n", d.format().c_str());
  if (!message.empty()) std::fprintf(stderr, "score_tree: %s\n", message.c_str());
  return 1;
}

/// The mean fitness of `controller` over seeds first..first+runs-1, each run printed.
swarmbt::sim::MeanEvaluation score(const swarmbt::xml::Controller& controller, const swarmbt::xml::Controller& explore,
                                   const swarmbt::sim::Scenario& scenario, int runs) {
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < runs; ++k) seeds.push_back(scenario.seed + static_cast<std::uint64_t>(k));
  // evaluateMany runs the seeds on two threads; the results do not depend on the threads.
  const auto results = swarmbt::sim::evaluateMany(scenario, explore.factory(), controller.factory(), seeds, 2);
  for (const auto& e : results)
    std::printf("  seed %llu: F %.3f  normalised %.3f  task %.3f  lifted %d  delivered %d\n",
                static_cast<unsigned long long>(e.seed), e.fitness, e.normalised, e.task, e.lifted, e.delivered);
  return swarmbt::sim::mean(results);
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage = "usage: score_tree TREE [--runs K] [--scenario FILE] [--evolve DIR --config FILE [--generations G]]\n";
  std::string treeFile, scenarioFile, evolveDir, configFile;
  int runs = 4, generations = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) runs = std::atoi(argv[++i]);
    else if (a == "--scenario" && i + 1 < argc) scenarioFile = argv[++i];
    else if (a == "--evolve" && i + 1 < argc) evolveDir = argv[++i];
    else if (a == "--config" && i + 1 < argc) configFile = argv[++i];
    else if (a == "--generations" && i + 1 < argc) generations = std::atoi(argv[++i]);
    else if (treeFile.empty() && a.rfind("--", 0) != 0) treeFile = a;
    else {
      std::fprintf(stderr, "%s", usage);
      return 2;
    }
  }
  if (treeFile.empty() || runs < 1 || generations < 1 || evolveDir.empty() != configFile.empty()) {
    std::fprintf(stderr, "%s", usage);
    return 2;
  }

  swarmbt::bt::Diagnostics problems;
  const auto library = swarmbt::xml::loadLibrary({}, problems);  // the shipped behaviours
  if (!library) return fail(problems);
  const auto controller = swarmbt::xml::Controller::readFile(treeFile, problems, library);
  if (!controller) return fail(problems);
  const auto explore = swarmbt::xml::Controller::exploration(problems, library);
  if (!explore) return fail(problems, "the behaviour library has no Exploration behaviour");

  swarmbt::sim::Scenario scenario = swarmbt::sim::thesisScenario();
  if (!scenarioFile.empty()) {
    auto s = swarmbt::sim::readScenarioFile(scenarioFile, problems);
    if (!s) return fail(problems);
    scenario = std::move(*s);
  }

  std::printf("%s on scenario %s, %d run%s:\n", treeFile.c_str(), scenario.name.c_str(), runs, runs == 1 ? "" : "s");
  const auto m = score(*controller, *explore, scenario, runs);
  std::printf("mean: F %.3f  normalised %.3f  task %.3f  lifted %.2f  delivered %.2f\n", m.fitness, m.normalised, m.task,
              m.lifted, m.delivered);
  if (evolveDir.empty()) return 0;

  // Evolution from code, seeded with the tree: the configuration file (with its validation and
  // final validation, best.xml is the seed unless a variant is better on seeds no selection
  // saw), a few generations.
  auto config = swarmbt::gp::readConfigFile(configFile, problems);
  if (!config) return fail(problems);
  config->generations = generations;
  config->threads = 2;
  // DIR/config.xml records the GP parameters; the scenario is the one this program simulates.
  config->scenario_file.clear();
  config->t_sim_s = scenario.t_sim_s;
  config->t_explore_s = scenario.t_explore_s;
  config->seed_tree = swarmbt::gp::prepareSeedTree(*controller->document().mainBody(), *library);
  if (!swarmbt::gp::checkConfig(*config, problems) ||
      !swarmbt::gp::checkSeedTree(*config->seed_tree, *config, *library, problems, treeFile))
    return fail(problems);
  const auto primitives = swarmbt::gp::PrimitiveSet::make(config->primitives, *library, problems);
  if (!primitives) return fail(problems);

  swarmbt::gp::RunSettings settings;
  settings.config = *config;
  settings.primitives = &*primitives;
  settings.out_dir = evolveDir;
  settings.resume = true;  // continue DIR's run if there is one
  const auto shared = std::make_shared<const swarmbt::sim::Scenario>(scenario);
  const swarmbt::xml::TreeFactory exploreFactory = explore->factory();
  // The fitness of a framed genome: the simulator, every robot running it, scored with the
  // configuration's objective. Called on several threads at once; it only reads what it captured.
  const bool task = config->objective == "task";
  settings.fitness = [shared, exploreFactory, library, task](const tinyxml2::XMLElement& genome, std::uint64_t seed) {
    const auto e = swarmbt::sim::evaluate(*shared, exploreFactory, swarmbt::xml::elementFactory(genome, library), seed);
    const double delivered = static_cast<double>(e.delivered);
    return task ? swarmbt::gp::FitnessResult{e.task, e.task, delivered}
                : swarmbt::gp::FitnessResult{e.fitness, e.normalised, delivered};
  };
  settings.on_generation = [](const swarmbt::gp::GenerationSummary& s) {
    std::printf("generation %d: best %.3f  mean %.3f  best size %d", s.generation, s.best_fitness, s.mean_fitness,
                s.best_size);
    if (s.validation) std::printf("  validated best %.3f (seed %.3f)", s.validation_fitness, s.seed_validation.fitness);
    if (s.finalised) std::printf("  final choice %.3f on fresh seeds", s.final_runs.fitness);
    std::printf("\n");
    return true;
  };
  const auto outcome = swarmbt::gp::runEvolution(settings);
  if (!outcome.ok) return fail(problems, outcome.error);

  const auto best = swarmbt::xml::Controller::readFile(evolveDir + "/best.xml", problems, library);
  if (!best) return fail(problems);
  std::printf("%s/best.xml, %d run%s:\n", evolveDir.c_str(), runs, runs == 1 ? "" : "s");
  const auto b = score(*best, *explore, scenario, runs);
  std::printf("mean: F %.3f  normalised %.3f  task %.3f  lifted %.2f  delivered %.2f\n", b.fitness, b.normalised, b.task,
              b.lifted, b.delivered);
  return 0;
}
