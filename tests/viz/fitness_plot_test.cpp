#include "viz/fitness_plot.h"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "tests/viz/test_util.h"

namespace swarmbt::viz {
namespace {

using testing::attribute;

const std::string kData = std::string(SWARMBT_SOURCE_DIR) + "/tests/data/viz/";

std::vector<FitnessRun> bothRuns() {
  bt::Diagnostics diagnostics;
  std::vector<FitnessRun> runs;
  for (const char* dir : {"run_a", "run_b"}) {
    auto run = readFitnessRun(kData + dir, diagnostics);
    EXPECT_TRUE(run.has_value()) << bt::formatAll(diagnostics);
    if (run) runs.push_back(*run);
  }
  return runs;
}

/// Every row of a generations.csv, as the test reads it itself (the columns by name).
struct Row {
  double generation, best, mean;
};
std::vector<Row> csvRows(const std::string& path) {
  std::istringstream in(testing::readText(path));
  std::string line;
  std::getline(in, line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<double> f;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) f.push_back(std::strtod(field.c_str(), nullptr));
    rows.push_back({f[0], f[2], f[4]});  // generation, best_normalised, mean_normalised
  }
  return rows;
}

/// The points of a polyline mapped back through the plot area's data ranges.
std::vector<std::pair<double, double>> curve(const tinyxml2::XMLElement* polyline, const tinyxml2::XMLElement* area) {
  const double x = area->DoubleAttribute("x"), y = area->DoubleAttribute("y");
  const double w = area->DoubleAttribute("width"), h = area->DoubleAttribute("height");
  const double x0 = area->DoubleAttribute("data-xmin"), x1 = area->DoubleAttribute("data-xmax");
  const double y0 = area->DoubleAttribute("data-ymin"), y1 = area->DoubleAttribute("data-ymax");
  std::vector<std::pair<double, double>> out;
  std::istringstream points(polyline->Attribute("points"));
  std::string point;
  while (points >> point) {
    const double px = std::strtod(point.c_str(), nullptr);
    const double py = std::strtod(point.c_str() + point.find(',') + 1, nullptr);
    out.emplace_back(x0 + (px - x) / w * (x1 - x0), y1 - (py - y) / h * (y1 - y0));
  }
  return out;
}

/// Depth-first search for elements by name.
void collect(const tinyxml2::XMLElement* e, const char* name, std::vector<const tinyxml2::XMLElement*>& out) {
  for (; e; e = e->NextSiblingElement()) {
    if (std::string(e->Name()) == name) out.push_back(e);
    collect(e->FirstChildElement(), name, out);
  }
}

TEST(FitnessPlot, ReadsTheColumnsByName) {
  bt::Diagnostics diagnostics;
  const auto run = parseGenerationsCsv("mean_normalised,x,generation,best_normalised\r\n0.2,a,0,0.3\n\n0.25,b,2,0.35\n",
                                       "g.csv", "r", diagnostics);
  ASSERT_TRUE(run.has_value()) << bt::formatAll(diagnostics);
  EXPECT_EQ(run->name, "r");
  EXPECT_EQ(run->generation, (std::vector<int>{0, 2}));
  EXPECT_EQ(run->best_normalised, (std::vector<double>{0.3, 0.35}));
  EXPECT_EQ(run->mean_normalised, (std::vector<double>{0.2, 0.25}));
}

TEST(FitnessPlot, ReportsBadTablesWithFileAndLine) {
  auto error = [](const std::string& text) {
    bt::Diagnostics diagnostics;
    EXPECT_FALSE(parseGenerationsCsv(text, "g.csv", "r", diagnostics).has_value());
    return diagnostics.empty() ? "" : diagnostics.front().format();
  };
  const std::string header = "generation,best_normalised,mean_normalised\n";
  EXPECT_EQ(error(""), "g.csv: empty file: expected a header line");
  EXPECT_EQ(error(header), "g.csv:1: no generations after the header");
  EXPECT_EQ(error("generation,best_fitness\n0,1\n"), "g.csv:1: the header lacks the column(s) best_normalised mean_normalised");
  EXPECT_EQ(error(header + "0,0.5\n"), "g.csv:2: expected 3 fields as in the header, got 2");
  EXPECT_EQ(error(header + "0,0.5,x\n"), "g.csv:2: mean_normalised must be a number within -1e9..1e9, got \"x\"");
  EXPECT_EQ(error(header + "0,nan,0.3\n"), "g.csv:2: best_normalised must be a number within -1e9..1e9, got \"nan\"");
  // Finite but past what the axis arithmetic can take (a span of 2e308 is inf).
  EXPECT_EQ(error(header + "0,1e308,0.3\n1,-1e308,0.3\n"),
            "g.csv:2: best_normalised must be a number within -1e9..1e9, got \"1e308\"");
  EXPECT_EQ(error(header + "0,0.5," + std::string(1000, '7') + "\n"),
            "g.csv:2: mean_normalised must be a number within -1e9..1e9, got \"" + std::string(80, '7') +
                "... (1000 bytes)\"");
  EXPECT_EQ(error(header + "1.5,0.5,0.4\n"), "g.csv:2: generation must be a whole number >= 0, got \"1.5\"");
  EXPECT_EQ(error(header + "0,0.5,0.4\n1,0.5,0.4\n1,0.5,0.4\n"), "g.csv:4: generations must increase: 1 after 1");
  bt::Diagnostics diagnostics;
  EXPECT_FALSE(readFitnessRun(kData + "no_such_run", diagnostics).has_value());
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0].format(),
            kData + "no_such_run/generations.csv: cannot read the run's fitness table: No such file or directory");
}

