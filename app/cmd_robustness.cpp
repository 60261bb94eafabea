// swarmbt robustness TREE... --axis NAME --values V1,V2,...: each tree's fitness and
// deliveries against one noise axis (docs/robustness.md). Every tree and value runs the same
// seeds S..S+K-1 (common random numbers), through the same evaluation as `simulate`, so the
// rows of value 0 equal `simulate --seed S --runs K` when the scenario has no other noise.
#include <unistd.h>

#include <iostream>
#include <memory>
#include <optional>

#include "app/command.h"
#include "app/common.h"
#include "app/number_options.h"
#include "app/robustness_table.h"
#include "app/robustness_values.h"
#include "bt/file_io.h"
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

int runRobustness(const RobustnessOptions& o) {
  const sim::NoiseAxis* axis = sim::findNoiseAxis(o.axis);
  if (!axis) return fail("unknown axis \"" + o.axis + "\" (expected " + sim::noiseAxisNames() + ")");
  if (o.values.has_value() == o.values_file.has_value())
    return fail(o.values ? "--values and --values-file exclude each other" : "give the values with --values or --values-file");
  const auto values = readValues(o);
  if (!values) return 1;

  sim::Scenario scenario = sim::thesisScenario();
  if (!o.scenario.empty()) {
    bt::Diagnostics problems;
    auto s = sim::readScenarioFile(o.scenario, problems);
    printDiagnostics(problems);
    if (!s) return 1;
    scenario = std::move(*s);
  }
  if (const auto problem = axisValuesProblem(scenario, *axis, *values)) return fail(*problem);

  auto loaded = loadLibrary(o.libraries);
  if (!loaded) return 1;
  const auto library = std::make_shared<const xml::BehaviourLibrary>(std::move(*loaded));
  std::vector<sim::ControllerFactory> controllers;
  for (const std::string& file : o.trees) {
    bt::Diagnostics problems;
    const auto controller = xml::Controller::readFile(file, problems, library);
    printDiagnostics(problems);
    if (!controller) return 1;
    controllers.push_back(controller->factory());
  }
  bt::Diagnostics problems;
  const auto exploration = xml::Controller::exploration(problems, library);
  if (!exploration) {
    printDiagnostics(problems);
    return fail("the behaviour library has no usable Exploration behaviour");
  }
  const sim::ControllerFactory explore = exploration->factory();

  RobustnessTable table;
  table.scenario = scenario.name;
  table.axis = axis;
  table.runs = o.runs;
  table.seed = o.seed.value_or(scenario.seed);
  table.loads = scenario.loads.size();
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < o.runs; ++k) seeds.push_back(table.seed + static_cast<std::uint64_t>(k));

  const std::size_t total = o.trees.size() * values->size() * seeds.size();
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
  try {
    for (std::size_t t = 0; t < o.trees.size(); ++t) {
      RobustnessTree tree{o.trees[t], {}};
      for (const AxisValue& v : *values) {
        sim::Scenario noisy = scenario;
        sim::setNoiseLevel(noisy, *axis, v.value);
        const auto runs = sim::evaluateMany(noisy, explore, controllers[t], seeds, o.threads, progress);
        tree.points.push_back(robustnessPoint(v.value, runs, table.loads));
        before += seeds.size();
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
  }
  std::cout << (o.json ? bt::jsonText(robustnessJson(table)) + "\n" : robustnessText(table));
  return std::cout.flush() ? 0 : 1;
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
       sub.add_option("--svg", o->svg, "Also write a plot of deliveries and normalised fitness against the axis");
       addLibraryOption(sub, o->libraries);
       sub.footer("Every tree and value runs the same seeds; the other settings of the scenario (also its "
                  "other noise) stay. Results do not depend on --threads.");
       return [o] { return runRobustness(*o); };
     }});

}  // namespace
}  // namespace swarmbt::app
