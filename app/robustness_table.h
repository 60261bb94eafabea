#pragma once
// The results of `swarmbt robustness` (docs/robustness.md) and their three forms: the text
// table, the JSON document and the SVG plot's data.
#include <cstdint>
#include <string>
#include <vector>

#include "bt/json.h"
#include "sim/evaluation.h"
#include "sim/noise_model.h"
#include "viz/robustness_plot.h"

namespace swarmbt::app {

/// The K runs of one tree at one axis value.
struct RobustnessPoint {
  double value = 0;
  sim::MeanEvaluation mean;
  int all_delivered = 0;  ///< runs that delivered every load
  /// Standard errors of the means (sample standard deviation / √K): the error bars; NaN for
  /// K = 1, where the runs give no spread.
  double delivered_se = 0, normalised_se = 0;
};

struct RobustnessTree {
  std::string file;  ///< as given on the command line
  std::vector<RobustnessPoint> points;
};

struct RobustnessTable {
  std::string scenario;  ///< the scenario's name
  const sim::NoiseAxis* axis = nullptr;
  int runs = 0;  ///< K: runs per tree and value, seeds seed .. seed + K - 1
  std::uint64_t seed = 0;
  std::size_t loads = 0;  ///< the scenario's load count
  std::vector<RobustnessTree> trees;
};

/// The point of one tree's runs at one value.
RobustnessPoint robustnessPoint(double value, const std::vector<sim::Evaluation>& runs, std::size_t loads);

/// The axis with its unit, for people: "loss (probability)", "range σ (m)", "failures (robots)".
std::string axisLabel(const sim::NoiseAxis& axis);

/// A header line naming the axis, the scenario and the seeds, then one aligned row per tree
/// and value: tree, value, mean delivered and its standard error, lifted, normalised and its
/// standard error, F, runs with all loads delivered ("-" for a standard error of one run).
std::string robustnessText(const RobustnessTable& table);

/// {"scenario","axis","unit","runs","seed","trees":[{"file","points":[{"value","delivered",
/// "delivered_se","lifted","normalised","normalised_se","fitness","all_delivered"}]}]}, the
/// means exact as `simulate --json`; the standard errors null for one run.
bt::Json robustnessJson(const RobustnessTable& table);

/// The data of the --svg plot.
viz::RobustnessPlot robustnessPlot(const RobustnessTable& table);

}  // namespace swarmbt::app
