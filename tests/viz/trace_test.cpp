#include "viz/trace.h"

#include <gtest/gtest.h>

#include "tests/viz/fixture_trace.h"
#include "tests/viz/test_util.h"

namespace swarmbt::viz {
namespace {

const std::string kData = std::string(SWARMBT_SOURCE_DIR) + "/tests/data/viz/";

/// The first line of a trace that fixtureTrace() writes, for building bad inputs.
std::string headerLine() {
  const std::string trace = testing::fixtureTrace();
  return trace.substr(0, trace.find('\n') + 1);
}

std::string firstError(const std::string& text) {
  bt::Diagnostics diagnostics;
  EXPECT_FALSE(parseTrace(text, "t.trace", diagnostics).has_value());
  return diagnostics.empty() ? "" : diagnostics.front().format();
}

TEST(TraceReader, ReadsEveryFieldOfTheDocumentedFormat) {
  bt::Diagnostics diagnostics;
  const auto trace = readTrace(kData + "minimal.trace", diagnostics);
  ASSERT_TRUE(trace.has_value()) << bt::formatAll(diagnostics);
  const TraceHeader& h = trace->header;
  EXPECT_EQ(h.version, 1);
  EXPECT_EQ(h.scenario, "thesis");
  EXPECT_EQ(h.seed, 1u);
  EXPECT_DOUBLE_EQ(h.xmin_m, -2.5);
  EXPECT_DOUBLE_EQ(h.ymax_m, 2.5);
  ASSERT_EQ(h.nest_markers.size(), 5u);
  EXPECT_EQ(h.nest_markers[4], (bt::Vec2{2.5, 2}));
  EXPECT_DOUBLE_EQ(h.r_nest_m, 1.0);
  EXPECT_DOUBLE_EQ(h.robot_radius_m, 0.125);
  EXPECT_EQ(h.robots, 2);
  ASSERT_EQ(h.loads.size(), 1u);
  EXPECT_EQ(h.loads[0].id, 1);
  EXPECT_EQ(h.loads[0].porters, 2);
  ASSERT_EQ(h.loads[0].outline.size(), 4u);
  EXPECT_EQ(h.loads[0].outline[1], (bt::Vec2{0.4, -0.1}));
  ASSERT_EQ(h.loads[0].lifting_points.size(), 2u);
  EXPECT_EQ(h.loads[0].lifting_points[0], (bt::Vec2{-0.325, 0}));
  EXPECT_DOUBLE_EQ(h.control_period_s, 0.1);
  EXPECT_DOUBLE_EQ(h.t_explore_s, 10);
  EXPECT_DOUBLE_EQ(h.t_sim_s, 120);

  ASSERT_EQ(trace->steps.size(), 2u);
  const TraceStep& s = trace->steps[1];
  EXPECT_DOUBLE_EQ(s.t_s, 0.2);
  EXPECT_TRUE(s.control);
  EXPECT_FALSE(trace->steps[0].control);
  ASSERT_EQ(s.robots.size(), 2u);
  const RobotSample& r = s.robots[1];
  EXPECT_DOUBLE_EQ(r.x_m, 1.0);
  EXPECT_DOUBLE_EQ(r.y_m, -0.7);
  EXPECT_DOUBLE_EQ(r.theta_rad, -2.1);
  EXPECT_DOUBLE_EQ(r.heading_rad, 1.5708);
  EXPECT_EQ(r.platform, 0);
  EXPECT_EQ(r.group, 1);
  EXPECT_EQ(r.load_seen, 1);
  EXPECT_DOUBLE_EQ(r.pvote, -1);
  EXPECT_DOUBLE_EQ(r.vvote_r, 0.1);
  EXPECT_DOUBLE_EQ(r.vvote_a_rad, -0.5);
  EXPECT_EQ(s.robots[0].platform, 1);
  ASSERT_EQ(s.loads.size(), 1u);
  EXPECT_DOUBLE_EQ(s.loads[0].x_m, -1.48);
  EXPECT_DOUBLE_EQ(s.loads[0].y_m, 0.01);
  EXPECT_DOUBLE_EQ(s.loads[0].angle_rad, 1.5708);
  EXPECT_EQ(s.loads[0].state, LoadState::Carried);

  ASSERT_TRUE(trace->summary.has_value());
  EXPECT_DOUBLE_EQ(trace->summary->fitness, -1.25);
  EXPECT_DOUBLE_EQ(trace->summary->normalised, -0.0833);
  EXPECT_EQ(trace->summary->lifted, 1);
  EXPECT_EQ(trace->summary->delivered, 0);
  EXPECT_DOUBLE_EQ(trace->duration_s(), 0.2);
}

TEST(TraceReader, ReadsTheGeneratedFixture) {
  bt::Diagnostics diagnostics;
  const auto trace = parseTrace(testing::fixtureTrace(), "fixture.trace", diagnostics);
  ASSERT_TRUE(trace.has_value()) << bt::formatAll(diagnostics);
  EXPECT_EQ(trace->steps.size(), 100u);
  EXPECT_DOUBLE_EQ(trace->duration_s(), 10.0);
  EXPECT_EQ(trace->steps[49].loads[0].state, LoadState::Carried);
  EXPECT_EQ(trace->steps[99].loads[0].state, LoadState::Delivered);
  EXPECT_EQ(trace->steps[49].robots[2].platform, 1);
  EXPECT_NEAR(trace->steps[49].robots[0].x_m, testing::fixturePose(0, 5.0).x, 1e-4);
}

TEST(TraceReader, AcceptsRobotsWithOnlyTheDrawnFieldsAndNoSummary) {
  const std::string text = headerLine() +
                           "{\"type\":\"step\",\"t\":0.1,\"phase\":\"explore\",\"robots\":[[0,0,0,0,0,0],[1,1,0,0,1,2],"
                           "[2,2,0,0,0,0],[3,3,0,0,0,0]],\"loads\":[[0,0,0,0],[1,1,0,2]]}\r\n\n";
  bt::Diagnostics diagnostics;
  const auto trace = parseTrace(text, "t.trace", diagnostics);
  ASSERT_TRUE(trace.has_value()) << bt::formatAll(diagnostics);
  EXPECT_FALSE(trace->summary.has_value());
  EXPECT_EQ(trace->steps[0].robots[1].group, 2);
  EXPECT_EQ(trace->steps[0].robots[1].load_seen, 0);
  EXPECT_EQ(trace->steps[0].loads[1].state, LoadState::Delivered);
}

TEST(TraceReader, ReportsEachBadLineWithFileAndLine) {
  bt::Diagnostics diagnostics;
  EXPECT_FALSE(readTrace(kData + "bad_steps.trace", diagnostics).has_value());
  ASSERT_EQ(diagnostics.size(), 2u);
  EXPECT_EQ(diagnostics[0].format(),
            kData + "bad_steps.trace:2: not valid JSON: column 29: syntax error while parsing object - unexpected string literal; expected '}'");
  EXPECT_EQ(diagnostics[1].format(), kData + "bad_steps.trace:3: robots: has 1 entries, the header says 2");
}

TEST(TraceReader, ExplainsWhatIsWrongInAStepLine) {
  const std::string h = headerLine();
  const std::string robots4 = "[[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0]]";
  const std::string loads2 = "[[0,0,0,0],[0,0,0,0]]";
  auto step = [&](const std::string& t, const std::string& robots, const std::string& loads,
                  const std::string& phase = "control") {
    return "{\"type\":\"step\",\"t\":" + t + ",\"phase\":\"" + phase + "\",\"robots\":" + robots +
           ",\"loads\":" + loads + "}\n";
  };
  EXPECT_EQ(firstError(h + step("0.1", "[[0,0,0,0,0,0]]", loads2)), "t.trace:2: robots: has 1 entries, the header says 4");
  EXPECT_EQ(firstError(h + step("0.1", robots4, "[[0,0,0,0]]")), "t.trace:2: loads: has 1 entries, the header says 2");
  EXPECT_EQ(firstError(h + step("0.1", "[[0,0,0,0,0,0],[0,0,0,0,2,0],[0,0,0,0,0,0],[0,0,0,0,0,0]]", loads2)),
            "t.trace:2: robots[1][4]: expected a whole number in [0, 1], got 2");
  EXPECT_EQ(firstError(h + step("0.1", "[[0,0,0,0,0,0],[0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0]]", loads2)),
            "t.trace:2: robots[1]: expected [x,y,theta,heading,platform,group,...], got 3 entries");
  EXPECT_EQ(firstError(h + step("0.1", "[[0,\"a\",0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0]]", loads2)),
            "t.trace:2: robots[0][1]: expected a number, got a string");
  EXPECT_EQ(firstError(h + step("0.1", robots4, "[[0,0,0,3],[0,0,0,0]]")),
            "t.trace:2: loads[0][3]: expected a whole number in [0, 2], got 3");
  EXPECT_EQ(firstError(h + step("0.1", robots4, loads2, "dance")),
            "t.trace:2: phase: expected \"explore\" or \"control\"");
  EXPECT_EQ(firstError(h + step("0.2", robots4, loads2) + step("0.2", robots4, loads2)),
            "t.trace:3: t: times must increase: 0.2 after 0.2");
  EXPECT_EQ(firstError(h + step("0.1", robots4, loads2) + "{\"type\":\"summary\"}\n" + step("0.2", robots4, loads2)),
            "t.trace:4: text after the summary line 3");
  EXPECT_EQ(firstError(h + "{\"type\":\"frame\"}\n"), "t.trace:2: type: expected \"step\" or \"summary\", got \"frame\"");
  EXPECT_EQ(firstError(h + "[1,2]\n"), "t.trace:2: expected a JSON object, got an array");
  EXPECT_EQ(firstError(h + "{\"t\":1}\n"), "t.trace:2: type: missing (\"header\", \"step\" or \"summary\")");
  EXPECT_EQ(firstError(h + "{\"type\":\"step\",\"t\":0.1,\"phase\":\"control\",\"loads\":[]}\n"),
            "t.trace:2: robots: missing");
}

/// The fixture's header with `"continuous":true` added, as a continuous-task run writes it.
std::string continuousHeaderLine() {
  std::string h = headerLine();
  h.insert(h.rfind('}'), ",\"continuous\":true");
  return h;
}

// A scenario with <Failures> lists the failed robots in every step; the continuous task adds the
// deliveries to every load and to the summary (docs/trace-format.md).
TEST(TraceReader, ReadsFailedRobotsAndDeliveries) {
  const std::string text = continuousHeaderLine() +
                           "{\"type\":\"step\",\"t\":0.1,\"phase\":\"control\",\"robots\":[[0,0,0,0,0,0],[1,1,0,0,1,2],"
                           "[2,2,0,0,0,0],[3,3,0,0,0,0]],\"loads\":[[0,0,0,0,3],[1,1,0,1,0]],\"failed\":[1,3]}\n"
                           "{\"type\":\"summary\",\"fitness\":1,\"lifted\":2,\"delivered\":1,\"deliveries\":3}\n";
  bt::Diagnostics diagnostics;
  const auto trace = parseTrace(text, "t.trace", diagnostics);
  ASSERT_TRUE(trace.has_value()) << bt::formatAll(diagnostics);
  EXPECT_TRUE(trace->header.continuous);
  const TraceStep& step = trace->steps[0];
  EXPECT_TRUE(step.lists_failed);
  EXPECT_TRUE(trace->listsFailures());
  EXPECT_FALSE(step.robots[0].failed);
  EXPECT_TRUE(step.robots[1].failed);
  EXPECT_FALSE(step.robots[2].failed);
  EXPECT_TRUE(step.robots[3].failed);
  EXPECT_EQ(step.loads[0].deliveries, 3);
  EXPECT_EQ(step.loads[1].deliveries, 0);
  ASSERT_TRUE(trace->summary.has_value());
  EXPECT_EQ(trace->summary->deliveries, 3);

  // Without them: nothing failed, no deliveries, not continuous.
  const auto plain = parseTrace(testing::fixtureTrace(), "fixture.trace", diagnostics);
  ASSERT_TRUE(plain.has_value()) << bt::formatAll(diagnostics);
  EXPECT_FALSE(plain->header.continuous);
  EXPECT_FALSE(plain->listsFailures());
  EXPECT_FALSE(plain->steps[0].robots[0].failed);
  EXPECT_EQ(plain->steps[0].loads[0].deliveries, 0);
  EXPECT_EQ(plain->summary->deliveries, -1);
}

TEST(TraceReader, ExplainsWhatIsWrongWithFailedRobotsAndDeliveries) {
  const std::string h = headerLine();
  auto step = [](const std::string& loads, const std::string& failed) {
    return "{\"type\":\"step\",\"t\":0.1,\"phase\":\"control\",\"robots\":[[0,0,0,0,0,0],[0,0,0,0,0,0],"
           "[0,0,0,0,0,0],[0,0,0,0,0,0]],\"loads\":" + loads + failed + "}\n";
  };
  const std::string loads2 = "[[0,0,0,0],[0,0,0,0]]";
  EXPECT_EQ(firstError(h + step(loads2, ",\"failed\":[4]")),
            "t.trace:2: failed[0]: robot 4 does not exist (the header says 4 robots)");
  EXPECT_EQ(firstError(h + step(loads2, ",\"failed\":[2,1]")), "t.trace:2: failed[1]: the indices must ascend");
  EXPECT_EQ(firstError(h + step(loads2, ",\"failed\":[1,1]")), "t.trace:2: failed[1]: the indices must ascend");
  EXPECT_EQ(firstError(h + step(loads2, ",\"failed\":[-1]")),
            "t.trace:2: failed[0]: expected a whole number in [0, 100000], got -1");
  EXPECT_EQ(firstError(h + step(loads2, ",\"failed\":3")), "t.trace:2: failed: expected an array, got a number");
  EXPECT_EQ(firstError(h + step("[[0,0,0,0,-2],[0,0,0,0]]", "")),
            "t.trace:2: loads[0][4]: expected a whole number in [0, 100000000], got -2");
  std::string header = headerLine();
  header.insert(header.rfind('}'), ",\"continuous\":\"yes\"");
  EXPECT_EQ(firstError(header), "t.trace:1: continuous: expected true or false");
}

TEST(TraceReader, ExplainsWhatIsWrongInTheHeader) {
  EXPECT_EQ(firstError(""), "t.trace: empty trace: expected a header line");
  EXPECT_EQ(firstError("\n\n"), "t.trace: empty trace: expected a header line");
  EXPECT_EQ(firstError(headerLine()), "t.trace:1: the trace has no step lines");
  EXPECT_EQ(firstError("{\"type\":\"step\"}\n"),
            "t.trace:1: type: the first line of a trace must be the header, got \"step\"");
  std::string h = headerLine();
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = h;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_EQ(firstError(replaced("\"version\":1", "\"version\":2")),
            "t.trace:1: version: this swarmbt reads trace version 1, got 2");
  EXPECT_EQ(firstError(replaced("\"robots\":4", "\"robots\":4.5")),
            "t.trace:1: robots: expected a whole number in [0, 100000], got 4.5");
  EXPECT_EQ(firstError(replaced("\"xmax\":2.5", "\"xmax\":-3")), "t.trace:1: arena: needs xmin < xmax and ymin < ymax");
  // A huge or far-away arena (the snapshot's grid loop never ended past 2^53).
  EXPECT_EQ(firstError(replaced("\"xmax\":2.5", "\"xmax\":1e300")),
            "t.trace:1: arena: every side must lie within 50 m of the origin, as in a scenario, got 1e+300");
  EXPECT_EQ(firstError(replaced("\"ymin\":-2.5", "\"ymin\":-50.5")),
            "t.trace:1: arena: every side must lie within 50 m of the origin, as in a scenario, got -50.5");
  EXPECT_EQ(firstError(replaced("[2.5,-1]", "[2.5]")), "t.trace:1: nest_markers[1]: expected [x,y], got 1 entries");
  EXPECT_EQ(firstError(replaced("\"r_nest\":1.0,", "")), "t.trace:1: r_nest: missing");
  EXPECT_EQ(firstError(replaced("\"control_period\":0.1", "\"control_period\":0")),
            "t.trace:1: control_period: must be > 0");
  EXPECT_EQ(firstError(replaced("\"lifting_points\":", "\"hole\":[[0,0],[1,0]],\"lifting_points\":")),
            "t.trace:1: loads[0].hole: needs at least 3 points");
  // Found by fuzz_trace (fuzz/regressions/trace/): a seed past 2^64 was cast to an integer.
  EXPECT_EQ(firstError(replaced("\"seed\":7", "\"seed\":1e30")),
            "t.trace:1: seed: expected a whole number in 0..18446744073709551615");
  EXPECT_EQ(firstError(replaced("\"seed\":7", "\"seed\":18446744073709551616.0")),
            "t.trace:1: seed: expected a whole number in 0..18446744073709551615");
  // A broken header stops the reading: the step lines cannot be checked without it.
  bt::Diagnostics diagnostics;
  EXPECT_FALSE(parseTrace("{\"type\":\"header\"\n{]\n", "t.trace", diagnostics).has_value());
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0].format(), "t.trace:1: not valid JSON: column 17: syntax error while parsing object - unexpected end of input; expected '}'");
}

