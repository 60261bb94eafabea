// `swarmbt robustness` (issue 11, docs/robustness.md): errors, the value-0 rows against
// `simulate`, the JSON shape, the text table, the SVG plot and thread independence.
#include <gtest/gtest.h>

#include <cmath>
#include <sys/wait.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bt/json.h"
#include "tests/app/command_fixture.h"

namespace swarmbt {
namespace {

using test_support::lines;
using test_support::Result;
using test_support::slurp;
namespace fs = std::filesystem;

const std::string kSource = SWARMBT_SOURCE_DIR;
const std::string kTransport = kSource + "/examples/controllers/transport.xml";
const std::string kExploration = kSource + "/examples/trees/exploration.xml";

class RobustnessCommand : public test_support::CommandTest {
 protected:
  RobustnessCommand() : CommandTest("robustness") {}
  /// `robustness ARGS...`, expected to fail with exactly `error` on stderr and nothing on stdout.
  void expectError(std::vector<std::string> args, const std::string& error) {
    args.insert(args.begin(), "robustness");
    const Result r = run(args);
    EXPECT_EQ(r.status, 1) << ::testing::PrintToString(args);
    EXPECT_EQ(r.err, error) << ::testing::PrintToString(args);
    EXPECT_EQ(r.out, "") << ::testing::PrintToString(args);
  }
};

bt::Json parse(const std::string& text) {
  std::string why;
  bt::Json doc = bt::parseJson(text, &why);
  EXPECT_FALSE(doc.is_discarded()) << why << "\n" << text;
  return doc;
}

std::vector<std::string> keys(const bt::Json& object) {
  std::vector<std::string> names;
  for (const auto& [key, value] : object.items()) names.push_back(key);
  return names;
}

TEST_F(RobustnessCommand, AnUnknownAxisListsTheAxes) {
  expectError({kTransport, "--axis", "noise", "--values", "0"},
              "swarmbt robustness: unknown axis \"noise\" (expected proximity, range, bearing, miss, force, speed, loss, "
              "delay, failures)\n");
}

TEST_F(RobustnessCommand, BadValuesAreNamed) {
  expectError({kTransport, "--axis", "loss", "--values", "0,1.5"},
              "swarmbt robustness: --values: loss must be a probability in 0..1, got 1.5\n");
  expectError({kTransport, "--axis", "range", "--values=-0.1"},
              "swarmbt robustness: --values: range must be a standard deviation in 0..1 m, got -0.1\n");
  expectError({kTransport, "--axis", "failures", "--values", "0,2.5"},
              "swarmbt robustness: --values: failures must be a whole number of robots in 0..10000, got 2.5\n");
  expectError({kTransport, "--axis", "loss", "--values", "0,abc"}, "swarmbt robustness: --values: \"abc\" is not a number\n");
  expectError({kTransport, "--axis", "loss", "--values", "0,,0.2"}, "swarmbt robustness: --values: \"\" is not a number\n");
  expectError({kTransport, "--axis", "loss", "--values", "0x1"}, "swarmbt robustness: --values: \"0x1\" is not a number\n");
  expectError({kTransport, "--axis", "loss", "--values", "0.2,0.1"},
              "swarmbt robustness: --values: the values must increase, got 0.1 after 0.2\n");
}

TEST_F(RobustnessCommand, FailuresAboveTheRobotCountAreRefused) {
  expectError({kTransport, "--axis", "failures", "--values", "0,16,17"},
              "swarmbt robustness: --values: failures 17 does not fit scenario thesis: robots must be at most the "
              "robot count (16), got 17\n");
}

TEST_F(RobustnessCommand, ABadValuesFileLineIsNamedByFileAndLine) {
  write("loss.txt", "# message loss\n0\n\n0.25   # a quarter\nhalf\n");
  expectError({kTransport, "--axis", "loss", "--values-file", "loss.txt"},
              "swarmbt robustness: loss.txt:5: \"half\" is not a number\n");
  write("loss.txt", "0\n2\n");
  expectError({kTransport, "--axis", "loss", "--values-file", "loss.txt"},
              "swarmbt robustness: loss.txt:2: loss must be a probability in 0..1, got 2\n");
  write("failures.txt", "0\n# all of them and one more\n17\n");
  expectError({kTransport, "--axis", "failures", "--values-file", "failures.txt"},
              "swarmbt robustness: failures.txt:3: failures 17 does not fit scenario thesis: robots must be at most "
              "the robot count (16), got 17\n");
  write("empty.txt", "# nothing\n\n");
  expectError({kTransport, "--axis", "loss", "--values-file", "empty.txt"}, "swarmbt robustness: empty.txt: no values\n");
  expectError({kTransport, "--axis", "loss", "--values-file", "none.txt"},
              "swarmbt robustness: cannot read none.txt: No such file or directory\n");
}

TEST_F(RobustnessCommand, TheValuesComeFromExactlyOneOption) {
  write("v.txt", "0\n");
  expectError({kTransport, "--axis", "loss"}, "swarmbt robustness: give the values with --values or --values-file\n");
  expectError({kTransport, "--axis", "loss", "--values", "0", "--values-file", "v.txt"},
              "swarmbt robustness: --values and --values-file exclude each other\n");
  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{
           {"robustness", "--axis", "loss", "--values", "0"},
           {"robustness", kTransport, "--values", "0"},
           {"robustness", kTransport, "--axis", "loss", "--values", "0", "--runs", "0"},
           {"robustness", kTransport, "--axis", "loss", "--values", "0", "--seed", "-1"},
           {"robustness", "missing.xml", "--axis", "loss", "--values", "0"},
           {"robustness", kTransport, "--axis", "loss", "--values", "0", "--scenario", "missing.xml"}}) {
    const Result r = run(bad);
    EXPECT_EQ(r.status, 1) << ::testing::PrintToString(bad);
    EXPECT_NE(r.err, "") << ::testing::PrintToString(bad);
  }
}

TEST_F(RobustnessCommand, TheRowsOfValueZeroAreSimulatesMeans) {
  const Result r = run({"robustness", kTransport, kExploration, "--axis", "loss", "--values", "0,0.5", "--runs", "3",
                        "--seed", "4", "--json", "--threads", "2"});
  ASSERT_EQ(r.status, 0) << r.err;
  const bt::Json doc = parse(r.out);
  ASSERT_EQ(doc["trees"].size(), 2u);
  for (std::size_t t = 0; t < 2; ++t) {
    const std::string tree = t == 0 ? kTransport : kExploration;
    const Result sim = run({"simulate", tree, "--runs", "3", "--seed", "4", "--json"});
    ASSERT_EQ(sim.status, 0) << sim.err;
    const bt::Json simulated = parse(sim.out);
    const bt::Json& point = doc["trees"][t]["points"][0];
    EXPECT_EQ(doc["trees"][t]["file"], tree);
    EXPECT_EQ(point["value"], 0);
    for (const char* key : {"delivered", "lifted", "normalised", "fitness"})
      EXPECT_EQ(point[key].dump(), simulated["mean"][key].dump()) << tree << " " << key;
    int all = 0;
    for (const bt::Json& run : simulated["runs"]) all += run["delivered"] == 3 ? 1 : 0;
    EXPECT_EQ(point["all_delivered"], all) << tree;
    // The error bars: the standard error of the runs' figures (sample standard deviation / √K).
    for (const char* key : {"delivered", "normalised"}) {
      std::vector<double> v;
      for (const bt::Json& run : simulated["runs"]) v.push_back(run[key].get<double>());
      const double n = static_cast<double>(v.size());
      double mean = 0, squares = 0;
      for (double x : v) mean += x / n;
      for (double x : v) squares += (x - mean) * (x - mean);
      EXPECT_NEAR(point[std::string(key) + "_se"].get<double>(), std::sqrt(squares / (n - 1) / n), 1e-12) << tree << key;
    }
  }
  EXPECT_GT(doc["trees"][0]["points"][0]["delivered"].get<double>(), 0) << "the reference controller delivers";
}

TEST_F(RobustnessCommand, JsonHasTheDocumentedShape) {
  const Result r = run({"robustness", kTransport, "--axis", "failures", "--values", "0,4,8", "--runs", "2", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "robustness: 6/6 runs\n");
  const bt::Json doc = parse(r.out);
  EXPECT_EQ(keys(doc), (std::vector<std::string>{"scenario", "axis", "unit", "runs", "seed", "trees"}));
  EXPECT_EQ(doc["scenario"], "thesis");
  EXPECT_EQ(doc["axis"], "failures");
  EXPECT_EQ(doc["unit"], "robots");
  EXPECT_EQ(doc["runs"], 2);
  EXPECT_EQ(doc["seed"], 1) << "the scenario's seed";
  ASSERT_EQ(doc["trees"].size(), 1u);
  EXPECT_EQ(keys(doc["trees"][0]), (std::vector<std::string>{"file", "points"}));
  const bt::Json& points = doc["trees"][0]["points"];
  ASSERT_EQ(points.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(keys(points[i]),
              (std::vector<std::string>{"value", "delivered", "delivered_se", "lifted", "normalised", "normalised_se",
                                        "fitness", "all_delivered"}));
    EXPECT_EQ(points[i]["value"], 4 * static_cast<int>(i));
    EXPECT_TRUE(points[i]["all_delivered"].is_number_integer());
    EXPECT_GE(points[i]["normalised"].get<double>(), 0);
    EXPECT_LE(points[i]["normalised"].get<double>(), 1);
  }
  EXPECT_EQ(r.out.back(), '\n');
  EXPECT_EQ(lines(r.out).size(), 1u) << "one line";
}

TEST_F(RobustnessCommand, TheTableHasOneAlignedRowPerTreeAndValue) {
  const Result r = run({"robustness", kTransport, kExploration, "--axis", "range", "--values", "0,0.05,0.1", "--runs",
                        "2", "--seed", "7"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> rows = lines(r.out);
  ASSERT_EQ(rows.size(), 2u + 6u) << r.out;
  EXPECT_EQ(rows[0], "robustness to range σ (m), scenario thesis: 2 runs per tree and value, seeds 7..8");
  const std::size_t width = kSource.size() + std::string("/examples/controllers/transport.xml").size();
  EXPECT_EQ(rows[1], "tree" + std::string(width - 4, ' ') +
                        "  range  delivered  ± se  lifted  normalised   ± se       F  all delivered");  // F: "-2.975"
  const std::vector<std::string> values = {"0", "0.05", "0.1"};
  for (std::size_t i = 0; i < 6; ++i) {
    const std::string& row = rows[2 + i];
    const std::string tree = i < 3 ? kTransport : kExploration;
    EXPECT_EQ(row.substr(0, tree.size()), tree) << row;
    EXPECT_EQ(row.size(), rows[1].size() - 2) << row;  // the header's two "±" are two bytes each
    EXPECT_EQ(row.substr(width + 2, 5), std::string(5 - values[i % 3].size(), ' ') + values[i % 3]) << row;
    EXPECT_EQ(row.substr(row.size() - 2), "/2") << row;
  }
}

TEST_F(RobustnessCommand, ErrorBarsNeedTwoRunsAndPngNeedsSvg) {
  Result r = run({"robustness", kTransport, "--axis", "loss", "--values", "0", "--runs", "1", "--json", "--svg", "one.svg"});
  ASSERT_EQ(r.status, 0) << r.err;
  const bt::Json point = parse(r.out)["trees"][0]["points"][0];
  EXPECT_TRUE(point["delivered_se"].is_null());
  EXPECT_TRUE(point["normalised_se"].is_null());
  EXPECT_EQ(slurp(work() / "one.svg").find("error-bars"), std::string::npos) << "one run has no spread to draw";
  r = run({"robustness", kTransport, "--axis", "loss", "--values", "0", "--runs", "1"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string row = lines(r.out).back();
  EXPECT_NE(row.find("  -  "), std::string::npos) << row;
  // Eight runs of the reference, which do not all deliver alike (seeds 1-8: 2.88 ± 0.12): bars in both panels.
  r = run({"robustness", kTransport, "--axis", "loss", "--values", "0", "--runs", "8", "--svg", "three.svg"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = slurp(work() / "three.svg");
  std::size_t bars = 0;
  for (std::size_t at = svg.find("class=\"error-bars\""); at != std::string::npos; at = svg.find("class=\"error-bars\"", at + 1))
    ++bars;
  EXPECT_EQ(bars, 2u) << svg;
  r = run({"robustness", kTransport, "--axis", "loss", "--values", "0", "--runs", "1", "--png"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--png requires --svg"), std::string::npos) << r.err;
}

// The points of a polyline.
std::size_t pointCount(const char* points) {
  std::istringstream in(points ? points : "");
  std::size_t n = 0;
  for (std::string p; in >> p;) ++n;
  return n;
}

TEST_F(RobustnessCommand, TheSvgHasOneCurvePerTreeInEachPanel) {
  const std::vector<std::string> args = {"robustness", kTransport, kExploration, "--axis", "miss", "--values",
                                         "0,0.1,0.2,0.4", "--runs", "2", "--svg", "plot.svg"};
  std::vector<std::string> one = args, two = args;
  one.insert(one.end(), {"--threads", "1"});
  two.insert(two.end(), {"--threads", "2"});
  two[10] = "plot2.svg";
  const Result a = run(one), b = run(two);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(a.out, b.out) << "results do not depend on --threads";
  const std::string svg = slurp(work() / "plot.svg");
  EXPECT_EQ(svg, slurp(work() / "plot2.svg")) << "the same input gives the same bytes";
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(work())) ++files;
  EXPECT_EQ(files, 2u) << "no temporary file left";

  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  const tinyxml2::XMLElement* root = doc.RootElement();
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->Name(), "svg");
  std::vector<std::string> panels;
  for (const auto* g = root->FirstChildElement("g"); g; g = g->NextSiblingElement("g")) {
    const std::string id = g->Attribute("id") ? g->Attribute("id") : "";
    if (id != "panel-delivered" && id != "panel-normalised") continue;
    panels.push_back(id);
    const tinyxml2::XMLElement* area = g->FirstChildElement("rect");
    ASSERT_NE(area, nullptr);
    EXPECT_STREQ(area->Attribute("class"), "plot-area");
    EXPECT_STREQ(area->Attribute("data-xmin"), "0");
    EXPECT_STREQ(area->Attribute("data-xmax"), "0.4");
    EXPECT_STREQ(area->Attribute("data-ymin"), "0");
    EXPECT_STREQ(area->Attribute("data-ymax"), id == "panel-delivered" ? "3" : "1");
    std::vector<std::string> trees;
    std::vector<const tinyxml2::XMLElement*> stack = {g};
    while (!stack.empty()) {
      const tinyxml2::XMLElement* e = stack.back();
      stack.pop_back();
      for (const auto* c = e->LastChildElement(); c; c = c->PreviousSiblingElement()) stack.push_back(c);
      if (std::string(e->Name()) == "polyline") {
        EXPECT_STREQ(e->Attribute("class"), "curve");
        trees.push_back(e->Attribute("data-tree") ? e->Attribute("data-tree") : "");
        EXPECT_EQ(pointCount(e->Attribute("points")), 4u);
      }
    }
    EXPECT_EQ(trees, (std::vector<std::string>{kTransport, kExploration})) << id;
  }
  EXPECT_EQ(panels, (std::vector<std::string>{"panel-delivered", "panel-normalised"}));
  EXPECT_NE(svg.find(">miss (probability)</text>"), std::string::npos) << "the axis label";
}

TEST_F(RobustnessCommand, IsListedInTheHelp) {
  const Result top = run({"--help"});
  EXPECT_EQ(top.status, 0);
  EXPECT_NE(top.out.find("robustness"), std::string::npos) << top.out;
  const Result help = run({"robustness", "--help"});
  EXPECT_EQ(help.status, 0);
  for (const char* option : {"--axis", "--values", "--values-file", "--scenario", "--runs", "--seed", "--threads",
                             "--json", "--svg", "--library"})
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
}

}  // namespace
}  // namespace swarmbt
