// Scenario files: the shipped examples, the built-in default, round trips and error texts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bt/file_io.h"
#include "sim/load_geometry.h"
#include "sim/scenario.h"

namespace swarmbt::sim {
namespace {

const std::string kSource = SWARMBT_SOURCE_DIR;

void expectSame(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.arena_width_m, b.arena_width_m);
  EXPECT_EQ(a.arena_height_m, b.arena_height_m);
  ASSERT_EQ(a.nest_markers.size(), b.nest_markers.size());
  for (std::size_t k = 0; k < a.nest_markers.size(); ++k) EXPECT_EQ(a.nest_markers[k], b.nest_markers[k]);
  EXPECT_EQ(a.nest_radius_m, b.nest_radius_m);
  ASSERT_EQ(a.loads.size(), b.loads.size());
  for (std::size_t k = 0; k < a.loads.size(); ++k) {
    EXPECT_EQ(a.loads[k].porters, b.loads[k].porters);
    EXPECT_EQ(a.loads[k].x_m, b.loads[k].x_m);
    EXPECT_EQ(a.loads[k].y_m, b.loads[k].y_m);
    EXPECT_EQ(a.loads[k].angle_rad, b.loads[k].angle_rad);
  }
  EXPECT_EQ(a.robots, b.robots);
  EXPECT_EQ(a.flood_all_loads, b.flood_all_loads);
  EXPECT_EQ(a.direct_free_robots, b.direct_free_robots);
  EXPECT_EQ(a.start.xmin_m, b.start.xmin_m);
  EXPECT_EQ(a.start.xmax_m, b.start.xmax_m);
  EXPECT_EQ(a.start.ymin_m, b.start.ymin_m);
  EXPECT_EQ(a.start.ymax_m, b.start.ymax_m);
  EXPECT_EQ(a.t_explore_s, b.t_explore_s);
  EXPECT_EQ(a.t_sim_s, b.t_sim_s);
  EXPECT_EQ(a.seed, b.seed);
}

std::string errorsOf(const std::string& file) {
  bt::Diagnostics d;
  EXPECT_FALSE(readScenarioFile(kSource + "/tests/data/sim/" + file, d).has_value());
  std::string out;
  for (auto& x : d) {
    x.file = file;  // independent of the checkout's path
    out += x.format() + "\n";
  }
  return out;
}

TEST(Scenario, TheThesisScenario) {
  const Scenario s = thesisScenario();
  EXPECT_EQ(s.name, "thesis");
  EXPECT_EQ(s.robots, 16);
  ASSERT_EQ(s.loads.size(), 3u);
  for (const LoadSpec& l : s.loads) {
    EXPECT_EQ(l.porters, 2);
    EXPECT_EQ(l.x_m, -1.5);
  }
  EXPECT_EQ(s.loads[0].y_m, -1.5);
  EXPECT_EQ(s.loads[1].y_m, 0.0);
  EXPECT_EQ(s.loads[2].y_m, 1.5);
  ASSERT_EQ(s.nest_markers.size(), 5u);
  EXPECT_EQ(s.nest_markers[0], (bt::Vec2{2.5, -2.0}));
  EXPECT_EQ(s.nest_markers[4], (bt::Vec2{2.5, 2.0}));
  EXPECT_EQ(s.exploreSteps(), 100);
  EXPECT_EQ(s.controlSteps(), 1200);
  bt::Diagnostics d;
  EXPECT_TRUE(checkScenario(s, d));
  EXPECT_TRUE(d.empty());
}

TEST(Scenario, ShippedThesisFileIsTheDefault) {
  bt::Diagnostics d;
  const auto s = readScenarioFile(kSource + "/examples/scenarios/thesis.xml", d);
  ASSERT_TRUE(s) << bt::formatAll(d);
  expectSame(*s, thesisScenario());
}

TEST(Scenario, ShippedExamplesAreValid) {
  for (const char* name : {"mixed.xml", "one_load.xml", "big.xml"}) {
    bt::Diagnostics d;
    const auto s = readScenarioFile(kSource + "/examples/scenarios/" + name, d);
    ASSERT_TRUE(s) << name << ": " << bt::formatAll(d);
  }
  bt::Diagnostics d;
  const auto mixed = readScenarioFile(kSource + "/examples/scenarios/mixed.xml", d);
  ASSERT_EQ(mixed->loads.size(), 2u);
  EXPECT_EQ(mixed->loads[0].porters, 3);
  EXPECT_EQ(mixed->loads[1].porters, 4);
  EXPECT_EQ(mixed->nest_markers.size(), 5u);  // the default nest
  EXPECT_FALSE(mixed->floods(3));
  EXPECT_FALSE(mixed->floods(4));
  const auto big = readScenarioFile(kSource + "/examples/scenarios/big.xml", d);
  ASSERT_EQ(big->loads.size(), 2u);
  EXPECT_EQ(big->loads[0].porters, 6);
  EXPECT_EQ(big->loads[1].porters, 8);
  EXPECT_TRUE(big->floods(6));
  EXPECT_FALSE(big->flood_all_loads);
}

TEST(Scenario, WriteThenReadGivesTheSameScenario) {
  Scenario s = thesisScenario();
  s.name = "round \"trip\" <&>";
  s.loads = {{3, -1.0, 1.0, 0.25}, {4, -1.0, -1.1, -0.1}, {2, 0.3, 0.0, 1.5707963267948966}};
  s.nest_markers = {{2.5, 0.5}, {0.0, 2.5}};
  s.nest_radius_m = 0.75;
  s.robots = 12;
  s.start = {1.0, 2.0, -2.0, 2.0};
  s.t_explore_s = 0.0;
  s.t_sim_s = 30.5;
  s.seed = 99;
  bt::Diagnostics d;
  const auto back = readScenarioText(writeScenarioText(s), "memory", d);
  ASSERT_TRUE(back) << bt::formatAll(d);
  expectSame(*back, s);
  EXPECT_EQ(writeScenarioText(s).find("Agreement"), std::string::npos);  // the default is not written
  s.flood_all_loads = true;
  s.loads.push_back({7, 0.6, -1.4, 0.0});
  s.arena_width_m = 6.0;
  const auto flooded = readScenarioText(writeScenarioText(s), "memory", d);
  ASSERT_TRUE(flooded) << bt::formatAll(d);
  expectSame(*flooded, s);
  EXPECT_TRUE(flooded->floods(2));
}

TEST(Scenario, AgreementElement) {
  bt::Diagnostics d;
  const auto all = readScenarioText(
      "<Scenario><Agreement flooding=\"all\"/><Load porters=\"2\" x=\"0\" y=\"0\"/></Scenario>", "a.xml", d);
  ASSERT_TRUE(all) << bt::formatAll(d);
  EXPECT_TRUE(all->flood_all_loads);
  const auto large = readScenarioText(
      "<Scenario><Agreement flooding=\"large\"/><Load porters=\"2\" x=\"0\" y=\"0\"/></Scenario>", "a.xml", d);
  ASSERT_TRUE(large) << bt::formatAll(d);
  EXPECT_FALSE(large->flood_all_loads);
  EXPECT_FALSE(large->floods(4));
  EXPECT_TRUE(large->floods(5));
  EXPECT_FALSE(readScenarioText("<Scenario>\n<Agreement flooding=\"some\"/>\n<Agreement/><Load porters=\"2\" x=\"0\" "
                                "y=\"0\"/></Scenario>",
                                "a.xml", d));
  EXPECT_EQ(bt::formatAll(d),
            "a.xml:2: /Scenario/Agreement: flooding must be \"large\" or \"all\", got \"some\"\n"
            "a.xml:3: /Scenario/Agreement: <Agreement> may appear only once\n");
  d.clear();
  EXPECT_FALSE(readScenarioText("<Scenario><Agreement hops=\"2\"/><Load porters=\"2\" x=\"0\" y=\"0\"/></Scenario>",
                                "a.xml", d));
  EXPECT_EQ(bt::formatAll(d),
            "a.xml:1: /Scenario/Agreement: unknown attribute hops (expected flooding)\n"
            "a.xml:1: /Scenario/Agreement: missing attribute flooding\n");
}

TEST(Scenario, ErrorsNameFileLineAndElement) {
  EXPECT_EQ(errorsOf("bad_porters.xml"),
            "bad_porters.xml:3: /Scenario/Load[2]: x must be a number, got \"zero\"\n");
  EXPECT_EQ(errorsOf("unknown_parts.xml"),
            "unknown_parts.xml:1: /Scenario: unknown attribute seeds (expected name, seed)\n"
            "unknown_parts.xml:2: /Scenario/Arena: unknown attribute hieght (expected width, height)\n"
            "unknown_parts.xml:3: /Scenario/Robot: unknown element <Robot> (expected <Arena>, <Nest>, <Robots>, "
            "<Times>, <Agreement>, <Physics>, <Model>, <Noise>, <Failures>, <Task>, <Load>, <LoadGrid> or <LoadScatter>)\n");
}

TEST(Scenario, ReadingAndCheckingProblemsComeAtOnce) {
  // Once two passes (issue 30 item 7): the reading problems, then, with those fixed, the
  // checks'. A check leaves alone what depends on an element that did not read: Load[1]'s x
  // and the times are not the file's, so no overlap of Load[1] and no time range is reported.
  bt::Diagnostics d;
  EXPECT_FALSE(readScenarioText("<Scenario>\n<Times explore=\"x\"/>\n"
                                "<Robots count=\"40\" xmin=\"0\" xmax=\"0.5\" ymin=\"0\" ymax=\"0.5\"/>\n"
                                "<Load porters=\"2\" x=\"zero\" y=\"0\"/>\n<Load porters=\"2\" x=\"0\" y=\"0\"/>\n"
                                "<Load porters=\"2\" x=\"0.1\" y=\"0\"/>\n</Scenario>\n",
                                "p.xml", d));
  EXPECT_EQ(bt::formatAll(d),
            "p.xml:2: /Scenario/Times: explore must be a number, got \"x\"\n"
            "p.xml:4: /Scenario/Load[1]: x must be a number, got \"zero\"\n"
            "p.xml:3: /Scenario/Robots: the start region is too small for 40 robots (it needs 0.15 m2 per robot)\n"
            "p.xml:6: /Scenario/Load[3]: the load overlaps load 2\n");
  // An arena that did not read leaves every check of what lies inside it alone.
  d.clear();
  EXPECT_FALSE(readScenarioText("<Scenario>\n<Arena width=\"wide\" height=\"20\"/>\n"
                                "<Load porters=\"2\" x=\"8\" y=\"0\"/>\n</Scenario>\n",
                                "a.xml", d));
  EXPECT_EQ(bt::formatAll(d), "a.xml:2: /Scenario/Arena: width must be a number, got \"wide\"\n");
}

TEST(Scenario, TextAndChildrenWhereNoneAreDefinedAreErrors) {
  bt::Diagnostics d;
  EXPECT_FALSE(readScenarioText("<Scenario>\n"
                                "<Noise loss=\"0.1\"><Failures robots=\"2\"/></Noise>\n"
                                "<Times>explore=0</Times>\n"
                                "<Load porters=\"2\" x=\"0\" y=\"0\">\n  <Load porters=\"2\" x=\"1\" y=\"0\"/>\n</Load>\n"
                                "<Nest>east<Marker x=\"2.5\" y=\"0\"><!-- fine --><Marker x=\"2.5\" y=\"1\"/></Marker></Nest>\n"
                                "stray\n"
                                "</Scenario>",
                                "c.xml", d));
  EXPECT_EQ(bt::formatAll(d),
            "c.xml:8: /Scenario: <Scenario> takes no text, got \"stray\"\n"
            "c.xml:2: /Scenario/Noise/Failures: <Noise> takes no child elements, got <Failures>\n"
            "c.xml:3: /Scenario/Times: <Times> takes no text, got \"explore=0\"\n"
            "c.xml:5: /Scenario/Load[1]/Load: <Load> takes no child elements, got <Load>\n"
            "c.xml:7: /Scenario/Nest: <Nest> takes no text, got \"east\"\n"
            "c.xml:7: /Scenario/Nest/Marker[1]/Marker: <Marker> takes no child elements, got <Marker>\n");
  // Comments and white space are fine anywhere.
  d.clear();
  EXPECT_TRUE(readScenarioText("<Scenario>\n  <!-- a load -->\n  <Load porters=\"2\" x=\"0\" y=\"0\"> <!-- here --> </Load>\n</Scenario>",
                               "ok.xml", d))
      << bt::formatAll(d);
}

TEST(Scenario, GeometryErrors) {
  bt::Diagnostics d;
  const auto s = readScenarioText(
      "<Scenario><Load porters=\"9\" x=\"0\" y=\"0\"/><Load porters=\"1\" x=\"0\" y=\"0\"/></Scenario>", "p.xml", d);
  EXPECT_FALSE(s);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].format(), "p.xml:1: /Scenario/Load[1]: porters must be 2 to 8, got 9");
  EXPECT_EQ(d[1].format(), "p.xml:1: /Scenario/Load[2]: porters must be 2 to 8, got 1");
  EXPECT_EQ(errorsOf("overlapping_loads.xml"),
            "overlapping_loads.xml:4: /Scenario/Load[2]: the load overlaps load 1\n"
            "overlapping_loads.xml:5: /Scenario/Load[3]: the load does not fit inside the arena at this pose\n");
  EXPECT_EQ(errorsOf("crowded.xml"),
            "crowded.xml:2: /Scenario/Robots: the start region is too small for 40 robots (it needs 0.15 m2 per "
            "robot)\n"
            "crowded.xml:3: /Scenario/Times: explore must be between 0 and 100000 s, got -1\n"
            "crowded.xml:3: /Scenario/Times: control must be between 0.1 and 100000 s, got 0\n");
}

