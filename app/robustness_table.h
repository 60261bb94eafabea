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
/// and value: tree, value, mean delivered, lifted, normalised, F, runs with all loads delivered.
std::string robustnessText(const RobustnessTable& table);

/// {"scenario","axis","unit","runs","seed","trees":[{"file","points":[{"value","delivered",
/// "lifted","normalised","fitness","all_delivered"}]}]}, the means exact as `simulate --json`.
bt::Json robustnessJson(const RobustnessTable& table);

/// The data of the --svg plot.
viz::RobustnessPlot robustnessPlot(const RobustnessTable& table);

}  // namespace swarmbt::app
