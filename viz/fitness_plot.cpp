#include "viz/fitness_plot.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "bt/file_io.h"
#include "bt/limits.h"
#include "bt/number_reader.h"
#include "bt/trim.h"
#include "viz/plot_ticks.h"
#include "viz/svg_text.h"

namespace swarmbt::viz {

namespace {

using bt::trim;

/// One colour per run (Tableau 10), repeating after ten runs.
constexpr std::array<std::string_view, 10> kRunPalette = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                                          "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr double kLegendWidthPx = 200.0;

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = line.find(',', pos);
    fields.push_back(trim(line.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos)));
    if (comma == std::string_view::npos) return fields;
    pos = comma + 1;
  }
}

/// The one number rule of every input (bt/number_reader.h).
bool parseDouble(std::string_view s, double& out) {
  const auto v = bt::readReal(s);
  if (v) out = *v;
  return v.has_value();
}

// A fitness value the plot can draw: finite and within ±kPlotValueLimit.
bool parseFitness(std::string_view s, double& out) {
  return parseDouble(s, out) && std::fabs(out) <= kPlotValueLimit;
}

std::string px(double v) { return formatNumber(v, 2); }

}  // namespace

std::optional<FitnessRun> parseGenerationsCsv(std::string_view text, const std::string& file, std::string name,
                                              bt::Diagnostics& diagnostics) {
  FitnessRun run;
  run.name = std::move(name);
  const std::size_t errors_before = diagnostics.size();
  auto report = [&](int line, std::string message) {
    if (diagnostics.size() - errors_before < 20) diagnostics.push_back({file, line, "", std::move(message)});
  };
  int column_generation = -1, column_best = -1, column_mean = -1, column_validation = -1;
  std::size_t columns = 0;
  bool have_header = false;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (line.empty()) continue;
    const std::vector<std::string_view> fields = splitFields(line);
    if (!have_header) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i] == "generation") column_generation = static_cast<int>(i);
        if (fields[i] == "best_normalised") column_best = static_cast<int>(i);
        if (fields[i] == "mean_normalised") column_mean = static_cast<int>(i);
        if (fields[i] == "validation_normalised") column_validation = static_cast<int>(i);
      }
      std::string missing;
      if (column_generation < 0) missing += " generation";
      if (column_best < 0) missing += " best_normalised";
      if (column_mean < 0) missing += " mean_normalised";
      if (!missing.empty()) {
        report(line_no, "the header lacks the column(s)" + missing);
        return std::nullopt;
      }
      columns = fields.size();
      have_header = true;
      continue;
    }
    if (fields.size() != columns) {
      report(line_no, "expected " + std::to_string(columns) + " fields as in the header, got " +
                          std::to_string(fields.size()));
      continue;
    }
    double generation = 0, best = 0, mean = 0;
    if (!parseDouble(fields[column_generation], generation) || generation < 0 ||
        generation != std::floor(generation) || generation > 1e9) {
      report(line_no, "generation must be a whole number >= 0, got \"" + bt::quoted(fields[column_generation]) + "\"");
      continue;
    }
    if (!parseFitness(fields[column_best], best)) {
      report(line_no, "best_normalised must be a number within -1e9..1e9, got \"" + bt::quoted(fields[column_best]) + "\"");
      continue;
    }
    if (!parseFitness(fields[column_mean], mean)) {
      report(line_no, "mean_normalised must be a number within -1e9..1e9, got \"" + bt::quoted(fields[column_mean]) + "\"");
      continue;
    }
    double validation = std::nan("");
    if (column_validation >= 0 && !fields[column_validation].empty() &&
        !parseFitness(fields[column_validation], validation)) {
      report(line_no, "validation_normalised must be empty or a number within -1e9..1e9, got \"" +
                          bt::quoted(fields[column_validation]) + "\"");
      continue;
    }
    if (!run.generation.empty() && generation <= run.generation.back()) {
      report(line_no, "generations must increase: " + std::to_string(static_cast<long long>(generation)) + " after " +
                          std::to_string(run.generation.back()));
      continue;
    }
    run.generation.push_back(static_cast<int>(generation));
    run.best_normalised.push_back(best);
    run.mean_normalised.push_back(mean);
    if (column_validation >= 0) run.validation_normalised.push_back(validation);
  }
  if (diagnostics.size() > errors_before) return std::nullopt;
  if (!have_header) {
    report(0, "empty file: expected a header line");
    return std::nullopt;
  }
  if (run.generation.empty()) {
    report(line_no, "no generations after the header");
    return std::nullopt;
  }
  return run;
}

