// `swarmbt plot RUNDIR... -o fitness.svg`: best and mean normalised fitness per generation of
// one or more evolution runs (thesis Figure 10.1; viz/fitness_plot.h).
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/command.h"
#include "app/number_options.h"
#include "app/common.h"
#include "bt/file_io.h"
#include "viz/fitness_plot.h"

namespace swarmbt::app {
namespace {

struct PlotCommandOptions {
  std::vector<std::string> runs;
  std::string output;
  std::optional<double> y_min, y_max;
  std::string title = "Normalised fitness per generation";
  bool png = false;
};

std::function<int()> setupPlot(CLI::App& app) {
  auto opt = std::make_shared<PlotCommandOptions>();
  app.add_option("RUNDIR", opt->runs, "evolution run directories (each with generations.csv), or the CSV files")
      ->required();
  app.add_option("-o,--output", opt->output, "the SVG file to write")->required();
  app.add_option("--ymin", opt->y_min, "lower end of the fitness axis (default: rounded below the data)")
      ->check(realNumberIn(-viz::kPlotValueLimit, viz::kPlotValueLimit, "-1e9..1e9"));
  app.add_option("--ymax", opt->y_max, "upper end of the fitness axis (default: rounded above the data)")
      ->check(realNumberIn(-viz::kPlotValueLimit, viz::kPlotValueLimit, "-1e9..1e9"));
  app.add_option("--title", opt->title, "title above the plot");
  app.add_flag("--png", opt->png, "also write a PNG beside it (needs rsvg-convert, package librsvg2-bin)");
  return [opt] {
    std::vector<std::string> tables;  // the runs' generations.csv files
    for (const std::string& run : opt->runs)
      tables.push_back(run.ends_with(".csv") ? run : (std::filesystem::path(run) / "generations.csv").string());
    if (outputIsAnInput(opt->output, tables, "plot")) return 1;
    if (opt->y_min && opt->y_max && !(*opt->y_min < *opt->y_max)) {
      std::cerr << "--ymin must be below --ymax\n";
      return 1;
    }
    bt::Diagnostics diagnostics;
    std::vector<viz::FitnessRun> runs;
    for (const std::string& dir : opt->runs)
      if (auto run = viz::readFitnessRun(dir, diagnostics)) runs.push_back(std::move(*run));
    if (!diagnostics.empty()) {
      std::cerr << bt::formatAll(diagnostics);
      return 1;
    }
    viz::PlotOptions options;
    options.y_min = opt->y_min;
    options.y_max = opt->y_max;
    options.title = opt->title;
    std::string error;
    if (!bt::writeFileAtomic(opt->output, viz::fitnessPlotSvg(runs, options), &error)) {
      std::cerr << opt->output << ": cannot write: " << error << "\n";
      return 1;
    }
    std::cerr << "wrote " << opt->output << " (" << runs.size() << (runs.size() == 1 ? " run" : " runs") << ")\n";
    return (opt->png && !writePngBeside(opt->output)) ? 1 : 0;
  };
}

const bool kRegistered =
    registerCommand({"plot", "Plot best and mean normalised fitness per generation of evolution runs", setupPlot});

}  // namespace
}  // namespace swarmbt::app
