// swarmbt robustness TREE... --axis NAME --values V1,V2,...: each tree's fitness and
// deliveries against one noise axis (docs/robustness.md). Every tree and value runs the same
// seeds S..S+K-1 (common random numbers), through the same evaluation as `simulate`, so the
// rows of value 0 equal `simulate --seed S --runs K` when the scenario has no other noise.
// Under mpirun the runs spread over the ranks (docs/cluster.md), with the same results.
#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include "app/command.h"
#include "app/common.h"
#include "app/evaluation_bytes.h"
#include "app/mpi_farm.h"
#include "app/number_options.h"
#include "app/robustness_table.h"
#include "app/robustness_values.h"
#include "bt/file_io.h"
#include "bt/limits.h"
#include "sim/evaluation.h"
#include "sim/scenario.h"
#include "xml/controller.h"

namespace swarmbt::app {
namespace {

struct RobustnessOptions {
  std::vector<std::string> trees;
  std::string axis;
  std::optional<std::string> values;
  std::optional<std::string> values_file;
  std::string scenario;
  int runs = 20;
  std::optional<std::uint64_t> seed;
  unsigned threads = 0;
  bool json = false;
  std::string svg;
  bool png = false;
  std::vector<std::string> libraries;
};

int fail(const std::string& message) {
  std::cerr << "swarmbt robustness: " << message << "\n";
  return 1;
}

// The values of --values or --values-file; nullopt after printing why not.
std::optional<std::vector<AxisValue>> readValues(const RobustnessOptions& o) {
  std::string error;
  std::optional<std::vector<AxisValue>> values;
  if (o.values) {
    values = parseValueList(*o.values, error);
  } else {
    const auto text = bt::readTextFile(*o.values_file, &error);
    if (!text) {
      fail("cannot read " + *o.values_file + ": " + error);
      return std::nullopt;
    }
    values = parseValuesFile(*text, *o.values_file, error);
  }
  if (!values) fail(error);
  return values;
}

// What every rank needs for the runs: the axis and its values, the scenario, the trees and the
// seeds. nullopt after printing why not.
struct Setup {
  const sim::NoiseAxis* axis = nullptr;
  std::vector<AxisValue> values;
  sim::Scenario scenario;
  std::vector<sim::ControllerFactory> controllers;
  sim::ControllerFactory explore;
  std::vector<std::uint64_t> seeds;