std::string runName(const std::string& run_dir) {
  namespace fs = std::filesystem;
  fs::path p = fs::path(run_dir).lexically_normal();
  if (p.has_filename() == false && p.has_parent_path()) p = p.parent_path();  // "run1/" -> "run1"
  std::string name = p.filename().string();
  if (name.empty() || name == "." || name == "..") {
    std::error_code ec;
    const fs::path absolute = fs::weakly_canonical(fs::absolute(p, ec), ec);
    name = absolute.filename().string();
  }
  return name.empty() ? run_dir : name;
}

std::optional<FitnessRun> readFitnessRun(const std::string& run, bt::Diagnostics& diagnostics) {
  namespace fs = std::filesystem;
  std::string csv = run;
  std::string dir = run;
  const bool names_csv = run.size() >= 4 && run.compare(run.size() - 4, 4, ".csv") == 0;
  if (names_csv) {
    const fs::path parent = fs::path(run).parent_path();
    dir = parent.empty() ? "." : parent.string();
  } else {
    csv = (fs::path(run) / "generations.csv").string();
  }
  std::string error;
  const std::optional<std::string> text = bt::readTextFile(csv, &error);
  if (!text) {
    diagnostics.push_back({csv, 0, "", "cannot read the run's fitness table: " + error});
    return std::nullopt;
  }
  return parseGenerationsCsv(*text, csv, runName(dir), diagnostics);
}