TEST(FitnessPlot, NamesRunsAfterTheirDirectories) {
  EXPECT_EQ(runName("runs/run1"), "run1");
  EXPECT_EQ(runName("runs/run1/"), "run1");
  EXPECT_EQ(runName("/a/b//c/./"), "c");
  EXPECT_EQ(runName("."), std::filesystem::current_path().filename().string());
  bt::Diagnostics diagnostics;
  const auto by_csv = readFitnessRun(kData + "run_b/generations.csv", diagnostics);
  ASSERT_TRUE(by_csv.has_value()) << bt::formatAll(diagnostics);
  EXPECT_EQ(by_csv->name, "run_b");
  EXPECT_EQ(by_csv->generation.size(), 3u);
}

TEST(FitnessPlot, ChoosesRoundAxisRangesAroundTheData) {
  const PlotFrame f = plotFrame(bothRuns(), {});
  EXPECT_DOUBLE_EQ(f.x_min, 0);
  EXPECT_DOUBLE_EQ(f.x_max, 4);
  EXPECT_DOUBLE_EQ(f.x_step, 1);
  EXPECT_DOUBLE_EQ(f.y_min, 0.2);  // data 0.2 .. 0.5667
  EXPECT_DOUBLE_EQ(f.y_max, 0.6);
  EXPECT_DOUBLE_EQ(f.y_step, 0.05);

  FitnessRun long_run{"long", {}, {}, {}};
  for (int g = 0; g < 100; ++g) {
    long_run.generation.push_back(g);
    long_run.best_normalised.push_back(0.3 + 0.003 * g);
    long_run.mean_normalised.push_back(0.25 + 0.003 * g);
  }
  const PlotFrame g = plotFrame({long_run}, {});
  EXPECT_DOUBLE_EQ(g.x_max, 100);
  EXPECT_DOUBLE_EQ(g.x_step, 20);
  EXPECT_DOUBLE_EQ(g.y_min, 0.25);
  EXPECT_DOUBLE_EQ(g.y_max, 0.6);
  EXPECT_DOUBLE_EQ(g.y_step, 0.05);

  PlotOptions fixed;
  fixed.y_min = 0;
  fixed.y_max = 1;
  const PlotFrame h = plotFrame({long_run}, fixed);
  EXPECT_DOUBLE_EQ(h.y_min, 0);
  EXPECT_DOUBLE_EQ(h.y_max, 1);
  EXPECT_DOUBLE_EQ(h.y_step, 0.2);
}

TEST(FitnessPlot, SvgPointsAndAxesMatchTheCsv) {
  const std::vector<FitnessRun> runs = bothRuns();
  const std::string svg = fitnessPlotSvg(runs, {});
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  std::vector<const tinyxml2::XMLElement*> rects, polylines, texts;
  collect(doc.RootElement(), "rect", rects);
  collect(doc.RootElement(), "polyline", polylines);
  collect(doc.RootElement(), "text", texts);
  const tinyxml2::XMLElement* area = nullptr;
  for (auto* r : rects)
    if (r->Attribute("id", "plot-area")) area = r;
  ASSERT_NE(area, nullptr);
  EXPECT_STREQ(area->Attribute("data-xmin"), "0");
  EXPECT_STREQ(area->Attribute("data-xmax"), "4");
  EXPECT_STREQ(area->Attribute("data-ymin"), "0.2");
  EXPECT_STREQ(area->Attribute("data-ymax"), "0.6");

  ASSERT_EQ(polylines.size(), 4u);  // best and mean of two runs
  for (const char* dir : {"run_a", "run_b"}) {
    const std::vector<Row> rows = csvRows(kData + dir + "/generations.csv");
    for (const char* kind : {"best", "mean"}) {
      const tinyxml2::XMLElement* line = nullptr;
      for (auto* p : polylines)
        if (p->Attribute("data-run", dir) && p->Attribute("class", kind)) line = p;
      ASSERT_NE(line, nullptr) << dir << " " << kind;
      EXPECT_EQ(line->Attribute("stroke-dasharray") != nullptr, std::string(kind) == "mean");
      const auto points = curve(line, area);
      ASSERT_EQ(points.size(), rows.size()) << dir << " " << kind;
      for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_NEAR(points[i].first, rows[i].generation, 1e-4) << dir << " " << kind << " " << i;
        EXPECT_NEAR(points[i].second, std::string(kind) == "best" ? rows[i].best : rows[i].mean, 1e-4)
            << dir << " " << kind << " " << i;
      }
    }
  }
  // One colour per run, the same for its two curves.
  std::string colour_a, colour_b;
  for (auto* p : polylines) (p->Attribute("data-run", "run_a") ? colour_a : colour_b) += p->Attribute("stroke");
  EXPECT_EQ(colour_a, "#1f77b4#1f77b4");
  EXPECT_EQ(colour_b, "#ff7f0e#ff7f0e");

  // Tick labels, axis labels, legend.
  std::vector<std::string> labels;
  for (auto* t : texts) labels.push_back(t->GetText() ? t->GetText() : "");
  auto has = [&](const std::string& s) { return std::find(labels.begin(), labels.end(), s) != labels.end(); };
  for (const char* label : {"0", "1", "2", "3", "4", "0.2", "0.25", "0.3", "0.4", "0.55", "0.6", "generation",
                            "normalised fitness", "run_a", "run_b", "best individual", "population mean",
                            "Normalised fitness per generation"})
    EXPECT_TRUE(has(label)) << label;
  EXPECT_FALSE(has("0.65"));
  EXPECT_FALSE(has("0.15"));
}

