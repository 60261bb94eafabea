#pragma once
// The plot of `swarmbt robustness --svg` (docs/robustness.md): mean deliveries per run and
// mean normalised fitness against one noise axis, one curve per tree.
#include <string>
#include <vector>

namespace swarmbt::viz {

/// One tree's means at each axis value (the three vectors have one entry per value).
struct RobustnessCurve {
  std::string name;  ///< the tree's file, as given; names the curve in the legend
  std::vector<double> values;
  std::vector<double> delivered;   ///< mean loads delivered per run
  std::vector<double> normalised;  ///< mean normalised fitness, in [0, 1]
  /// The standard errors of the two means (error bars of ±1 of them); NaN (or missing): no bar.
  std::vector<double> delivered_se, normalised_se;
};

struct RobustnessPlot {
  std::string title;       ///< above both panels
  std::string axis_label;  ///< the x axis of both panels, with the unit: "range σ (m)"
  double loads = 1;        ///< the scenario's load count: the deliveries panel's top (at least)
  std::vector<RobustnessCurve> curves;
};

/// The plot as a standalone SVG: two panels side by side, deliveries (0 to the load count)
/// and normalised fitness (0 to 1), each against the axis value (0 to a round value above the
/// largest), with ticks, labels and a legend below. Each panel is a <g> with id
/// "panel-delivered" or "panel-normalised" holding a rect with class "plot-area" (the ranges
/// as data-xmin/-xmax/-ymin/-ymax) and, per curve, a polyline with class "curve" and data-tree
/// naming the tree, its error bars (a path with class "error-bars": ±1 standard error at each
/// value that has one) and its markers. The same input gives the same bytes.
std::string robustnessPlotSvg(const RobustnessPlot& plot);

}  // namespace swarmbt::viz
