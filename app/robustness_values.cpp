#include "app/robustness_values.h"

#include "bt/limits.h"
#include "bt/number_reader.h"
#include "bt/trim.h"
#include "sim/number_format.h"

namespace swarmbt::app {

namespace {

using bt::trim;

std::optional<double> number(std::string_view text, const std::string& where, std::string& error) {
  const auto v = bt::readReal(text);
  if (!v) error = where + ": \"" + bt::quoted(text) + "\" is not a number";
  return v;
}

}  // namespace

std::optional<std::vector<AxisValue>> parseValueList(std::string_view text, std::string& error) {
  std::vector<AxisValue> values;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = text.find(',', pos);
    const std::string_view item = trim(text.substr(pos, comma == std::string_view::npos ? comma : comma - pos));
    const auto v = number(item, "--values", error);
    if (!v) return std::nullopt;
    values.push_back({*v, "--values"});
    if (comma == std::string_view::npos) return values;
    pos = comma + 1;
  }
}

std::optional<std::vector<AxisValue>> parseValuesFile(std::string_view text, const std::string& file,
                                                      std::string& error) {
  std::vector<AxisValue> values;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    const std::string where = file + ":" + std::to_string(line_no);
    const auto v = number(line, where, error);
    if (!v) return std::nullopt;
    values.push_back({*v, where});
  }
  if (values.empty()) {
    error = file + ": no values";
    return std::nullopt;
  }
  return values;
}

std::optional<std::string> axisValuesProblem(const sim::Scenario& scenario, const sim::NoiseAxis& axis,
                                             const std::vector<AxisValue>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    const AxisValue& v = values[i];
    if (const auto problem = sim::noiseValueProblem(axis, v.value)) return v.where + ": " + *problem;
    sim::Scenario s = scenario;
    sim::setNoiseLevel(s, axis, v.value);
    bt::Diagnostics problems;
    if (!sim::checkScenario(s, problems))
      return v.where + ": " + axis.name + " " + sim::formatShortest(v.value) + " does not fit scenario " + scenario.name +
             ": " + (problems.empty() ? std::string("the scenario check fails") : problems.front().message);
    if (i > 0 && !(v.value > values[i - 1].value))
      return v.where + ": the values must increase, got " + sim::formatShortest(v.value) + " after " +
             sim::formatShortest(values[i - 1].value);
  }
  return std::nullopt;
}

}  // namespace swarmbt::app
