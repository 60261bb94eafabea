// Hostile scenario files (issue 10): numbers read by the one rule of every input, never
// narrowed, and a bounded number of diagnostics however many loads overlap.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/load_geometry.h"
#include "sim/scenario.h"

namespace swarmbt {
namespace {

std::string problemsOf(const std::string& text) {
  bt::Diagnostics d;
  const auto s = sim::readScenarioText(text, "s.xml", d);
  if (s && !d.empty()) return "(a scenario was returned despite the diagnostics)";
  return bt::formatAll(d);
}

// Issue 29, item 1: scattered loads of 5 to 8 porters read past a table of 2 to 4, and earlier
// 5-8-porter loads counted as points. Every count places its whole frame apart from the others.
TEST(ScenarioHostileTest, ScatteredLoadsOfEveryPorterCountArePlacedApart) {
  for (int porters = sim::kMinPorters; porters <= sim::kMaxPorters; ++porters) {
    bt::Diagnostics d;
    const std::string text = "<Scenario><Arena width=\"20\" height=\"20\"/><Robots count=\"4\"/>"
                             "<Load porters=\"8\" x=\"-6\" y=\"0\"/>"
                             "<LoadScatter porters=\"" + std::to_string(porters) +
                             "\" count=\"6\" xmin=\"-9\" xmax=\"-3\" ymin=\"-9\" ymax=\"9\" gap=\"0.2\"/></Scenario>";
    const auto s = sim::readScenarioText(text, "s.xml", d);
    ASSERT_TRUE(s) << porters << " porters: " << bt::formatAll(d);
    ASSERT_EQ(s->loads.size(), 7u);
    for (std::size_t i = 0; i < s->loads.size(); ++i)
      for (std::size_t j = 0; j < i; ++j) {
        const double apart = sim::loadGeometry(s->loads[i].porters).circumradius_m +
                             sim::loadGeometry(s->loads[j].porters).circumradius_m + 0.2;
        EXPECT_GE(std::hypot(s->loads[i].x_m - s->loads[j].x_m, s->loads[i].y_m - s->loads[j].y_m), apart)
            << porters << " porters: loads " << j << " and " << i;
      }
  }
}

TEST(ScenarioHostileTest, ARobotCountPast32BitsIsAnErrorNotSixteen) {
  EXPECT_EQ(problemsOf("<Scenario>\n<Robots count=\"4294967312\"/>\n<Load porters=\"2\" x=\"-1.5\" y=\"0\"/></Scenario>"),
            "s.xml:2: /Scenario/Robots: count must be an integer in 0..2147483647, got \"4294967312\"\n");
  EXPECT_EQ(problemsOf("<Scenario seed=\"18446744073709551616\"><Load porters=\"2\" x=\"-1.5\" y=\"0\"/></Scenario>"),
            "s.xml:1: /Scenario: seed must be an integer in 0..18446744073709551615, got \"18446744073709551616\"\n");
  EXPECT_EQ(problemsOf("<Scenario seed=\"-1\"><Load porters=\"2\" x=\"-1.5\" y=\"0\"/></Scenario>"),
            "s.xml:1: /Scenario: seed must be a non-negative integer, got \"-1\"\n");
}

TEST(ScenarioHostileTest, HexFloatsAndInfinityAreNotNumbers) {
  EXPECT_EQ(problemsOf("<Scenario><Load porters=\"2\" x=\"-0x1.8p0\" y=\"0\"/></Scenario>"),
            "s.xml:1: /Scenario/Load[1]: x must be a number, got \"-0x1.8p0\"\n");
  EXPECT_EQ(problemsOf("<Scenario><Load porters=\"2\" x=\"-1.5\" y=\"+-0\"/></Scenario>"),
            "s.xml:1: /Scenario/Load[1]: y must be a number, got \"+-0\"\n");
  EXPECT_EQ(problemsOf("<Scenario><Arena width=\"inf\"/><Load porters=\"2\" x=\"-1.5\" y=\"0\"/></Scenario>"),
            "s.xml:1: /Scenario/Arena: width must be a number, got \"inf\"\n");
}

TEST(ScenarioHostileTest, ThousandsOfOverlappingLoadsGiveTheLimitOfDiagnostics) {
  // Once millions of lines and 1.25 GB: every pair of thousands of loads reported (4,000: a
  // scenario may have 4,096).
  std::string text = "<Scenario>\n";
  for (int k = 0; k < 4000; ++k) text += "<Load porters=\"2\" x=\"0\" y=\"0\"/>\n";
  text += "</Scenario>\n";
  bt::Diagnostics d;
  EXPECT_FALSE(sim::readScenarioText(text, "s.xml", d));
  ASSERT_EQ(d.size(), 101u);
  EXPECT_EQ(d[0].format(), "s.xml:3: /Scenario/Load[2]: the load overlaps load 1");
  EXPECT_EQ(d[100].format(), "s.xml: more problems not shown (the first 100 are; --max-diagnostics shows more)");
}

TEST(ScenarioHostileTest, ANulByteIsAnError) {
  EXPECT_EQ(problemsOf(std::string("<Scenario><Load porters=\"2\" x=\"-1.5\" y=\"0\"/></Scenario>\n") + '\0' + "x"),
            "s.xml:2: not well-formed XML: a NUL byte (a file of text holds none; nothing after it can be read)\n");
}

}  // namespace
}  // namespace swarmbt