TEST(TraceReader, CollectsAtMostTwentyDiagnostics) {
  std::string text = headerLine();
  for (int i = 0; i < 50; ++i) text += "{\"type\":\"step\"}\n";
  bt::Diagnostics diagnostics;
  EXPECT_FALSE(parseTrace(text, "t.trace", diagnostics).has_value());
  EXPECT_EQ(diagnostics.size(), 20u);
  EXPECT_EQ(diagnostics.back().format(), "t.trace:21: t: missing");
}

TEST(TraceReader, SurvivesGarbage) {
  // Every prefix of a valid trace, and a few bytes of noise, give diagnostics, never a crash.
  const std::string good = testing::fixtureTrace({.robots = 2, .loads = 1, .duration_s = 0.3, .t_explore_s = 0.1});
  for (std::size_t n = 0; n < good.size(); n += 7) {
    bt::Diagnostics diagnostics;
    const auto trace = parseTrace(good.substr(0, n), "t.trace", diagnostics);
    EXPECT_EQ(trace.has_value(), diagnostics.empty());
  }
  std::string noise;
  for (int i = 0; i < 2000; ++i) noise += static_cast<char>((i * 7919) % 256);
  bt::Diagnostics diagnostics;
  EXPECT_FALSE(parseTrace(noise, "t.trace", diagnostics).has_value());
  EXPECT_FALSE(diagnostics.empty());
}

TEST(TraceReader, ReportsAnUnreadableFile) {
  bt::Diagnostics diagnostics;
  EXPECT_FALSE(readTrace(kData + "no_such.trace", diagnostics).has_value());
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0].format(), kData + "no_such.trace: cannot read the trace: No such file or directory");
}

TEST(TraceReader, StepAtShowsTheLastStepNotAfterTheTime) {
  bt::Diagnostics diagnostics;
  const auto trace = parseTrace(testing::fixtureTrace(), "f", diagnostics);
  ASSERT_TRUE(trace.has_value());
  EXPECT_EQ(stepAt(*trace, 0.0), 0u);
  EXPECT_EQ(stepAt(*trace, 0.1), 0u);
  EXPECT_EQ(stepAt(*trace, 0.19), 0u);
  EXPECT_EQ(stepAt(*trace, 0.2), 1u);
  EXPECT_EQ(stepAt(*trace, 5.0), 49u);
  EXPECT_EQ(stepAt(*trace, 10.0), 99u);
  EXPECT_EQ(stepAt(*trace, 1e9), 99u);
}

}  // namespace
}  // namespace swarmbt::viz
