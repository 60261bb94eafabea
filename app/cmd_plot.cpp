// `swarmbt plot RUNDIR... -o fitness.svg`: best and mean normalised fitness (or task objective)
// per generation of one or more evolution runs, and best.xml's validation figures (thesis
// Figure 10.1; viz/fitness_plot.h).
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/command.h"
#include "app/number_options.h"
#include "app/common.h"
#include "bt/file_io.h"
#include "viz/fitness_plot.h"
#include "xml/xml_errors.h"

#include <tinyxml2.h>

namespace swarmbt::app {
namespace {

struct PlotCommandOptions {
  std::vector<std::string> runs;
  std::string output;
  std::optional<double> y_min, y_max;
  std::optional<std::string> title;
  bool png = false;
};

/// The objective of the run a generations.csv belongs to, as the config.xml beside it names it:
/// "thesis" when it names none or there is no config.xml (a table on its own); nullopt after
/// adding why to `out` when the config.xml cannot be read.
std::optional<std::string> runObjective(const std::string& table, bt::Diagnostics& out) {
  const std::filesystem::path config = std::filesystem::path(table).parent_path() / "config.xml";
  std::error_code ec;
  if (!std::filesystem::exists(config, ec)) return "thesis";
  std::string why;
  const auto text = bt::readTextFile(config.string(), &why);
  if (!text) {
    out.push_back({config.string(), 0, "", why});
    return std::nullopt;
  }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text->data(), text->size()) != tinyxml2::XML_SUCCESS) {
    out.push_back({config.string(), doc.ErrorLineNum(), "", xml::describeXmlError(doc)});
    return std::nullopt;
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  const tinyxml2::XMLElement* objective = root ? root->FirstChildElement("objective") : nullptr;
  const char* name = objective ? objective->Attribute("name") : nullptr;
  return name ? name : "thesis";
}

std::function<int()> setupPlot(CLI::App& app) {
  auto opt = std::make_shared<PlotCommandOptions>();
  app.add_option("RUNDIR", opt->runs, "evolution run directories (each with generations.csv), or the CSV files")
      ->required();
  app.add_option("-o,--output", opt->output, "the SVG file to write")->required();
  app.add_option("--ymin", opt->y_min, "lower end of the fitness axis (default: rounded below the data)")
      ->check(realNumberIn(-viz::kPlotValueLimit, viz::kPlotValueLimit, "-1e9..1e9"));
  app.add_option("--ymax", opt->y_max, "upper end of the fitness axis (default: rounded above the data)")
      ->check(realNumberIn(-viz::kPlotValueLimit, viz::kPlotValueLimit, "-1e9..1e9"));
  app.add_option("--title", opt->title,
                 "title above the plot (default: \"Normalised fitness per generation\", or \"Task objective per "
                 "generation\" when every run evolved with the task objective)");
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
    int task_runs = 0;  // with <objective name="task"/>: the columns hold T, not normalised F
    for (const std::string& table : tables)
      if (const auto objective = runObjective(table, diagnostics)) task_runs += *objective == "task";
    if (!diagnostics.empty()) {
      std::cerr << bt::formatAll(diagnostics);
      return 1;
    }
    viz::PlotOptions options;
    options.y_min = opt->y_min;
    options.y_max = opt->y_max;
    const bool all_task = task_runs == static_cast<int>(tables.size());
    if (all_task) {
      options.title = "Task objective per generation";
      options.y_label = "task objective";
    } else if (task_runs > 0) {
      options.title = "Fitness per generation";
      options.y_label = "normalised fitness or task objective";
    }
    if (opt->title) options.title = *opt->title;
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
    registerCommand({"plot", "Plot best and mean fitness per generation of evolution runs", setupPlot});

}  // namespace
}  // namespace swarmbt::app
