// viz/robustness_plot.h: the panels' ranges, the points' places, escaping and determinism.
#include "viz/robustness_plot.h"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <string>

namespace swarmbt::viz {
namespace {

RobustnessPlot twoTrees() {
  RobustnessPlot plot;
  plot.title = "Robustness to range";
  plot.axis_label = "range σ (m)";
  plot.loads = 3;
  plot.curves = {{"a.xml", {0, 0.05, 0.1, 0.3}, {3, 2.5, 1, 0}, {0.8, 0.7, 0.5, 0.3}},
                 {"b<&>.xml", {0, 0.05, 0.1, 0.3}, {1, 1, 0.5, 0}, {0.5, 0.5, 0.4, 0.3}}};
  return plot;
}

const tinyxml2::XMLElement* panel(const tinyxml2::XMLDocument& doc, const std::string& id) {
  for (const auto* g = doc.RootElement()->FirstChildElement("g"); g; g = g->NextSiblingElement("g"))
    if (g->Attribute("id") && id == g->Attribute("id")) return g;
  return nullptr;
}

TEST(RobustnessPlot, PanelsSpanZeroToARoundValueAndTheLoadCount) {
  const std::string svg = robustnessPlotSvg(twoTrees());
  EXPECT_EQ(svg, robustnessPlotSvg(twoTrees()));
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  for (const char* id : {"panel-delivered", "panel-normalised"}) {
    const tinyxml2::XMLElement* g = panel(doc, id);
    ASSERT_NE(g, nullptr) << id;
    const tinyxml2::XMLElement* area = g->FirstChildElement("rect");
    EXPECT_STREQ(area->Attribute("data-xmax"), "0.3");
    EXPECT_STREQ(area->Attribute("data-ymax"), std::string(id) == "panel-delivered" ? "3" : "1");
    int curves = 0;
    for (const auto* e = g->FirstChildElement("g")->NextSiblingElement("g"); e; e = e->NextSiblingElement("g"))
      for (const auto* c = e->FirstChildElement("polyline"); c; c = c->NextSiblingElement("polyline")) ++curves;
    EXPECT_EQ(curves, 2) << id;
  }
  // The first curve's first and last points: (0, 3) at the plot area's top left, (0.3, 0) at its bottom right.
  EXPECT_NE(svg.find("points=\"70,64 130,105.67 190,230.67 430,314\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("data-tree=\"b&lt;&amp;&gt;.xml\""), std::string::npos);
  EXPECT_NE(svg.find(">range σ (m)</text>"), std::string::npos);
}

TEST(RobustnessPlot, MoreDeliveriesThanLoadsRaiseTheTop) {
  RobustnessPlot plot = twoTrees();
  plot.curves[0].delivered = {7.2, 5, 3, 1};  // the continuous task: loads come back
  tinyxml2::XMLDocument doc;
  const std::string svg = robustnessPlotSvg(plot);
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_STREQ(panel(doc, "panel-delivered")->FirstChildElement("rect")->Attribute("data-ymax"), "8");
}

TEST(RobustnessPlot, OneValueAtZeroStillHasAnAxis) {
  RobustnessPlot plot;
  plot.loads = 3;
  plot.curves = {{"a.xml", {0}, {2}, {0.6}}};
  tinyxml2::XMLDocument doc;
  const std::string svg = robustnessPlotSvg(plot);
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_STREQ(panel(doc, "panel-normalised")->FirstChildElement("rect")->Attribute("data-xmax"), "1");
}

}  // namespace
}  // namespace swarmbt::viz
