#pragma once
// The axis values of `swarmbt robustness` (docs/robustness.md): read from --values or a
// --values-file, and checked against the axis and the scenario.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/noise_model.h"
#include "sim/scenario.h"

namespace swarmbt::app {

/// One value and where it was given, for messages: "--values" or "FILE:LINE".
struct AxisValue {
  double value = 0;
  std::string where;
};

/// "0,0.05,0.1": numbers by the one number rule (bt/number_reader.h), separated by commas.
/// nullopt with `error` set ("--values: \"x\" is not a number") when one is not a number.
std::optional<std::vector<AxisValue>> parseValueList(std::string_view text, std::string& error);

/// A values file's text: one number per line; blank lines and `#` comments (to the end of
/// the line) are skipped. nullopt with `error` ("FILE:LINE: ...", "FILE: no values").
std::optional<std::vector<AxisValue>> parseValuesFile(std::string_view text, const std::string& file,
                                                      std::string& error);

/// The first problem of the values, "WHERE: message", or nullopt: each must be a legal value of
/// the axis (sim::noiseValueProblem), make a good scenario with it set (sim::checkScenario: at
/// most as many failing robots as robots, ...), and the values must increase.
std::optional<std::string> axisValuesProblem(const sim::Scenario& scenario, const sim::NoiseAxis& axis,
                                             const std::vector<AxisValue>& values);

}  // namespace swarmbt::app
