// The command-line fuzz target's pieces (issue 29): the bytes' command lines and their bounds,
// the scratch folder, and the check of the whole program, without libFuzzer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "app/command.h"
#include "bt/diagnostic.h"
#include "fuzz/cli_arguments.h"
#include "fuzz/cli_checks.h"
#include "fuzz/cli_sandbox.h"
#include "gp/config.h"
#include "sim/scenario.h"

namespace swarmbt {
namespace {

namespace fs = std::filesystem;
using fuzz::CommandLine;

/// The byte of a word of the vocabulary.
std::string word(const std::string& w) {
  const auto& words = fuzz::cliVocabulary();
  const auto at = std::find(words.begin(), words.end(), w);
  EXPECT_NE(at, words.end()) << w;
  return std::string(1, static_cast<char>(at - words.begin()));
}

TEST(CliFuzzTest, BytesAreWordsOfTheVocabularyRawWordsJoinsAndNumbers) {
  EXPECT_LT(fuzz::cliVocabulary().size(), std::size_t{fuzz::kNumber});  // one byte a word
  const std::string bytes = word("check") + word("examples/trees/exploration.xml") + "\xfe\x05../ab" + "\xff" +
                            word("fmt") + "\xfd" + word("--library") + word("-") + "\xfd" + word("fmt") + word("-") +
                            "\xfc\x03" + std::string(7, '\0') + "\x07" + "\xff" + word("tick") + "\xff" + word("check");
  const std::vector<CommandLine> expected = {
      {"check", "examples/trees/exploration.xml", ".__ab"},  // nothing outside the scratch folder
      {"fmt", "--library=-", "fmt", "-993"},                 // only an option takes =VALUE
      {"tick"}};                                             // three command lines at most
  EXPECT_EQ(fuzz::cliCommands(bytes), expected);
  EXPECT_EQ(fuzz::cliCommands(fuzz::cliBytes(expected)), expected);
}

TEST(CliFuzzTest, TheWorkIsBounded) {
  const auto bounded = [](const CommandLine& c) { return fuzz::cliCommands(fuzz::cliBytes({c})).front(); };
  EXPECT_EQ(bounded({"simulate", "t.xml", "--runs", "1000", "--threads=+64", "--runs=x"}),
            (CommandLine{"simulate", "--scenario", "examples/scenarios/thesis.xml", "t.xml", "--runs", "2", "--threads=2",
                         "--runs=x"}));
  EXPECT_EQ(bounded({"evolve", "--out", "run", "--generations", "9", "--population", "9", "--evals", "9"}),
            (CommandLine{"evolve", "--config", "tests/data/gp/tiny.xml", "--out", "run", "--generations", "2",
                         "--population", "4", "--evals", "2"}));
  EXPECT_EQ(bounded({"robustness", "t.xml", "--scenario=s.xml", "--values", "0,1,2,3,4", "--axis", "loss"}),
            (CommandLine{"robustness", "--runs", "2", "t.xml", "--scenario=s.xml", "--values", "0,1,2", "--axis", "loss"}));
  EXPECT_EQ(bounded({"tick", "t.xml", "--ticks", "100000000"}), (CommandLine{"tick", "t.xml", "--ticks", "100"}));
  EXPECT_EQ(bounded({"plot", "run", "-o", "/dev/null", "--png"}), (CommandLine{"plot", "run", "-o", "/dev/null"}));
  // /dev/full reads endlessly: an output alone keeps it.
  const std::string join = "\xfd";
  EXPECT_EQ(fuzz::cliCommands(word("fmt") + word("-i") + word("/dev/full") + join + word("--library") + word("/dev/full") +
                              word("-o") + word("/dev/full") + join + word("--svg") + word("/dev/full")),
            (std::vector<CommandLine>{{"fmt", "-i", "/dev/null", "--library=/dev/null", "-o", "/dev/full", "--svg=/dev/full"}}));
  // An option after "--" is an argument: the scenario still comes first.
  EXPECT_EQ(bounded({"simulate", "--", "--scenario"}),
            (CommandLine{"simulate", "--scenario", "examples/scenarios/thesis.xml", "--", "--scenario"}));
}

TEST(CliFuzzTest, FileNamesArePositionalsAndPathOptionValues) {
  EXPECT_EQ(fuzz::cliFileNames({"check", "a.xml", "--set", "x", "-o", "b", "--svg=c", "--title=d", "--", "-e"}),
            (std::vector<std::string>{"check", "a.xml", "b", "c", "-e"}));
}

TEST(CliFuzzTest, TheScratchFolderHoldsShortCopiesAndIsPutBack) {
  fuzz::CliSandbox box;
  const fs::path work = box.work();
  int scenarios = 0, configs = 0;
  for (const auto& e : fs::recursive_directory_iterator(work)) {
    if (!e.is_regular_file() || e.path().extension() != ".xml") continue;
    bt::Diagnostics ignored;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    if (text.str().find("<Scenario") != std::string::npos) {
      if (const auto s = sim::readScenarioFile(e.path().string(), ignored)) {
        EXPECT_LE(s->t_explore_s + s->t_sim_s, 0.6) << e.path();
        ++scenarios;
      }
    } else if (text.str().find("<evolution") != std::string::npos) {
      const auto c = gp::readConfigFile(e.path().string(), ignored);
      ASSERT_TRUE(c) << e.path() << bt::formatAll(ignored);
      EXPECT_LE(c->generations, 2) << e.path();
      EXPECT_LE(c->population * c->evals, 8) << e.path();
      EXPECT_LE(c->validation_seeds + c->final_seeds, 4) << e.path();
      ++configs;
    }
  }
  EXPECT_GE(scenarios, 10);
  EXPECT_GE(configs, 8);  // examples/gp/, tiny.xml and the run folders' config.xml
  EXPECT_FALSE(fs::exists(work / "examples/scenarios/swarm1024.xml"));

  const std::string original = [&] {
    std::ifstream in(work / "examples/trees/exploration.xml");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  std::ofstream(work / "examples/trees/exploration.xml") << "changed";
  fs::create_directories(work / "run/population");
  std::ofstream(work / "run/population/gen-0000.xml") << "new";
  std::ofstream(work.parent_path() / "beside.xml") << "outside";
  const auto outside = box.restore();
  ASSERT_TRUE(outside);
  EXPECT_NE(outside->find("beside.xml"), std::string::npos) << *outside;
  EXPECT_FALSE(fs::exists(work / "run"));
  EXPECT_FALSE(fs::exists(work.parent_path() / "beside.xml"));
  std::ifstream in(work / "examples/trees/exploration.xml");
  std::stringstream back;
  back << in.rdbuf();
  EXPECT_EQ(back.str(), original);
  EXPECT_FALSE(box.restore());
}

TEST(CliFuzzTest, TheWholeProgramKeepsItsProperties) {
  const fs::path before = fs::current_path();
  for (const std::vector<CommandLine>& commands : std::vector<std::vector<CommandLine>>{
           {{"check", "examples/trees/exploration.xml"}},
           {{"fmt", "tests/data/groot/bad_syntax.xml"}},
           {{"simulate", "examples/controllers/transport.xml", "--trace", "out.jsonl"}, {"replay", "out.jsonl", "-o", "out.html"}},
           {{"tick", "examples/trees/exploration.xml", "--set", std::string(5000, 'x')}},
           {{"--version"}, {"--help"}, {}}}) {
    const auto failure = fuzz::checkCliInput(fuzz::cliBytes(commands));
    EXPECT_FALSE(failure) << *failure;
    EXPECT_EQ(fs::current_path(), before);
  }
}

TEST(CliFuzzTest, TheSeedsRunEverySubcommand) {
  std::set<std::string> commands;
  for (const auto& e : fs::directory_iterator(fs::path(SWARMBT_SOURCE_DIR) / "fuzz/corpus/cli")) {
    if (e.path().filename() == "README.md") continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    for (const CommandLine& c : fuzz::cliCommands(bytes.str()))
      for (const std::string& w : c)
        if (!w.starts_with("-")) {
          commands.insert(w);  // the first word that is not an option names the subcommand
          break;
        }
  }
  for (const app::Command& c : app::commands()) EXPECT_TRUE(commands.contains(c.name)) << c.name;
}

}  // namespace
}  // namespace swarmbt