  std::size_t runs() const { return controllers.size() * values.size() * seeds.size(); }
  /// Run k of them all: tree k / (values × seeds), then value, then seed.
  sim::Evaluation run(std::size_t k) const {
    const std::size_t seed = k % seeds.size(), value = (k / seeds.size()) % values.size();
    const std::size_t tree = k / (seeds.size() * values.size());
    sim::Scenario noisy = scenario;
    sim::setNoiseLevel(noisy, *axis, values[value].value);
    return sim::evaluate(noisy, explore, controllers[tree], seeds[seed]);
  }
};

std::optional<Setup> prepare(const RobustnessOptions& o) {
  Setup setup;
  setup.axis = sim::findNoiseAxis(o.axis);
  if (!setup.axis) {
    fail("unknown axis \"" + bt::quoted(o.axis) + "\" (expected " + sim::noiseAxisNames() + ")");
    return std::nullopt;
  }
  if (o.values.has_value() == o.values_file.has_value()) {
    fail(o.values ? "--values and --values-file exclude each other" : "give the values with --values or --values-file");
    return std::nullopt;
  }
  auto values = readValues(o);
  if (!values) return std::nullopt;
  setup.values = std::move(*values);

  setup.scenario = sim::thesisScenario();
  if (!o.scenario.empty()) {
    bt::Diagnostics problems;
    auto s = sim::readScenarioFile(o.scenario, problems);
    printDiagnostics(problems);
    if (!s) return std::nullopt;
    setup.scenario = std::move(*s);
  }
  if (const auto problem = axisValuesProblem(setup.scenario, *setup.axis, setup.values)) {
    fail(*problem);
    return std::nullopt;
  }

  auto loaded = loadLibrary(o.libraries);
  if (!loaded) return std::nullopt;
  const auto library = std::make_shared<const xml::BehaviourLibrary>(std::move(*loaded));
  for (const std::string& file : o.trees) {
    bt::Diagnostics problems;
    const auto controller = xml::Controller::readFile(file, problems, library);
    printDiagnostics(problems);
    if (!controller) return std::nullopt;
    setup.controllers.push_back(controller->factory());
  }
  bt::Diagnostics problems;
  const auto exploration = xml::Controller::exploration(problems, library);
  if (!exploration) {
    printDiagnostics(problems);
    fail("the behaviour library has no usable Exploration behaviour");
    return std::nullopt;
  }
  setup.explore = exploration->factory();
  auto seeds = consecutiveSeeds(o.seed.value_or(setup.scenario.seed), o.runs, "robustness");
  if (!seeds) return std::nullopt;
  setup.seeds = std::move(*seeds);
  return setup;
}

// Every run, in Setup::run's order: on this process's threads, tree by tree and value by value
// (with progress), or under MPI as one job over the ranks.
std::vector<sim::Evaluation> runAll(const Setup& s, unsigned threads, [[maybe_unused]] MpiSession* mpi) {
#ifdef SWARMBT_WITH_MPI
  if (mpi) {
    MpiJobs jobs(*mpi, static_cast<int>(threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency())), 600);
    const auto runs = unpackEvaluations(jobs.run({}, s.runs(), [&](std::size_t k) { return packEvaluation(s.run(k)); }));
    jobs.stop();
    std::cerr << "robustness: MPI: " << mpi->size() << " ranks, " << jobs.last().remote << " of " << s.runs()
              << " runs on other ranks\n";
    return runs;
  }
#endif
  const std::size_t total = s.runs();
  const bool tty = isatty(STDERR_FILENO) != 0;
  std::size_t before = 0;  // runs of the earlier trees and values
  auto progress = [&](std::size_t done_here, std::size_t) {
    const std::size_t done = before + done_here;
    if (total < 2) return;
    if (tty)
      std::cerr << "\rrobustness: " << done << "/" << total << " runs" << (done == total ? "\n" : "") << std::flush;
    else if (done == total || done % 10 == 0)
      std::cerr << "robustness: " << done << "/" << total << " runs\n";
  };
  std::vector<sim::Evaluation> runs;
  for (std::size_t t = 0; t < s.controllers.size(); ++t)
    for (const AxisValue& v : s.values) {
      sim::Scenario noisy = s.scenario;
      sim::setNoiseLevel(noisy, *s.axis, v.value);
      const auto some = sim::evaluateMany(noisy, s.explore, s.controllers[t], s.seeds, threads, progress);
      runs.insert(runs.end(), some.begin(), some.end());
      before += s.seeds.size();
    }
  return runs;
}

int runRobustness(const RobustnessOptions& o, MpiSession* mpi) {
  std::vector<std::string> inputs = o.trees;
  inputs.insert(inputs.end(), o.libraries.begin(), o.libraries.end());
  inputs.push_back(o.scenario);
  inputs.push_back(o.values_file.value_or(""));
  if (outputIsAnInput(o.svg, inputs, "robustness")) return 1;
  const auto setup = prepare(o);
  if (!setup) return 1;
  RobustnessTable table;
  table.scenario = setup->scenario.name;
  table.axis = setup->axis;
  table.runs = o.runs;
  table.seed = setup->seeds.front();
  table.loads = setup->scenario.loads.size();
  try {
    const std::vector<sim::Evaluation> runs = runAll(*setup, o.threads, mpi);
    const std::size_t k = setup->seeds.size();
    for (std::size_t t = 0; t < o.trees.size(); ++t) {
      RobustnessTree tree{o.trees[t], {}};
      for (std::size_t v = 0; v < setup->values.size(); ++v) {
        const auto first = runs.begin() + static_cast<std::ptrdiff_t>((t * setup->values.size() + v) * k);
        tree.points.push_back(robustnessPoint(setup->values[v].value, {first, first + static_cast<std::ptrdiff_t>(k)}, table.loads));
      }
      table.trees.push_back(std::move(tree));
    }
  } catch (const std::exception& e) {
    return fail(e.what());
  }

  if (!o.svg.empty()) {
    std::string why;
    if (!bt::writeFileAtomic(o.svg, viz::robustnessPlotSvg(robustnessPlot(table)), &why))
      return fail("cannot write " + o.svg + ": " + why);
    if (o.png && !writePngBeside(o.svg)) return 1;
  }
  std::cout << (o.json ? bt::jsonText(robustnessJson(table)) + "\n" : robustnessText(table));
  return flushStandardOutput() ? 0 : 1;
}

// A worker rank: the runs rank 0 hands out.
int serveRobustness(const RobustnessOptions& o, [[maybe_unused]] MpiSession* mpi) {
  const auto setup = prepare(o);
  if (!setup) return 1;
#ifdef SWARMBT_WITH_MPI
  const unsigned threads = o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  serveJobs(*mpi, static_cast<int>(threads), [&](const std::vector<char>&) -> TaskFunction {
    return [&setup](std::size_t k) { return packEvaluation(setup->run(k)); };
  });
#endif
  return 0;
}

const bool kRegistered = registerCommand(
    {"robustness", "Fitness and deliveries of trees against one noise axis (sensing, motors, messages, failures)",
     [](CLI::App& sub) -> std::function<int()> {
       auto o = std::make_shared<RobustnessOptions>();
       sub.add_option("TREE", o->trees, "Controller tree file(s) (every robot runs it)")->required();
       sub.add_option("--axis", o->axis, "The noise axis: " + sim::noiseAxisNames())->required();
       sub.add_option("--values", o->values, "The axis values, comma-separated and increasing: 0,0.1,0.2");
       sub.add_option("--values-file", o->values_file,
                      "A file of axis values, one per line (blank lines and # comments allowed)");
       sub.add_option("--scenario", o->scenario, "Scenario file (default: the thesis' evolution scenario)");
       sub.add_option("--runs", o->runs, "Runs per tree and value, with seeds S, S+1, ... (default 20)")
           ->check(integerIn(1, 1000000));
       sub.add_option("--seed", o->seed, "Seed of the first run (default: the scenario's seed)")
           ->check(unsignedInteger());
       sub.add_option("--threads", o->threads, "Threads (default 0: one per hardware thread)")
           ->check(integerIn(0, 1024));
       sub.add_flag("--json", o->json, "Print one JSON document instead of the table");
       auto* svg = sub.add_option("--svg", o->svg, "Also write a plot of deliveries and normalised fitness against the axis");
       sub.add_flag("--png", o->png, "With --svg: also write a PNG beside it (needs rsvg-convert, package librsvg2-bin)")
           ->needs(svg);
       addLibraryOption(sub, o->libraries);
       sub.footer("Every tree and value runs the same seeds; the other settings of the scenario (also its "
                  "other noise) stay. Results do not depend on --threads.");
       return [o] {
         if (!launchedByMpi()) return runRobustness(*o, nullptr);
         return runAsMpiRank(
             "robustness", [o](MpiSession* mpi) { return runRobustness(*o, mpi); },
             [o](MpiSession* mpi) { return serveRobustness(*o, mpi); },
             "swarmbt robustness: the MPI job was stopped (a rank died, or the launcher was interrupted)");
       };
     }});

}  // namespace
}  // namespace swarmbt::app
