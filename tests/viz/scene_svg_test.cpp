#include "viz/scene_svg.h"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "tests/viz/fixture_trace.h"
#include "tests/viz/test_util.h"
#include "viz/svg_text.h"

namespace swarmbt::viz {
namespace {

using testing::attribute;
using testing::firstTag;
using testing::firstText;
using testing::groupWithId;
using testing::tagWithId;

const std::string kData = std::string(SWARMBT_SOURCE_DIR) + "/tests/data/viz/";

Trace load(const std::string& text) {
  bt::Diagnostics diagnostics;
  auto trace = parseTrace(text, "t.trace", diagnostics);
  EXPECT_TRUE(trace.has_value()) << bt::formatAll(diagnostics);
  return trace ? *trace : Trace{};
}

Trace minimal() {
  bt::Diagnostics diagnostics;
  auto trace = readTrace(kData + "minimal.trace", diagnostics);
  EXPECT_TRUE(trace.has_value()) << bt::formatAll(diagnostics);
  return *trace;
}

TEST(SvgText, RoundsHalfUpAndPrintsTheShortestText) {
  EXPECT_EQ(formatNumber(1.005, 2), "1");  // 1.005 is 1.00499999... in binary
  EXPECT_EQ(formatNumber(2.5, 0), "3");
  EXPECT_EQ(formatNumber(-2.5, 0), "-2");  // half up, as JavaScript's Math.round
  EXPECT_EQ(formatNumber(-0.001, 2), "0");
  EXPECT_EQ(formatNumber(123.456, 2), "123.46");
  EXPECT_EQ(formatNumber(100, 2), "100");
  EXPECT_EQ(formatNumber(0.1 + 0.2, 3), "0.3");
  EXPECT_EQ(xmlEscape("a<b>&\"'"), "a&lt;b&gt;&amp;&quot;&#39;");
}

TEST(SceneSvg, LaysTheArenaOutToScale) {
  const Trace trace = minimal();
  const SceneLayout L = sceneLayout(trace.header);
  EXPECT_DOUBLE_EQ(L.scale_px_per_m, 100);
  EXPECT_DOUBLE_EQ(L.origin_x_px, 270);  // 20 px margin + 2.5 m
  EXPECT_DOUBLE_EQ(L.origin_y_px, 300);  // 30 px title band + 20 px margin + 2.5 m
  EXPECT_DOUBLE_EQ(L.xPx(1.0), 370);
  EXPECT_DOUBLE_EQ(L.yPx(1.0), 200);  // +Y is up
  EXPECT_DOUBLE_EQ(L.xPx(0.12345), 282.3);  // rounded to mm first, as the page stores it

  const std::string svg = sceneSvg(trace, 0, true);
  const std::string walls = tagWithId(svg, "walls");
  EXPECT_EQ(attribute(walls, "x"), "20");
  EXPECT_EQ(attribute(walls, "y"), "50");
  EXPECT_EQ(attribute(walls, "width"), "500");
  EXPECT_EQ(attribute(walls, "height"), "500");
  const std::string markers = groupWithId(svg, "nest-markers");
  EXPECT_NE(markers.find("<rect x=\"515\" y=\"495\" width=\"10\" height=\"10\"/>"), std::string::npos) << markers;
  EXPECT_NE(markers.find("<rect x=\"515\" y=\"95\" width=\"10\" height=\"10\"/>"), std::string::npos) << markers;
  const std::string nest = groupWithId(svg, "nest");
  EXPECT_NE(nest.find("<circle cx=\"520\" cy=\"300\" r=\"100\"/>"), std::string::npos) << nest;
  EXPECT_EQ(attribute(tagWithId(svg, "nest"), "clip-path"), "url(#arena-clip)");

  // A 10 m arena is drawn at 60 px per metre.
  TraceHeader big = trace.header;
  big.xmin_m = -5;
  big.xmax_m = 5;
  EXPECT_DOUBLE_EQ(sceneLayout(big).scale_px_per_m, 60);
}

TEST(SceneSvg, DrawsRobotsWithPositionHeadingPlatformAndGroup) {
  const Trace trace = minimal();
  const std::string s0 = sceneSvg(trace, 0, true);
  std::string r0 = groupWithId(s0, "robot-0");
  EXPECT_EQ(attribute(firstTag(r0, "g"), "transform"), "translate(320 175)");
  EXPECT_EQ(attribute(firstTag(r0, "line"), "transform"), "rotate(-17.19)");  // 0.3 rad anticlockwise
  EXPECT_EQ(attribute(firstTag(r0, "circle"), "r"), "12.5");                    // 0.125 m
  EXPECT_EQ(attribute(firstTag(r0, "circle"), "fill"), "#ffffff");
  EXPECT_EQ(attribute(firstTag(r0, "circle"), "stroke"), "#555555");
  EXPECT_EQ(firstText(r0, "text"), "");
  EXPECT_EQ(attribute(firstTag(groupWithId(s0, "robot-1"), "g"), "transform"), "translate(370 375)");
  EXPECT_EQ(attribute(firstTag(groupWithId(s0, "robot-1"), "line"), "transform"), "rotate(-171.89)");

  const std::string s1 = sceneSvg(trace, 1, true);
  r0 = groupWithId(s1, "robot-0");  // platform up, group 1
  EXPECT_EQ(attribute(firstTag(r0, "g"), "transform"), "translate(322 175)");
  EXPECT_EQ(attribute(firstTag(r0, "line"), "transform"), "rotate(0)");
  EXPECT_EQ(attribute(firstTag(r0, "circle"), "fill"), "#1f77b4");
  EXPECT_EQ(attribute(firstTag(r0, "circle"), "stroke"), "#1f77b4");
  EXPECT_EQ(firstText(r0, "text"), "1");
  EXPECT_EQ(attribute(firstTag(r0, "text"), "fill"), "#ffffff");
  const std::string r1 = groupWithId(s1, "robot-1");  // platform down, group 1
  EXPECT_EQ(attribute(firstTag(r1, "circle"), "fill"), "#ffffff");
  EXPECT_EQ(attribute(firstTag(r1, "circle"), "stroke"), "#1f77b4");
  EXPECT_EQ(firstText(r1, "text"), "1");
  EXPECT_EQ(attribute(firstTag(r1, "text"), "fill"), "#000000");
  EXPECT_EQ(firstText(s1, "text id=\"time\""), "t = 0.2 s (control)");
  EXPECT_EQ(firstText(s0, "text id=\"time\""), "t = 0.1 s (explore)");
}

TEST(SceneSvg, DrawsLoadsWithOutlineLiftingPointsAndState) {
  const Trace trace = minimal();
  const std::string s1 = sceneSvg(trace, 1, true);
  const std::size_t at = s1.find("<g id=\"load-1\"");
  ASSERT_NE(at, std::string::npos);
  const std::string load1 = s1.substr(at, s1.find("</text></g>", at) - at);
  EXPECT_EQ(attribute(firstTag(load1, "g"), "transform"), "translate(122 299)");
  EXPECT_EQ(attribute(firstTag(load1, "g"), "opacity"), "1");
  EXPECT_EQ(attribute(firstTag(load1.substr(1), "g"), "transform"), "rotate(-90.01)");  // 1.571 rad
  const std::string polygon = firstTag(load1, "polygon");
  EXPECT_EQ(attribute(polygon, "points"), "-40,10 40,10 40,-10 -40,-10");
  EXPECT_EQ(attribute(polygon, "stroke"), "#1f77b4");
  EXPECT_EQ(attribute(polygon, "fill-opacity"), "0.6");  // carried
  EXPECT_EQ(attribute(polygon, "stroke-dasharray"), "none");
  EXPECT_NE(load1.find("<circle cx=\"-32.5\" cy=\"0\" r=\"3\""), std::string::npos) << load1;
  EXPECT_NE(load1.find("<circle cx=\"32.5\" cy=\"0\" r=\"3\""), std::string::npos) << load1;
  const std::string s0 = sceneSvg(trace, 0, true);
  EXPECT_EQ(attribute(firstTag(s0.substr(s0.find("<g id=\"load-1\"")), "polygon"), "fill-opacity"), "0.25");  // resting

  const Trace fixture = load(testing::fixtureTrace());
  const std::string delivered = groupWithId(sceneSvg(fixture, stepAt(fixture, 8.0), true), "load-1");
  EXPECT_EQ(attribute(firstTag(delivered, "g"), "opacity"), "0.5");
  EXPECT_EQ(attribute(firstTag(delivered, "polygon"), "fill-opacity"), "0");
  EXPECT_EQ(attribute(firstTag(delivered, "polygon"), "stroke-dasharray"), "5 3");
  EXPECT_EQ(attribute(firstTag(groupWithId(sceneSvg(fixture, 0, true), "load-2"), "polygon"), "stroke"), "#ff7f0e");
}

TEST(SceneSvg, DrawsAFrameLoadAsOnePolygonWithAHole) {
  // Around the outline, across to the hole, round it the other way, back: filled even-odd.
  Trace trace = minimal();
  trace.header.loads[0].outline = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  trace.header.loads[0].hole = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  const std::string polygon = firstTag(groupWithId(sceneSvg(trace, 0, true), "load-1"), "polygon");
  EXPECT_EQ(attribute(polygon, "points"), "-100,100 100,100 100,-100 -100,-100 -100,100 -50,50 -50,-50 50,-50 50,50 -50,50");
  EXPECT_EQ(attribute(polygon, "fill-rule"), "evenodd");
  EXPECT_EQ(attribute(firstTag(groupWithId(sceneSvg(minimal(), 0, true), "load-1"), "polygon"), "fill-rule"), "");
}

TEST(SceneSvg, HasTitleLegendAndSummaryAndIsWellFormed) {
  Trace trace = minimal();
  trace.header.scenario = "a<b & \"c\"";
  const std::string svg = sceneSvg(trace, 1, true);
  EXPECT_EQ(svg.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg id=\"scene\" xmlns=\"http://www.w3.org/2000/svg\"", 0),
            0u);
  EXPECT_NE(svg.find(">a&lt;b &amp; &quot;c&quot;, seed 1</text>"), std::string::npos);
  for (const char* entry : {"robot, platform down, no group", "robot in group 1, platform up", "load, resting",
                            "load, carried", "load, delivered", "lifting point (enlarged)", "nest marker",
                            "nest region (r_nest = 1 m)", ">1 m<", "fitness -1.25 (normalised -0.083)",
                            "loads lifted 1, delivered 0"})
    EXPECT_NE(svg.find(entry), std::string::npos) << entry;
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  EXPECT_STREQ(doc.RootElement()->Name(), "svg");

