// `swarmbt simulate` reports the task objective beside F: per run, per load and in the mean,
// in text and in --json, with the values the library computes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "bt/file_io.h"
#include "sim/evaluation.h"
#include "sim/number_format.h"
#include "tests/sim/controllers.h"

namespace swarmbt::sim {
namespace {

std::string run(const std::string& args) {
  const std::string out = ::testing::TempDir() + "/swarmbt_simtask_" + std::to_string(::getpid());
  const std::string command = std::string(SWARMBT_EXE) + " simulate " + std::string(SWARMBT_SOURCE_DIR) +
                              "/examples/controllers/transport.xml " + args + " >" + out + " 2>/dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return bt::readTextFile(out).value_or("");
}

std::string fixed3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

TEST(SimulateTask, TextAndJsonGiveTheLibrarysTaskObjective) {
  const auto explore = testing::TreeFactory::fromText(testing::kExplorationXml);
  const auto transport = testing::TreeFactory::fromFile("examples/controllers/transport.xml");
  std::vector<Evaluation> expected;
  for (std::uint64_t seed : {2, 3}) expected.push_back(evaluate(thesisScenario(), explore.factory(), transport.factory(), seed));
  const MeanEvaluation m = mean(expected);
  ASSERT_GT(m.task, 0.6);  // the reference controller delivers

  const std::string text = run("--seed 2 --runs 2");
  for (const Evaluation& e : expected) {
    EXPECT_NE(text.find("seed " + std::to_string(e.seed) + ": F " + fixed3(e.fitness) + "  normalised " +
                        fixed3(e.normalised) + "  lifted " + std::to_string(e.lifted) + "/3  delivered " +
                        std::to_string(e.delivered) + "/3  task " + fixed3(e.task) + "\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("f3 " + fixed3(e.loads[0].f3) + "  task " + fixed3(e.loads[0].task) + "  lifted"),
              std::string::npos)
        << text;
  }
  EXPECT_NE(text.find("  task " + fixed3(m.task) + "\n", text.find("mean of 2 runs")), std::string::npos) << text;

  const std::string json = run("--seed 2 --runs 2 --json");
  for (const Evaluation& e : expected) {
    EXPECT_NE(json.find("\"delivered\":" + std::to_string(e.delivered) + ",\"task\":" + formatShortest(e.task) +
                        ",\"loads\":[{\"id\":1,"),
              std::string::npos)
        << json;
    EXPECT_NE(json.find(",\"progress\":" + formatShortest(e.loads[2].progress) + ",\"task\":" +
                        formatShortest(e.loads[2].task) + "}]"),
              std::string::npos)
        << json;
  }
  EXPECT_NE(json.find(",\"task\":" + formatShortest(m.task) + "}}\n"), std::string::npos) << json;
}

}  // namespace
}  // namespace swarmbt::sim
