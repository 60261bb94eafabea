#include "app/robustness_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/number_format.h"

namespace swarmbt::app {

namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  const std::string s = buf;
  return s.find_first_not_of("-0.") == std::string::npos ? s.substr(s[0] == '-' ? 1 : 0) : s;  // no "-0.000"
}

std::string seedsText(const RobustnessTable& t) {
  if (t.runs == 1) return "seed " + std::to_string(t.seed);
  return "seeds " + std::to_string(t.seed) + ".." + std::to_string(t.seed + static_cast<std::uint64_t>(t.runs - 1));
}

/// The standard error of the mean of `value` over the runs; NaN for fewer than two.
template <typename Value>
double standardError(const std::vector<sim::Evaluation>& runs, Value value) {
  if (runs.size() < 2) return std::nan("");
  const double n = static_cast<double>(runs.size());
  double mean = 0, squares = 0;
  for (const sim::Evaluation& e : runs) mean += value(e) / n;
  for (const sim::Evaluation& e : runs) squares += (value(e) - mean) * (value(e) - mean);
  return std::sqrt(squares / (n - 1) / n);
}

std::string errorText(double se, int decimals) { return std::isnan(se) ? "-" : fixed(se, decimals); }

bt::Json errorJson(double se) { return std::isnan(se) ? bt::Json(nullptr) : bt::jsonNumber(se); }

}  // namespace

RobustnessPoint robustnessPoint(double value, const std::vector<sim::Evaluation>& runs, std::size_t loads) {
  RobustnessPoint p;
  p.value = value;
  p.mean = sim::mean(runs);
  p.all_delivered = static_cast<int>(std::count_if(runs.begin(), runs.end(), [&](const sim::Evaluation& e) {
    return e.delivered >= static_cast<int>(loads);
  }));
  p.delivered_se = standardError(runs, [](const sim::Evaluation& e) { return static_cast<double>(e.delivered); });
  p.normalised_se = standardError(runs, [](const sim::Evaluation& e) { return e.normalised; });
  return p;
}

std::string axisLabel(const sim::NoiseAxis& axis) {
  const std::string name = axis.name, unit = axis.unit;
  if (axis.probability) return name + " (probability)";
  if (name == "failures") return name + " (" + unit + ")";
  return name + " σ" + (unit.empty() ? "" : " (" + unit + ")");
}

std::string robustnessText(const RobustnessTable& t) {
  std::vector<std::vector<std::string>> rows = {
      {"tree", t.axis->name, "delivered", "± se", "lifted", "normalised", "± se", "F", "all delivered"}};
  for (const RobustnessTree& tree : t.trees)
    for (const RobustnessPoint& p : tree.points)
      rows.push_back({tree.file, sim::formatShortest(p.value), fixed(p.mean.delivered, 2), errorText(p.delivered_se, 2),
                      fixed(p.mean.lifted, 2), fixed(p.mean.normalised, 3), errorText(p.normalised_se, 3),
                      fixed(p.mean.fitness, 3),
                      std::to_string(p.all_delivered) + "/" + std::to_string(t.runs)});
  // Widths in characters, not bytes: "±" and file names may be UTF-8.
  const auto characters = [](const std::string& text) {
    return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) { return (c & 0xC0) != 0x80; }));
  };
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], characters(row[c]));
  std::string out = "robustness to " + axisLabel(*t.axis) + ", scenario " + t.scenario + ": " + std::to_string(t.runs) +
                    (t.runs == 1 ? " run" : " runs") + " per tree and value, " + seedsText(t) + "\n";
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const std::string pad(width[c] - characters(row[c]), ' ');
      line += c == 0 ? row[c] + pad : "  " + pad + row[c];  // the tree left-aligned, numbers right-aligned
    }
    out += line.substr(0, line.find_last_not_of(' ') + 1) + "\n";
  }
  return out;
}

bt::Json robustnessJson(const RobustnessTable& t) {
  bt::Json doc;
  doc["scenario"] = t.scenario;
  doc["axis"] = t.axis->name;
  doc["unit"] = t.axis->unit;
  doc["runs"] = t.runs;
  doc["seed"] = t.seed;
  doc["trees"] = bt::Json::array();
  for (const RobustnessTree& tree : t.trees) {
    bt::Json points = bt::Json::array();
    for (const RobustnessPoint& p : tree.points) {
      bt::Json point;
      point["value"] = bt::jsonNumber(p.value);
      point["delivered"] = bt::jsonNumber(p.mean.delivered);
      point["delivered_se"] = errorJson(p.delivered_se);
      point["lifted"] = bt::jsonNumber(p.mean.lifted);
      point["normalised"] = bt::jsonNumber(p.mean.normalised);
      point["normalised_se"] = errorJson(p.normalised_se);
      point["fitness"] = bt::jsonNumber(p.mean.fitness);
      point["all_delivered"] = p.all_delivered;
      points.push_back(std::move(point));
    }
    bt::Json entry;
    entry["file"] = tree.file;
    entry["points"] = std::move(points);
    doc["trees"].push_back(std::move(entry));
  }
  return doc;
}

viz::RobustnessPlot robustnessPlot(const RobustnessTable& t) {
  viz::RobustnessPlot plot;
  plot.title = "Robustness to " + std::string(t.axis->name) + ": scenario " + t.scenario + ", " +
               std::to_string(t.runs) + (t.runs == 1 ? " run" : " runs") + " per value (" + seedsText(t) + ")";
  plot.axis_label = axisLabel(*t.axis);
  plot.loads = static_cast<double>(t.loads);
  for (const RobustnessTree& tree : t.trees) {
    viz::RobustnessCurve curve;
    curve.name = tree.file;
    for (const RobustnessPoint& p : tree.points) {
      curve.values.push_back(p.value);
      curve.delivered.push_back(p.mean.delivered);
      curve.normalised.push_back(p.mean.normalised);
      curve.delivered_se.push_back(p.delivered_se);
      curve.normalised_se.push_back(p.normalised_se);
    }
    plot.curves.push_back(std::move(curve));
  }
  return plot;
}

}  // namespace swarmbt::app
