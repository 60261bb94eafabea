// The fuzz targets' inputs in the normal test suite (issue 10): every seed of fuzz/corpus/
// and every input a fuzz run once found a problem with (fuzz/regressions/) goes through the
// same reader and properties as the libFuzzer targets (fuzz/fuzz_checks.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bt/limits.h"
#include "fuzz/cli_checks.h"
#include "fuzz/fuzz_checks.h"
#include "sim/scenario.h"

namespace swarmbt {
namespace {

namespace fs = std::filesystem;

using Check = fuzz::Failure (*)(std::string_view);

/// Runs every file of fuzz/corpus/TARGET and fuzz/regressions/TARGET; returns how many.
int replay(const std::string& target, Check check) {
  fuzz::setFuzzLimits();
  int files = 0;
  for (const char* folder : {"corpus", "regressions"}) {
    const fs::path dir = fs::path(SWARMBT_SOURCE_DIR) / "fuzz" / folder / target;
    if (!fs::exists(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      const auto failure = check(text.str());
      EXPECT_FALSE(failure) << entry.path() << ": " << *failure;
      ++files;
    }
  }
  bt::setLimits({});
  return files;
}

TEST(FuzzReplayTest, Tree) { EXPECT_GE(replay("tree", fuzz::checkTreeInput), 5); }
TEST(FuzzReplayTest, Library) { EXPECT_GE(replay("library", fuzz::checkLibraryInput), 2); }
TEST(FuzzReplayTest, Scenario) { EXPECT_GE(replay("scenario", fuzz::checkScenarioInput), 5); }
TEST(FuzzReplayTest, Config) { EXPECT_GE(replay("config", fuzz::checkConfigInput), 2); }
TEST(FuzzReplayTest, Trace) { EXPECT_GE(replay("trace", fuzz::checkTraceInput), 2); }
TEST(FuzzReplayTest, Generator) { EXPECT_GE(replay("generator", fuzz::checkGeneratorInput), 7); }
TEST(FuzzReplayTest, Cli) { EXPECT_GE(replay("cli", fuzz::checkCliInput), 12); }

TEST(FuzzReplayTest, TheGeneratorTargetMakesScenariosOfEveryPorterCount) {
  // Bytes to a scenario: an arena, then up to four grids or scatters.
  const std::string text = fuzz::generatorScenario(std::string("\x00\x07\x06\x00\x00\x00\x40\x40\x00\x02\x02\x80", 12));
  EXPECT_EQ(text,
            "<Scenario seed=\"7\">\n  <Arena width=\"5\" height=\"5\"/>\n"
            "  <Robots count=\"4\" xmin=\"1\" xmax=\"2\" ymin=\"-1\" ymax=\"1\"/>\n"
            "  <Times explore=\"0\" control=\"1\"/>\n"
            "  <LoadGrid porters=\"8\" columns=\"3\" rows=\"3\" xmin=\"-2.5\" xmax=\"-0.8706\" ymin=\"-2.5\" ymax=\"-0.8706\" angle=\"0.01255\"/>\n"
            "</Scenario>\n");
  // A 40 m arena and a scatter of 4 loads of each porter count over most of it: each reads.
  for (int porters = 2; porters <= 8; ++porters) {
    const std::string bytes = std::string("\xff\x01", 2) + static_cast<char>(porters - 2) +
                              std::string("\x00\x00\x00\xff\xff\x01\x03\x80\x00\x10", 10);
    EXPECT_FALSE(fuzz::checkGeneratorInput(bytes)) << porters;
    bt::Diagnostics out;
    const auto s = sim::readScenarioText(fuzz::generatorScenario(bytes), "g.xml", out);
    ASSERT_TRUE(s) << porters << ": " << bt::formatAll(out) << fuzz::generatorScenario(bytes);
    ASSERT_EQ(s->loads.size(), 4u) << porters;
    EXPECT_EQ(s->loads[0].porters, porters);
  }
}

TEST(FuzzReplayTest, GoodAndBadTreesKeepTheProperties) {
  EXPECT_FALSE(fuzz::checkTreeInput("<BehaviorTree><AlwaysSuccess/></BehaviorTree>"));
  EXPECT_FALSE(fuzz::checkTreeInput("<BehaviorTree><Nope/></BehaviorTree>"));
}

}  // namespace
}  // namespace swarmbt