TEST(FitnessPlot, DrawsTheValidationFiguresWhereTheTableHasThem) {
  bt::Diagnostics diagnostics;
  const auto run = parseGenerationsCsv(
      "generation,best_normalised,mean_normalised,validation_normalised\n0,0.3,0.2,\n1,0.4,0.25,0.35\n2,0.5,0.3,0.45\n"
      "3,0.5,0.3,\n4,0.6,0.35,0.9\n",
      "g.csv", "v", diagnostics);
  ASSERT_TRUE(run.has_value()) << bt::formatAll(diagnostics);
  ASSERT_EQ(run->validation_normalised.size(), 5u);
  EXPECT_TRUE(std::isnan(run->validation_normalised[0]));
  EXPECT_EQ(run->validation_normalised[1], 0.35);
  EXPECT_TRUE(std::isnan(run->validation_normalised[3]));
  const std::string svg = fitnessPlotSvg({*run}, {});
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  std::vector<const tinyxml2::XMLElement*> rects, polylines, texts;
  collect(doc.RootElement(), "rect", rects);
  collect(doc.RootElement(), "polyline", polylines);
  collect(doc.RootElement(), "text", texts);
  const tinyxml2::XMLElement* area = nullptr;
  for (auto* r : rects)
    if (r->Attribute("id", "plot-area")) area = r;
  ASSERT_NE(area, nullptr);
  EXPECT_STREQ(area->Attribute("data-ymax"), "0.9");  // the range holds the validation figures
  std::vector<std::vector<std::pair<double, double>>> stretches;
  for (auto* p : polylines)
    if (p->Attribute("class", "validation")) {
      EXPECT_STREQ(p->Attribute("stroke-dasharray"), "2 3");
      stretches.push_back(curve(p, area));
    }
  // Generations 1-2, then 4 alone: an empty field breaks the line.
  ASSERT_EQ(stretches.size(), 2u);
  ASSERT_EQ(stretches[0].size(), 2u);
  EXPECT_NEAR(stretches[0][0].first, 1, 1e-4);
  EXPECT_NEAR(stretches[0][0].second, 0.35, 1e-4);
  EXPECT_NEAR(stretches[0][1].second, 0.45, 1e-4);
  ASSERT_EQ(stretches[1].size(), 1u);
  EXPECT_NEAR(stretches[1][0].first, 4, 1e-4);
  bool legend = false;
  for (auto* t : texts) legend |= t->GetText() && std::string(t->GetText()) == "best.xml, validation seeds";
  EXPECT_TRUE(legend);
  // Without the column (or with it empty throughout) there is no validation curve or legend line.
  EXPECT_EQ(fitnessPlotSvg(bothRuns(), {}).find("validation"), std::string::npos);
  EXPECT_FALSE(parseGenerationsCsv("generation,best_normalised,mean_normalised,validation_normalised\n0,0.3,0.2,x\n",
                                   "g.csv", "v", diagnostics));
  EXPECT_EQ(diagnostics.back().format(),
            "g.csv:2: validation_normalised must be empty or a number within -1e9..1e9, got \"x\"");
}

TEST(FitnessPlot, EscapesRunNamesAndTitle) {
  FitnessRun run{"a<b>&", {0}, {0.5}, {0.4}};
  PlotOptions options;
  options.title = "\"quoted\" & <tagged>";
  const std::string svg = fitnessPlotSvg({run}, options);
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  EXPECT_NE(svg.find(">a&lt;b&gt;&amp;</text>"), std::string::npos);
  EXPECT_NE(svg.find("data-run=\"a&lt;b&gt;&amp;\""), std::string::npos);
  EXPECT_NE(svg.find(">&quot;quoted&quot; &amp; &lt;tagged&gt;</text>"), std::string::npos);
}

}  // namespace
}  // namespace swarmbt::viz
