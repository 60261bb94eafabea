#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bt/diagnostic.h"

namespace swarmbt::viz {

/// The per-generation fitness of one evolution run, from its generations.csv.
struct FitnessRun {
  std::string name;  ///< the run directory's name; names the run in the legend
  std::vector<int> generation;
  std::vector<double> best_normalised;
  std::vector<double> mean_normalised;
  /// best.xml's normalised fitness on the validation seeds, per generation; NaN where the
  /// column is empty, and empty when the table has no such column.
  std::vector<double> validation_normalised;
};

/// Parses generations.csv text: a header naming the columns (generation, best_normalised and
/// mean_normalised are needed, in any order, other columns are ignored) and one row per
/// generation, generations strictly increasing. A validation_normalised column is read when
/// there is one (an empty field: no figure for that generation). Problems give diagnostics with `file` and the
/// line; then nullopt.
std::optional<FitnessRun> parseGenerationsCsv(std::string_view text, const std::string& file, std::string name,
                                              bt::Diagnostics& diagnostics);

/// Reads RUNDIR/generations.csv (or the .csv file itself when `run` names one); the run is
/// named after its directory.
std::optional<FitnessRun> readFitnessRun(const std::string& run, bt::Diagnostics& diagnostics);

/// The name a run directory gets in the legend: its last path component ("runs/run1/" ->
/// "run1"; "." -> the current directory's name).
std::string runName(const std::string& run_dir);

/// Largest magnitude of a plotted fitness and of --ymin/--ymax: the axis arithmetic (spans,
/// steps, pixel positions) stays finite for any values within it.
inline constexpr double kPlotValueLimit = 1e9;

struct PlotOptions {
  std::optional<double> y_min, y_max;  ///< fixed y range; by default a rounded range around the data
  std::string title = "Normalised fitness per generation";
  std::string y_label = "normalised fitness";
};

/// The plotted ranges and the plot area in SVG pixels.
struct PlotFrame {
  double x_min = 0, x_max = 1, x_step = 1;  ///< generations, with the tick spacing
  double y_min = 0, y_max = 1, y_step = 0.1;
  double left_px = 70, top_px = 44, width_px = 560, height_px = 320;
  double width_total_px = 0, height_total_px = 0;

  double xPx(double generation) const { return left_px + (generation - x_min) / (x_max - x_min) * width_px; }
  double yPx(double value) const { return top_px + (y_max - value) / (y_max - y_min) * height_px; }
};

/// Axis ranges with round ticks (1, 2 or 5 times a power of ten, about six intervals) that
/// hold every plotted value, or the fixed range of `options`.
PlotFrame plotFrame(const std::vector<FitnessRun>& runs, const PlotOptions& options);

/// The plot as a standalone SVG (thesis Figure 10.1 style): best_normalised solid,
/// mean_normalised dashed and validation_normalised (when a run has it) dotted, one colour per
/// run, axes with ticks and labels, a legend. The plot area is the rect with id "plot-area",
/// carrying the ranges as data-xmin/-xmax/-ymin/-ymax; each curve is a polyline with class
/// "best", "mean" or "validation" (one per stretch of generations with a figure) and data-run
/// naming the run.
std::string fitnessPlotSvg(const std::vector<FitnessRun>& runs, const PlotOptions& options);

}  // namespace swarmbt::viz
