#include "viz/replay.h"

#include <gtest/gtest.h>

#include "bt/json.h"
#include "tests/viz/fixture_trace.h"
#include "tests/viz/test_util.h"
#include "viz/scene_svg.h"
#include "viz/svg_text.h"

namespace swarmbt::viz {
namespace {

Trace load(const testing::FixtureSpec& spec = {}) {
  bt::Diagnostics diagnostics;
  auto trace = parseTrace(testing::fixtureTrace(spec), "t.trace", diagnostics);
  EXPECT_TRUE(trace.has_value()) << bt::formatAll(diagnostics);
  return trace ? *trace : Trace{};
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

/// The JSON the page's script reads.
bt::Json embeddedData(const std::string& html) {
  const std::string open = "<script id=\"trace-data\" type=\"application/json\">";
  const std::size_t from = html.find(open) + open.size();
  const std::string json = html.substr(from, html.find("</script>", from) - from);
  std::string error;
  bt::Json data = bt::parseJson(json, &error);
  EXPECT_FALSE(data.is_discarded()) << error;
  return data.is_discarded() ? bt::Json{} : data;
}

TEST(ReplayPage, IsOneSelfContainedFile) {
  const std::string html = replayHtml(load(), "run.trace");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("http"), std::string::npos) << "no network address may appear in the page";
  EXPECT_EQ(html.find(" src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
  EXPECT_EQ(html.find("{{"), std::string::npos) << "every placeholder is filled";
  EXPECT_NE(html.find("<title>swarmbt replay: run.trace</title>"), std::string::npos);
  EXPECT_NE(html.find("<div id=\"info\">scenario fixture, seed 7, control period 0.1 s, exploration 1 s + controller 9 s; "
                      "fitness 0.8 (normalised 0.467), lifted 1, delivered 1</div>"),
            std::string::npos);
  EXPECT_NE(html.find("<input id=\"slider\" type=\"range\" min=\"0\" max=\"99\""), std::string::npos);
  for (const char* speed : {">1x<", ">2x<", ">4x<", ">8x<", ">16x<", ">32x<"}) EXPECT_NE(html.find(speed), std::string::npos);
  EXPECT_NE(html.find("<button id=\"play\""), std::string::npos);
}

TEST(ReplayPage, DrawsTheFirstFrameAsTheSnapshotDoes) {
  const Trace trace = load();
  const std::string html = replayHtml(trace, "run.trace");
  EXPECT_NE(html.find(sceneSvg(trace, 0, false)), std::string::npos);
}

TEST(ReplayPage, EmbedsTheTraceRoundedToMillimetres) {
  const Trace trace = load();
  const bt::Json data = embeddedData(replayHtml(trace, "run.trace"));
  EXPECT_EQ(data.at("status").get<std::string>(), "4 robots, 2 loads, 10.0 s");
  EXPECT_EQ(data.at("robots").get<double>(), 4);
  ASSERT_EQ(data.at("loadIds").size(), 2u);
  EXPECT_EQ(data.at("loadIds")[1].get<double>(), 2);
  EXPECT_EQ(data.at("scale").get<double>(), 100);
  EXPECT_EQ(data.at("ox").get<double>(), 270);
  EXPECT_EQ(data.at("oy").get<double>(), 300);
  EXPECT_EQ(data.at("palette").size(), kGroupPalette.size());
  const auto& t = data.at("t");
  const auto& control = data.at("control");
  const auto& R = data.at("R");
  const auto& L = data.at("L");
  ASSERT_EQ(t.size(), trace.steps.size());
  ASSERT_EQ(control.size(), trace.steps.size());
  ASSERT_EQ(R.size(), trace.steps.size());
  ASSERT_EQ(L.size(), trace.steps.size());
  for (std::size_t k = 0; k < trace.steps.size(); ++k) {
    const TraceStep& s = trace.steps[k];
    EXPECT_EQ(t[k].get<double>(), s.t_s);
    EXPECT_EQ(control[k].get<double>(), s.control ? 1 : 0);
    ASSERT_EQ(R[k].size(), 5 * s.robots.size());
    for (std::size_t i = 0; i < s.robots.size(); ++i) {
      EXPECT_EQ(R[k][5 * i].get<double>(), roundTo(s.robots[i].x_m, 3));
      EXPECT_EQ(R[k][5 * i + 1].get<double>(), roundTo(s.robots[i].y_m, 3));
      EXPECT_EQ(R[k][5 * i + 2].get<double>(), roundTo(s.robots[i].heading_rad, 3));
      EXPECT_EQ(R[k][5 * i + 3].get<double>(), s.robots[i].platform);
      EXPECT_EQ(R[k][5 * i + 4].get<double>(), s.robots[i].group);
    }
    ASSERT_EQ(L[k].size(), 4 * s.loads.size());
    for (std::size_t j = 0; j < s.loads.size(); ++j) {
      EXPECT_EQ(L[k][4 * j].get<double>(), roundTo(s.loads[j].x_m, 3));
      EXPECT_EQ(L[k][4 * j + 2].get<double>(), roundTo(s.loads[j].angle_rad, 3));
      EXPECT_EQ(L[k][4 * j + 3].get<double>(), static_cast<int>(s.loads[j].state));
    }
  }
}

// The page gets the failed robots of each step (D.F) only from a trace that lists failures,
// and the deliveries so far (D.N) only in the continuous task.
TEST(ReplayPage, EmbedsFailedRobotsAndDeliveriesOnlyWhenTheTraceHasThem) {
  Trace trace = load();
  const bt::Json plain = embeddedData(replayHtml(trace, "run.trace"));
  EXPECT_FALSE(plain.contains("F"));
  EXPECT_FALSE(plain.contains("N"));
  EXPECT_FALSE(plain.contains("failedFill"));
  for (TraceStep& step : trace.steps) step.lists_failed = true;
  trace.steps[50].robots[1].failed = trace.steps[50].robots[3].failed = true;
  trace.header.continuous = true;
  trace.steps[50].loads[0].deliveries = 2;
  trace.steps[50].loads[1].deliveries = 1;
  const bt::Json data = embeddedData(replayHtml(trace, "run.trace"));
  ASSERT_TRUE(data.contains("F") && data.contains("N"));
  EXPECT_EQ(data["failedFill"], "#9e9e9e");
  ASSERT_EQ(data["F"].size(), trace.steps.size());
  EXPECT_EQ(data["F"][50], bt::Json::parse("[1,3]"));
  EXPECT_EQ(data["F"][49], bt::Json::array());
  EXPECT_EQ(data["N"][50], 3);
  EXPECT_EQ(data["N"][49], 0);
}

TEST(ReplayPage, EmbedsTheLayoutExactly) {
  // An arena of 7.1234 m: 84.23... px per metre and an origin with many decimals; the page must
  // compute its pixels from the very same numbers as sceneSvg().
  Trace trace = load();
  trace.header.xmin_m = -3.6234;
  trace.header.xmax_m = 3.5;
  const SceneLayout L = sceneLayout(trace.header);
  ASSERT_NE(roundTo(L.scale_px_per_m, 2), L.scale_px_per_m);
  const bt::Json data = embeddedData(replayHtml(trace, "run.trace"));
  EXPECT_EQ(data.at("scale").get<double>(), L.scale_px_per_m);
  EXPECT_EQ(data.at("ox").get<double>(), L.origin_x_px);
  EXPECT_EQ(data.at("oy").get<double>(), L.origin_y_px);
}

TEST(ReplayPage, AThesisLengthRunOfSixteenRobotsIsSmallEnoughToMail) {
  const Trace trace = load({.robots = 16, .loads = 3, .duration_s = 130, .t_explore_s = 10});
  ASSERT_EQ(trace.steps.size(), 1300u);
  const std::string html = replayHtml(trace, "run.trace");
  ::testing::Test::RecordProperty("replay_bytes", static_cast<int>(html.size()));
  EXPECT_LT(html.size(), 1'500'000u) << "the issue asks for well under 5 MB";
}

TEST(ReplayPage, ALongRunOfAThousandRobotsKeepsEveryFourthStepAndTheLast) {
  Trace trace;
  trace.header.robots = 1024;
  trace.steps.resize(1300);
  for (std::size_t k = 0; k < trace.steps.size(); ++k) trace.steps[k].t_s = 0.1 * static_cast<double>(k + 1);
  const std::vector<std::size_t> kept = replaySteps(trace);
  ASSERT_EQ(kept.size(), 326u);  // stride 3 would keep 434 x 1024 > kReplayMaxRobotSteps
  EXPECT_LE(kept.size() * 1024, kReplayMaxRobotSteps);
  for (std::size_t f = 0; f + 1 < kept.size(); ++f) EXPECT_EQ(kept[f], 4 * f);
  EXPECT_EQ(kept.back(), 1299u);
  // Sixteen robots keep every step (the page is the same as before issue 14).
  trace.header.robots = 16;
  EXPECT_EQ(replaySteps(trace).size(), 1300u);
  // The page embeds the kept steps and says so.
  Trace small = load({.robots = 4, .loads = 2, .duration_s = 130, .t_explore_s = 10});
  small.header.robots = 400;
  for (TraceStep& step : small.steps) step.robots.resize(400, step.robots[0]);
  const std::string html = replayHtml(small, "big");
  const bt::Json data = embeddedData(html);
  ASSERT_EQ(data["t"].size(), 651u);  // 1300 x 400 > 400,000: every second step and the last
  EXPECT_EQ(data["t"][1].get<double>(), 0.3);
  EXPECT_EQ(data["t"][650].get<double>(), 130.0);
  EXPECT_EQ(data["R"][1].size(), 5u * 400u);
  EXPECT_NE(html.find("651 of the 1300 steps shown"), std::string::npos);
  EXPECT_NE(html.find("max=\"650\""), std::string::npos);
}

TEST(ReplayPage, ScenarioNamesCannotBreakOutOfTheScript) {
  Trace trace = load();
  trace.header.scenario = "</script><script>alert(1)</script>{{DATA}}";
  const std::string html = replayHtml(trace, "<b>");
  EXPECT_EQ(count(html, "</script>"), 2u);  // the data element and the program
  EXPECT_EQ(count(html, "<script"), 2u);
  EXPECT_NE(html.find("<title>swarmbt replay: &lt;b&gt;</title>"), std::string::npos);
  EXPECT_EQ(count(html, "\"R\":["), 1u);  // the data went in once, where it belongs
}

TEST(ReplayPage, WritesTheFileAndReportsFailures) {
  testing::TempDir dir("replay");
  std::string error;
  ASSERT_TRUE(writeReplay(load(), dir.file("run.html"), &error)) << error;
  const std::string html = testing::readText(dir.file("run.html"));
  EXPECT_EQ(html, replayHtml(load(), "run.html"));
  EXPECT_FALSE(writeReplay(load(), dir.file("missing/run.html"), &error));
  EXPECT_EQ(error, "No such file or directory");
  EXPECT_FALSE(writeReplay(Trace{}, dir.file("empty.html"), &error));
  EXPECT_EQ(error, "the trace has no steps to show");
}

}  // namespace
}  // namespace swarmbt::viz