TEST(Scenario, NotXmlOrNoFile) {
  bt::Diagnostics d;
  EXPECT_FALSE(readScenarioText("<Scenario>", "x.xml", d));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].file, "x.xml");
  EXPECT_EQ(d[0].line, 1);
  d.clear();
  EXPECT_FALSE(readScenarioText("<World/>", "w.xml", d));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].format(), "w.xml:1: /World: expected a <Scenario> root element");
  d.clear();
  EXPECT_FALSE(readScenarioFile("/nonexistent/scenario.xml", d));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].file, "/nonexistent/scenario.xml");
}

// Shoelace area of a counter-clockwise polygon.
double area(const std::vector<bt::Vec2>& polygon) {
  double a = 0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const bt::Vec2 p = polygon[k], q = polygon[(k + 1) % polygon.size()];
    a += (p.x * q.y - q.x * p.y) / 2;
  }
  return a;
}
// Signed distance of p from the line through edge k of a counter-clockwise polygon (inside > 0).
double inside(const std::vector<bt::Vec2>& polygon, std::size_t k, bt::Vec2 p) {
  const bt::Vec2 a = polygon[k], e = polygon[(k + 1) % polygon.size()] - a;
  return (e.x * (p.y - a.y) - e.y * (p.x - a.x)) / e.length();
}

