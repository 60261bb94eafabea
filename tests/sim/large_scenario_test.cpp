// Scenario elements for large swarms (issue 14): nest walls, load grids, scattered loads,
// the shipped 1,024-robot example, and their errors (file, line, element).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "sim/evaluation.h"
#include "sim/load_geometry.h"
#include "sim/scenario.h"
#include "sim/world.h"

namespace swarmbt::sim {
namespace {

const std::string kSource = SWARMBT_SOURCE_DIR;

std::optional<Scenario> read(const std::string& body, bt::Diagnostics& d, const std::string& arena = "") {
  return readScenarioText("<Scenario seed=\"3\">" + arena + "\n" + body + "\n</Scenario>", "big.xml", d);
}

std::string errors(const std::string& body, const std::string& arena = "") {
  bt::Diagnostics d;
  EXPECT_FALSE(read(body, d, arena).has_value());
  return bt::formatAll(d);
}

TEST(LargeScenario, AWallOfMarkersEveryMetreIsTheDefaultNestOnTheThesisArena) {
  bt::Diagnostics d;
  const auto s = read("<Nest><Wall side=\"east\" spacing=\"1\"/></Nest><Load porters=\"2\" x=\"0\" y=\"0\"/>", d);
  ASSERT_TRUE(s) << bt::formatAll(d);
  EXPECT_EQ(s->nest_markers, defaultNestMarkers(5, 5));

  const auto t = read(
      "<Nest radius=\"1.5\"><Marker x=\"0\" y=\"0\"/><Wall side=\"north\" spacing=\"2\" from=\"-4\" to=\"4\"/>"
      "<Wall side=\"west\" spacing=\"0.5\" from=\"9\" to=\"10\"/></Nest><Load porters=\"2\" x=\"3\" y=\"0\"/>",
      d, "<Arena width=\"20\" height=\"20\"/>");
  ASSERT_TRUE(t) << bt::formatAll(d);
  // floor(length / spacing) markers centred on the segment: 4 on [-4, 4] at spacing 2.
  const std::vector<bt::Vec2> want = {{0, 0}, {-3, 10}, {-1, 10}, {1, 10}, {3, 10}, {-10, 9.25}, {-10, 9.75}};
  EXPECT_EQ(t->nest_markers, want);
  EXPECT_EQ(t->nest_radius_m, 1.5);
}

TEST(LargeScenario, AGridOfLoadsFillsItsCellsRowByRowFromTheSouthWest) {
  bt::Diagnostics d;
  const auto s = read("<Load porters=\"4\" x=\"5\" y=\"5\"/>"
                      "<LoadGrid porters=\"2,3\" columns=\"3\" rows=\"2\" xmin=\"-9\" xmax=\"0\" ymin=\"-8\" ymax=\"0\" "
                      "angle=\"0.5\"/>",
                      d, "<Arena width=\"20\" height=\"20\"/>");
  ASSERT_TRUE(s) << bt::formatAll(d);
  ASSERT_EQ(s->loads.size(), 7u);
  EXPECT_EQ(s->loads[0].porters, 4);
  const double xs[3] = {-7.5, -4.5, -1.5}, ys[2] = {-6, -2};
  for (int k = 0; k < 6; ++k) {
    const LoadSpec& l = s->loads[static_cast<std::size_t>(k) + 1];
    EXPECT_EQ(l.porters, k % 2 == 0 ? 2 : 3) << k;
    EXPECT_EQ(l.x_m, xs[k % 3]) << k;
    EXPECT_EQ(l.y_m, ys[k / 3]) << k;
    EXPECT_EQ(l.angle_rad, 0.5);
  }
}

TEST(LargeScenario, ScatteredLoadsAreApartInsideTheirRegionAndTheSameForTheSameSeed) {
  const std::string arena = "<Arena width=\"30\" height=\"30\"/>";
  const std::string body = "<Load porters=\"2\" x=\"0\" y=\"0\"/>"
                           "<LoadScatter porters=\"2,3,4\" count=\"100\" xmin=\"-14\" xmax=\"14\" ymin=\"-14\" ymax=\"0\" "
                           "angle=\"random\" gap=\"0.2\"/>"
                           "<LoadScatter porters=\"3\" count=\"20\" xmin=\"-14\" xmax=\"14\" ymin=\"1\" ymax=\"14\" seed=\"11\"/>";
  bt::Diagnostics d;
  const auto a = read(body, d, arena), b = read(body, d, arena);
  ASSERT_TRUE(a && b) << bt::formatAll(d);
  ASSERT_EQ(a->loads.size(), 121u);
  for (std::size_t i = 0; i < a->loads.size(); ++i) {
    EXPECT_EQ(a->loads[i].x_m, b->loads[i].x_m);
    EXPECT_EQ(a->loads[i].angle_rad, b->loads[i].angle_rad);
  }
  std::set<double> angles;
  for (std::size_t i = 1; i <= 100; ++i) {
    const LoadSpec& l = a->loads[i];
    EXPECT_EQ(l.porters, static_cast<int>((i - 1) % 3) + 2);
    EXPECT_TRUE(l.x_m >= -14 && l.x_m < 14 && l.y_m >= -14 && l.y_m < 0) << i;
    angles.insert(l.angle_rad);
    for (std::size_t j = 0; j < i; ++j) {  // circumscribed circles at least the gap apart
      const LoadSpec& o = a->loads[j];
      const double apart = loadGeometry(l.porters).circumradius_m + loadGeometry(o.porters).circumradius_m + 0.2;
      EXPECT_GE(std::hypot(l.x_m - o.x_m, l.y_m - o.y_m), apart) << i << " " << j;
    }
  }
  EXPECT_EQ(angles.size(), 100u);
  for (std::size_t i = 101; i < 121; ++i) EXPECT_EQ(a->loads[i].angle_rad, 0.0);
  // Another seed, other places; the checks of every load still hold (read() returned them).
  const auto c = readScenarioText("<Scenario seed=\"4\">" + arena + body + "</Scenario>", "big.xml", d);
  ASSERT_TRUE(c) << bt::formatAll(d);
  EXPECT_NE(c->loads[1].x_m, a->loads[1].x_m);
  EXPECT_EQ(c->loads[101].x_m, a->loads[101].x_m);  // its own seed="11"
  // What the scenario writes is read back as the same loads (as <Load> lines).
  const auto back = readScenarioText(writeScenarioText(*a), "back.xml", d);
  ASSERT_TRUE(back) << bt::formatAll(d);
  ASSERT_EQ(back->loads.size(), a->loads.size());
  for (std::size_t i = 0; i < a->loads.size(); ++i) EXPECT_EQ(back->loads[i].y_m, a->loads[i].y_m);
}

TEST(LargeScenario, ErrorsNameFileLineAndElement) {
  EXPECT_EQ(errors("<LoadScatter porters=\"4\" count=\"40\" xmin=\"-2\" xmax=\"2\" ymin=\"-2\" ymax=\"2\"/>"),
            "big.xml:2: /Scenario/LoadScatter[1]: cannot place load 11 of 40: no free place in 10000 draws (the region "
            "is too small for this many loads 0.1 m apart)\n");
  EXPECT_EQ(errors("<Load porters=\"2\" x=\"0.6\" y=\"0\"/>\n<LoadGrid porters=\"2\" columns=\"3\" rows=\"1\" "
                   "xmin=\"-1\" xmax=\"2\" ymin=\"-2\" ymax=\"2\"/>"),
            "big.xml:3: /Scenario/LoadGrid[1]: load 3 (grid load 2): the load overlaps load 1\n");
  EXPECT_EQ(errors("<Load porters=\"2\" x=\"0\" y=\"0\"/>\n<LoadGrid porters=\"2,9\" columns=\"0\" rows=\"1\" "
                   "xmin=\"-1\" xmax=\"9\" ymin=\"-2\" ymax=\"2\"/>"),
            "big.xml:3: /Scenario/LoadGrid[1]: porters must be a list of counts from 2 to 8 (e.g. \"2\" or \"2,3,4\"), "
            "got \"2,9\"\n"
            "big.xml:3: /Scenario/LoadGrid[1]: the region must lie inside the arena\n");
  EXPECT_EQ(errors("<Load porters=\"2\" x=\"0\" y=\"0\"/>\n<LoadGrid porters=\"2\" columns=\"0\" rows=\"1\" "
                   "xmin=\"-1\" xmax=\"2\" ymin=\"-2\" ymax=\"2\"/>"),
            "big.xml:3: /Scenario/LoadGrid[1]: columns and rows must be at least 1, with columns x rows at most 4096, "
            "got 0 x 1\n");
  EXPECT_EQ(errors("<Load porters=\"2\" x=\"0\" y=\"0\"/>\n<LoadScatter porters=\"2\" count=\"5000\" xmin=\"-1\" "
                   "xmax=\"2\" ymin=\"-2\" ymax=\"2\" angle=\"sideways\" colour=\"red\"/>"),
            "big.xml:3: /Scenario/LoadScatter[1]: unknown attribute colour (expected porters, count, xmin, xmax, ymin, "
            "ymax, angle, gap, seed)\n"
            "big.xml:3: /Scenario/LoadScatter[1]: angle must be a number, got \"sideways\"\n");
  EXPECT_EQ(errors("<Nest><Wall side=\"up\"/><Wall side=\"east\" spacing=\"0\"/><Wall side=\"south\" from=\"-9\"/>"
                   "<Wall side=\"south\" spacing=\"3\" from=\"0\" to=\"2\"/></Nest>\n<Load porters=\"2\" x=\"0\" y=\"0\"/>"),
            "big.xml:2: /Scenario/Nest/Wall[1]: side must be west, east, south or north, got \"up\"\n"
            "big.xml:2: /Scenario/Nest/Wall[2]: spacing must be at least 0.1 m, got 0\n"
            "big.xml:2: /Scenario/Nest/Wall[3]: from and to must lie on the wall (-2.5 to 2.5 m) with from <= to\n"
            "big.xml:2: /Scenario/Nest/Wall[4]: the segment is shorter than the spacing: no marker fits\n");
  EXPECT_EQ(errors("<Robots count=\"10001\" xmin=\"-40\" xmax=\"40\" ymin=\"-40\" ymax=\"40\"/>\n"
                   "<Load porters=\"2\" x=\"0\" y=\"0\"/>",
                   "<Arena width=\"100\" height=\"100\"/>"),
            "big.xml:2: /Scenario/Robots: count must be 1..10000, got 10001\n");
}

TEST(LargeScenario, TheShippedThousandRobotExample) {
  bt::Diagnostics d;
  const auto s = readScenarioFile(kSource + "/examples/scenarios/swarm1024.xml", d);
  ASSERT_TRUE(s) << bt::formatAll(d);
  EXPECT_EQ(s->robots, 1024);
  EXPECT_EQ(s->loads.size(), 216u);
  EXPECT_EQ(s->nest_markers.size(), 40u + 10u);
  EXPECT_EQ(s->arena_width_m, 40.0);
  // It runs: a few steps of 1,024 robots with a null controller (they stand still).
  World world(*s, 1);
  EXPECT_EQ(world.robotCount(), 1024u);
  EXPECT_EQ(world.loadCount(), 216u);
  std::vector<bt::Tree*> none(world.robotCount(), nullptr);
  for (int k = 0; k < 3; ++k) world.step(none);
  int seenNest = 0, underLoad = 0, neighbours = 0;
  for (std::size_t i = 0; i < world.robotCount(); ++i) {
    seenNest += world.percept(i).nest_seen ? 1 : 0;
    underLoad += world.percept(i).load_seen ? 1 : 0;
    neighbours += world.percept(i).neighbours;
  }
  EXPECT_EQ(seenNest, 0);   // the start region ends 2.4 m from the nest walls
  EXPECT_EQ(underLoad, 0);  // and 7 m east of the nearest load
  EXPECT_GT(neighbours, 1024 * 4);  // 2.1 robots per m²: about 6 within 1 m
}

}  // namespace
}  // namespace swarmbt::sim