  const std::string inline_svg = sceneSvg(trace, 0, false);
  EXPECT_EQ(inline_svg.rfind("<svg id=\"scene\" width=", 0), 0u);
  EXPECT_EQ(inline_svg.find("xmlns"), std::string::npos);
}

// A failed robot is grey, with a white label, whatever its platform; the legend shows that look
// only for a trace that lists failures. The continuous task's time line counts the deliveries.
TEST(SceneSvg, DrawsFailedRobotsAndCountsDeliveries) {
  Trace trace = minimal();
  EXPECT_EQ(sceneSvg(trace, 1, true).find("robot, failed"), std::string::npos);
  trace.steps[1].lists_failed = true;
  trace.steps[1].robots[0].failed = true;  // platform up, group 1
  trace.steps[1].robots[1].failed = true;  // platform down, group 1
  const std::string svg = sceneSvg(trace, 1, true);
  for (const char* id : {"robot-0", "robot-1"}) {
    const std::string r = groupWithId(svg, id);
    EXPECT_EQ(attribute(firstTag(r, "circle"), "fill"), "#9e9e9e") << id;
    EXPECT_EQ(attribute(firstTag(r, "circle"), "stroke"), "#1f77b4") << id;
    EXPECT_EQ(attribute(firstTag(r, "text"), "fill"), "#ffffff") << id;
    EXPECT_EQ(firstText(r, "text"), "1") << id;
  }
  EXPECT_NE(svg.find(">robot, failed</text>"), std::string::npos);
  EXPECT_EQ(firstText(svg, "text id=\"time\""), "t = 0.2 s (control)");

  trace.header.continuous = true;
  trace.steps[1].loads[0].deliveries = 1;
  EXPECT_EQ(firstText(sceneSvg(trace, 1, true), "text id=\"time\""), "t = 0.2 s (control), 1 delivery");
  trace.steps[1].loads[0].deliveries = 4;
  EXPECT_EQ(firstText(sceneSvg(trace, 1, true), "text id=\"time\""), "t = 0.2 s (control), 4 deliveries");
  EXPECT_EQ(firstText(sceneSvg(trace, 0, true), "text id=\"time\""), "t = 0.1 s (explore), 0 deliveries");
  trace.summary->deliveries = 4;
  EXPECT_NE(sceneSvg(trace, 1, true).find("loads lifted 1, delivered 0, deliveries 4</text>"), std::string::npos);
}

TEST(SceneSvg, StatusLineCountsRobotsLoadsAndSeconds) {
  EXPECT_EQ(statusLine(minimal()), "2 robots, 1 load, 0.2 s");
  EXPECT_EQ(statusLine(load(testing::fixtureTrace({.robots = 16, .loads = 3, .duration_s = 130, .t_explore_s = 10}))),
            "16 robots, 3 loads, 130.0 s");
  EXPECT_EQ(groupColour(0), "#555555");
  EXPECT_EQ(groupColour(1), "#1f77b4");
  EXPECT_EQ(groupColour(10), "#1f77b4");  // the palette repeats after nine
}

}  // namespace
}  // namespace swarmbt::viz