TEST(LoadGeometry, FramesOfFiveToEightPorters) {
  for (int n = 5; n <= 8; ++n) {
    const LoadGeometry g = loadGeometry(n);
    EXPECT_NEAR(g.mass_kg, 2.0 * n - 1.0, 1e-12);
    ASSERT_EQ(g.outline.size(), static_cast<std::size_t>(n));
    ASSERT_EQ(g.hole.size(), static_cast<std::size_t>(n));
    ASSERT_EQ(g.parts.size(), static_cast<std::size_t>(n));
    // The pieces (each convex, counter-clockwise) cover the frame exactly: outline − hole.
    double pieces = 0;
    for (const auto& part : g.parts) {
      EXPECT_GT(area(part), 0.0) << n;
      pieces += area(part);
    }
    EXPECT_NEAR(pieces, area(g.outline) - area(g.hole), 1e-12) << n;
    EXPECT_NEAR(pieces * 9.0, 2.0 * n - 1.0, 1e-12) << n;
    EXPECT_NEAR(g.area_m2 * 9.0, 2.0 * n - 1.0, 1e-12) << n;
    for (int k = 0; k < n; ++k)
      EXPECT_NEAR((g.lifting_points[k] - g.lifting_points[(k + 1) % n]).length(), 0.65, 1e-12) << n;
    // Every lifting point lies on the frame, at least 0.11 m from its outer and inner edges.
    // (Outside the convex hole by at least the largest distance beyond one of its edge lines.)
    for (const bt::Vec2& p : g.lifting_points) {
      double outsideHole = -1.0;
      for (std::size_t k = 0; k < g.outline.size(); ++k) {
        EXPECT_GT(inside(g.outline, k, p), 0.11) << n;
        outsideHole = std::max(outsideHole, -inside(g.hole, k, p));
      }
      EXPECT_GT(outsideHole, 0.11) << n;
    }
    EXPECT_NEAR(g.circumradius_m, g.outline[0].length(), 1e-12);
  }
  // 8 porters: points on a circle of 0.849 m, the frame's vertices at 0.676 m and 1.023 m.
  const LoadGeometry eight = loadGeometry(8);
  EXPECT_NEAR(eight.lifting_points[0].length(), 0.65 / (2 * std::sin(3.141592653589793 / 8)), 1e-12);
  EXPECT_NEAR(eight.outline[0].length(), 1.0228, 1e-4);
  EXPECT_NEAR(eight.hole[0].length(), 0.6758, 1e-4);
}

