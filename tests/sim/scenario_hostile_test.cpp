// Hostile scenario files (issue 10): numbers read by the one rule of every input, never
// narrowed, and a bounded number of diagnostics however many loads overlap.
#include <gtest/gtest.h>

#include <string>

#include "sim/scenario.h"

namespace swarmbt {
namespace {

std::string problemsOf(const std::string& text) {
  bt::Diagnostics d;
  const auto s = sim::readScenarioText(text, "s.xml", d);
  if (s && !d.empty()) return "(a scenario was returned despite the diagnostics)";
  return bt::formatAll(d);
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