PlotFrame plotFrame(const std::vector<FitnessRun>& runs, const PlotOptions& options) {
  PlotFrame f;
  double g_max = 0, lo = 1e300, hi = -1e300;
  for (const FitnessRun& run : runs) {
    for (const int g : run.generation) g_max = std::max(g_max, static_cast<double>(g));
    for (const auto* series : {&run.best_normalised, &run.mean_normalised, &run.validation_normalised})
      for (const double v : *series) {
        if (std::isnan(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  }
  if (lo > hi) lo = 0, hi = 1;  // no data
  if (options.y_min) lo = *options.y_min;
  if (options.y_max) hi = *options.y_max;
  if (hi - lo < 1e-9) lo -= 0.05, hi += 0.05;

  f.x_step = std::max(1.0, niceStep(std::max(g_max, 1.0), 6));
  f.x_min = 0;
  f.x_max = std::max(f.x_step, std::ceil(g_max / f.x_step - 1e-9) * f.x_step);
  f.y_step = niceStep(hi - lo, 6);
  f.y_min = options.y_min ? *options.y_min : std::floor(lo / f.y_step + 1e-9) * f.y_step;
  f.y_max = options.y_max ? *options.y_max : std::ceil(hi / f.y_step - 1e-9) * f.y_step;
  if (f.y_max - f.y_min < 1e-12) f.y_max = f.y_min + f.y_step;
  f.y_min = roundTo(f.y_min, 9);
  f.y_max = roundTo(f.y_max, 9);
  f.width_total_px = f.left_px + f.width_px + 30 + kLegendWidthPx;
  f.height_total_px = std::max(f.top_px + f.height_px + 56, f.top_px + 20.0 * static_cast<double>(runs.size()) + 80);
  return f;
}

std::string fitnessPlotSvg(const std::vector<FitnessRun>& runs, const PlotOptions& options) {
  const PlotFrame f = plotFrame(runs, options);
  const double right = f.left_px + f.width_px, bottom = f.top_px + f.height_px;
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + px(f.width_total_px) + "\" height=\"" +
         px(f.height_total_px) + "\" viewBox=\"0 0 " + px(f.width_total_px) + " " + px(f.height_total_px) +
         "\" font-family=\"sans-serif\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  out += "<text x=\"" + px(f.left_px + f.width_px / 2) + "\" y=\"24\" font-size=\"15\" font-weight=\"bold\" "
         "text-anchor=\"middle\">" + xmlEscape(options.title) + "</text>\n";
  out += "<rect id=\"plot-area\" x=\"" + px(f.left_px) + "\" y=\"" + px(f.top_px) + "\" width=\"" + px(f.width_px) +
         "\" height=\"" + px(f.height_px) + "\" fill=\"#ffffff\" stroke=\"#333333\" data-xmin=\"" +
         formatNumber(f.x_min, 6) + "\" data-xmax=\"" + formatNumber(f.x_max, 6) + "\" data-ymin=\"" +
         formatNumber(f.y_min, 6) + "\" data-ymax=\"" + formatNumber(f.y_max, 6) + "\"/>\n";

  // Ticks, labels and faint grid lines.
  const int x_decimals = decimalsFor(f.x_step), y_decimals = decimalsFor(f.y_step);
  out += "<g id=\"x-ticks\" font-size=\"12\" text-anchor=\"middle\">\n";
  const int x_ticks = static_cast<int>(std::llround((f.x_max - f.x_min) / f.x_step));
  for (int i = 0; i <= x_ticks; ++i) {
    const double g = f.x_min + i * f.x_step;
    const std::string x = px(f.xPx(g));
    out += "<line x1=\"" + x + "\" y1=\"" + px(f.top_px) + "\" x2=\"" + x + "\" y2=\"" + px(bottom) +
           "\" stroke=\"#eeeeee\"/><line x1=\"" + x + "\" y1=\"" + px(bottom) + "\" x2=\"" + x + "\" y2=\"" +
           px(bottom + 5) + "\" stroke=\"#333333\"/><text class=\"tick\" x=\"" + x + "\" y=\"" + px(bottom + 19) +
           "\">" + formatNumber(g, x_decimals) + "</text>\n";
  }
  out += "</g>\n<g id=\"y-ticks\" font-size=\"12\" text-anchor=\"end\">\n";
  const double y_span_steps = (f.y_max - f.y_min) / f.y_step;
  const int y_ticks = static_cast<int>(std::floor(y_span_steps + 1e-6));
  const double y_first = options.y_min ? std::ceil(f.y_min / f.y_step - 1e-9) * f.y_step : f.y_min;
  for (int i = 0; i <= y_ticks + 1; ++i) {
    const double v = y_first + i * f.y_step;
    if (v > f.y_max + 1e-9) break;
    const std::string y = px(f.yPx(v));
    out += "<line x1=\"" + px(f.left_px) + "\" y1=\"" + y + "\" x2=\"" + px(right) + "\" y2=\"" + y +
           "\" stroke=\"#eeeeee\"/><line x1=\"" + px(f.left_px - 5) + "\" y1=\"" + y + "\" x2=\"" + px(f.left_px) +
           "\" y2=\"" + y + "\" stroke=\"#333333\"/><text class=\"tick\" x=\"" + px(f.left_px - 8) + "\" y=\"" +
           px(f.yPx(v) + 4) + "\">" + formatNumber(v, y_decimals) + "</text>\n";
  }
  out += "</g>\n";
  out += "<text x=\"" + px(f.left_px + f.width_px / 2) + "\" y=\"" + px(bottom + 42) +
         "\" font-size=\"13\" text-anchor=\"middle\">generation</text>\n";
  out += "<text transform=\"translate(" + px(f.left_px - 48) + " " + px(f.top_px + f.height_px / 2) +
         ") rotate(-90)\" font-size=\"13\" text-anchor=\"middle\">" + xmlEscape(options.y_label) + "</text>\n";
  // Re-draw the frame over the grid lines.
  out += "<rect x=\"" + px(f.left_px) + "\" y=\"" + px(f.top_px) + "\" width=\"" + px(f.width_px) + "\" height=\"" +
         px(f.height_px) + "\" fill=\"none\" stroke=\"#333333\"/>\n";

  // Curves, clipped to the plot area (a fixed range may cut them).
  out += "<clipPath id=\"plot-clip\"><rect x=\"" + px(f.left_px) + "\" y=\"" + px(f.top_px) + "\" width=\"" +
         px(f.width_px) + "\" height=\"" + px(f.height_px) + "\"/></clipPath>\n";
  out += "<g id=\"curves\" clip-path=\"url(#plot-clip)\" fill=\"none\" stroke-width=\"2\" stroke-linejoin=\"round\">\n";
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const FitnessRun& run = runs[r];
    const std::string colour(kRunPalette[r % kRunPalette.size()]);
    for (const bool best : {true, false}) {
      const std::vector<double>& values = best ? run.best_normalised : run.mean_normalised;
      out += std::string("<polyline class=\"") + (best ? "best" : "mean") + "\" data-run=\"" + xmlEscape(run.name) +
             "\" stroke=\"" + colour + "\"" + (best ? "" : " stroke-dasharray=\"6 4\"") + " points=\"";
      for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) out += ' ';
        out += px(f.xPx(run.generation[i])) + "," + px(f.yPx(values[i]));
      }
      out += "\"/>\n";
    }
    // The validation figures, one polyline per stretch of generations that have one.
    std::string points;
    auto flush = [&] {
      if (!points.empty())
        out += "<polyline class=\"validation\" data-run=\"" + xmlEscape(run.name) + "\" stroke=\"" + colour +
               "\" stroke-dasharray=\"2 3\" points=\"" + points + "\"/>\n";
      points.clear();
    };
    for (std::size_t i = 0; i < run.validation_normalised.size(); ++i) {
      if (std::isnan(run.validation_normalised[i])) {
        flush();
        continue;
      }
      if (!points.empty()) points += ' ';
      points += px(f.xPx(run.generation[i])) + "," + px(f.yPx(run.validation_normalised[i]));
    }
    flush();
  }
  out += "</g>\n";

  // Legend: one line per run, then the two line styles.
  const double lx = right + 30;
  double ly = f.top_px + 10;
  out += "<g id=\"legend\" font-size=\"12\">\n";
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::string colour(kRunPalette[r % kRunPalette.size()]);
    out += "<line x1=\"" + px(lx) + "\" y1=\"" + px(ly) + "\" x2=\"" + px(lx + 28) + "\" y2=\"" + px(ly) + "\" stroke=\"" +
           colour + "\" stroke-width=\"3\"/><text class=\"run\" x=\"" + px(lx + 36) + "\" y=\"" + px(ly + 4) + "\">" +
           xmlEscape(runs[r].name) + "</text>\n";
    ly += 20;
  }
  ly += 8;
  out += "<line x1=\"" + px(lx) + "\" y1=\"" + px(ly) + "\" x2=\"" + px(lx + 28) + "\" y2=\"" + px(ly) +
         "\" stroke=\"#333333\" stroke-width=\"2\"/><text x=\"" + px(lx + 36) + "\" y=\"" + px(ly + 4) +
         "\">best individual</text>\n";
  ly += 20;
  out += "<line x1=\"" + px(lx) + "\" y1=\"" + px(ly) + "\" x2=\"" + px(lx + 28) + "\" y2=\"" + px(ly) +
         "\" stroke=\"#333333\" stroke-width=\"2\" stroke-dasharray=\"6 4\"/><text x=\"" + px(lx + 36) + "\" y=\"" +
         px(ly + 4) + "\">population mean</text>\n";
  const bool validated = std::any_of(runs.begin(), runs.end(), [](const FitnessRun& r) {
    return std::any_of(r.validation_normalised.begin(), r.validation_normalised.end(),
                       [](double v) { return !std::isnan(v); });
  });
  if (validated) {
    ly += 20;
    out += "<line x1=\"" + px(lx) + "\" y1=\"" + px(ly) + "\" x2=\"" + px(lx + 28) + "\" y2=\"" + px(ly) +
           "\" stroke=\"#333333\" stroke-width=\"2\" stroke-dasharray=\"2 3\"/><text x=\"" + px(lx + 36) +
           "\" y=\"" + px(ly + 4) + "\">best.xml, validation seeds</text>\n";
  }
  out += "</g>\n</svg>\n";
  return out;
}

}  // namespace swarmbt::viz