TEST(LoadGeometry, MassesSpacingAndShapes) {
  for (int n = 2; n <= 4; ++n) {
    const LoadGeometry g = loadGeometry(n);
    EXPECT_EQ(g.porters, n);
    EXPECT_NEAR(g.mass_kg, 2.0 * n - 1.0, 1e-12);
    // Shoelace area of the outline, times σ = 9 kg/m².
    double area = 0;
    for (std::size_t k = 0; k < g.outline.size(); ++k) {
      const bt::Vec2 a = g.outline[k], b = g.outline[(k + 1) % g.outline.size()];
      area += (a.x * b.y - b.x * a.y) / 2;
    }
    EXPECT_NEAR(area * 9.0, 2.0 * n - 1.0, 1e-12) << n;
    EXPECT_TRUE(g.hole.empty());
    ASSERT_EQ(g.parts.size(), 1u);
    EXPECT_EQ(g.parts[0], g.outline);
    ASSERT_EQ(g.lifting_points.size(), static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      const bt::Vec2 d = g.lifting_points[k] - g.lifting_points[(k + 1) % n];
      if (n > 2 || k == 0) {
        EXPECT_NEAR(d.length(), 0.65, 1e-12) << n << " " << k;
      }
    }
    // A robot (R = 0.125 m) centred under any lifting point is under the load... almost:
    // every point is at least 0.11 m inside the outline.
    for (const bt::Vec2& p : g.lifting_points)
      for (std::size_t k = 0; k < g.outline.size(); ++k) {
        const bt::Vec2 a = g.outline[k], b = g.outline[(k + 1) % g.outline.size()];
        const bt::Vec2 e = b - a;
        const double inside = (e.x * (p.y - a.y) - e.y * (p.x - a.x)) / e.length();
        EXPECT_GT(inside, 0.11) << n;
      }
  }
  const LoadGeometry two = loadGeometry(2);
  EXPECT_EQ(two.lifting_points[0], (bt::Vec2{0.0, -0.325}));
  EXPECT_EQ(two.lifting_points[1], (bt::Vec2{0.0, 0.325}));
  EXPECT_NEAR(two.outline[2].y, 0.45, 1e-15);
  EXPECT_NEAR(two.outline[2].x, 1.0 / 3.0 / 0.9 / 2, 1e-15);
}

}  // namespace
}  // namespace swarmbt::sim
