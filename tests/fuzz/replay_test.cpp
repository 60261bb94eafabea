// The fuzz targets' inputs in the normal test suite (issue 10): every seed of fuzz/corpus/
// and every input a fuzz run once found a problem with (fuzz/regressions/) goes through the
// same reader and properties as the libFuzzer targets (fuzz/fuzz_checks.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bt/limits.h"
#include "fuzz/fuzz_checks.h"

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

TEST(FuzzReplayTest, GoodAndBadTreesKeepTheProperties) {
  EXPECT_FALSE(fuzz::checkTreeInput("<BehaviorTree><AlwaysSuccess/></BehaviorTree>"));
  EXPECT_FALSE(fuzz::checkTreeInput("<BehaviorTree><Nope/></BehaviorTree>"));
}

}  // namespace
}  // namespace swarmbt
