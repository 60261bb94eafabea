// The trace of docs/trace-format.md: header, step and summary lines, and the replay viewer's
// reader accepting it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <sstream>

#include "sim/evaluation.h"
#include "sim/load_geometry.h"
#include "sim/number_format.h"
#include "sim/trace.h"
#include "sim/world.h"
#include "tests/sim/controllers.h"
#include "tests/sim/sim_test_util.h"
#include "viz/trace.h"

namespace swarmbt::sim {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(NumberFormat, Shortest) {
  EXPECT_EQ(formatShortest(0.1), "0.1");
  EXPECT_EQ(formatShortest(-0.0), "0");
  EXPECT_EQ(formatShortest(1e-7), "1e-07");
}

TEST(Trace, LinesOfAShortRun) {
  Scenario s = testing::arenaWith({{2, -1.5, 0.0, 0.0}});
  s.robots = 2;
  s.t_explore_s = 0.2;
  s.t_sim_s = 0.3;
  const auto explore = testing::TreeFactory::fromText(testing::kExplorationXml);
  JsonLinesTrace trace;
  const Evaluation e = evaluate(s, explore.factory(), explore.factory(), 3, &trace);
  const auto l = lines(trace.text());
  ASSERT_EQ(l.size(), 1u + 2u + 3u + 1u);
  EXPECT_EQ(l[0],
            "{\"type\":\"header\",\"version\":1,\"scenario\":\"thesis\",\"seed\":3,"
            "\"arena\":{\"xmin\":-2.5,\"xmax\":2.5,\"ymin\":-2.5,\"ymax\":2.5},"
            "\"nest_markers\":[[2.5,-2],[2.5,-1],[2.5,0],[2.5,1],[2.5,2]],\"r_nest\":1,\"robot_radius\":0.125,"
            "\"robots\":2,\"loads\":[{\"id\":1,\"porters\":2,"
            "\"outline\":[[-0.1852,-0.45],[0.1852,-0.45],[0.1852,0.45],[-0.1852,0.45]],"
            "\"lifting_points\":[[0,-0.325],[0,0.325]]}],"
            "\"control_period\":0.1,\"t_explore\":0.2,\"t_sim\":0.3}");
  EXPECT_EQ(l[1].rfind("{\"type\":\"step\",\"t\":0.1,\"phase\":\"explore\",\"robots\":[[", 0), 0u) << l[1];
  EXPECT_EQ(l[2].rfind("{\"type\":\"step\",\"t\":0.2,\"phase\":\"explore\",", 0), 0u) << l[2];
  EXPECT_EQ(l[3].rfind("{\"type\":\"step\",\"t\":0.3,\"phase\":\"control\",", 0), 0u) << l[3];
  EXPECT_EQ(l[5].rfind("{\"type\":\"step\",\"t\":0.5,\"phase\":\"control\",", 0), 0u) << l[5];
  EXPECT_NE(l[5].find("\"loads\":[[-1.5,0,0,0]]}"), std::string::npos) << l[5];
  EXPECT_EQ(l[6], "{\"type\":\"summary\"," + toJson(e, 4).substr(1));
  EXPECT_EQ(l[6].rfind("{\"type\":\"summary\",\"seed\":3,\"fitness\":", 0), 0u);

  // The replay viewer's reader takes it.
  bt::Diagnostics d;
  const auto parsed = viz::parseTrace(trace.text(), "trace.jsonl", d);
  ASSERT_TRUE(parsed) << bt::formatAll(d);
  EXPECT_EQ(parsed->steps.size(), 5u);
  EXPECT_EQ(parsed->header.robots, 2);
  ASSERT_EQ(parsed->header.loads.size(), 1u);
  EXPECT_EQ(parsed->header.loads[0].lifting_points.size(), 2u);
  EXPECT_FALSE(parsed->steps[1].control);
  EXPECT_TRUE(parsed->steps[2].control);
  ASSERT_TRUE(parsed->summary);
  EXPECT_NEAR(parsed->summary->fitness, e.fitness, 1e-4);
}

TEST(Trace, AFrameLoadHasItsHoleInTheHeader) {
  // A 5-porter frame: "hole" after the lifting points; solid loads have none (above).
  Scenario s = testing::arenaWith({{5, 0.0, 0.0, 0.0}});
  s.robots = 1;
  s.t_explore_s = 0.0;
  s.t_sim_s = 0.1;
  const auto explore = testing::TreeFactory::fromText(testing::kExplorationXml);
  JsonLinesTrace trace;
  evaluate(s, explore.factory(), explore.factory(), 3, &trace);
  const std::string header = lines(trace.text())[0];
  const std::size_t hole = header.find("],\"hole\":[[");
  ASSERT_NE(hole, std::string::npos) << header;
  EXPECT_GT(hole, header.find("\"lifting_points\""));
  bt::Diagnostics d;
  const auto parsed = viz::parseTrace(trace.text(), "trace.jsonl", d);
  ASSERT_TRUE(parsed) << bt::formatAll(d);
  const viz::TraceLoad& load = parsed->header.loads[0];
  const LoadGeometry g = loadGeometry(5);
  ASSERT_EQ(load.hole.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_NEAR(load.hole[k].x, g.hole[k].x, 5e-5);
    EXPECT_NEAR(load.hole[k].y, g.hole[k].y, 5e-5);
    EXPECT_NEAR(load.outline[k].x, g.outline[k].x, 5e-5);
  }
}

TEST(Trace, StepLinesCarryTheRobotState) {
  // Two porters lift in the first control step: platform 1, group 1, pvote 127.
  Scenario s = testing::arenaWith({{2, 0.0, 0.0, 0.0}});
  World world(s, {{0.0, 0.325, 0.0}, {0.0, -0.325, 0.0}});
  JsonLinesTrace trace;
  trace.begin(world, 1);
  world.sense();
  world.setVote(0, 127.0, {0.5, 0.0});
  world.setVote(1, 127.0, {});
  world.communicate();
  world.act();
  world.physics();
  trace.step(world);
  const auto l = lines(trace.text());
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[1],
            "{\"type\":\"step\",\"t\":0.1,\"phase\":\"explore\",\"robots\":[[0,0.325,0,0,1,1,1,127,0.5,0],"
            "[0,-0.325,0,0,1,1,1,127,0,0]],\"loads\":[[0,0,0,1]]}");
}

TEST(Trace, WrittenAtomically) {
  JsonLinesTrace trace;
  Scenario s = testing::arenaWith({{2, 0.0, 0.0, 0.0}});
  World world(s, {{1.0, 0.0, 0.0}});
  trace.begin(world, 1);
  const std::string path = ::testing::TempDir() + "/swarmbt_sim_trace_" + std::to_string(::getpid()) + ".jsonl";
  std::string error;
  ASSERT_TRUE(trace.write(path, &error)) << error;
  EXPECT_EQ(bt::readTextFile(path).value_or(""), trace.text());
  EXPECT_FALSE(trace.write("/nonexistent-dir/trace.jsonl", &error));
  EXPECT_FALSE(error.empty());
}

}  // namespace
}  // namespace swarmbt::sim
