// `swarmbt evolve` end to end with the real simulator on a tiny scenario
// (tests/data/gp/tiny.xml): the output folder, flags over the configuration file, errors, and
// kill -9 at arbitrary moments followed by --resume giving exactly the uninterrupted run.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <thread>

#include "gp/frame.h"
#include "gp_fixture.h"
#include "xml/builder.h"
#include "xml/tree_document.h"

extern char** environ;

namespace swarmbt {
namespace {

namespace fs = std::filesystem;
using test_support::freshDir;
using test_support::readFile;

const std::string kExe = SWARMBT_EXE;
const std::string kData = std::string(SWARMBT_SOURCE_DIR) + "/tests/data/gp";

struct Result {
  int status;
  std::string err;
};

/// `swarmbt ARGS` (stdout discarded unless `out` is given).
Result swarmbt(const std::string& args, const fs::path& out = "/dev/null") {
  // A file of its own per call: ctest runs the tests of this program in parallel.
  static int calls = 0;
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const fs::path err = fs::path(::testing::TempDir()) /
                       ("swarmbt_cmd_" + test + "_" + std::to_string(++calls) + "_stderr.txt");
  const std::string command = kExe + " " + args + " >" + out.string() + " 2>" + err.string();
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, readFile(err)};
}

Result evolve(const std::string& args) {
  // A file of its own per call: ctest runs the tests of this program in parallel.
  static int calls = 0;
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const fs::path err = fs::path(::testing::TempDir()) /
                       ("swarmbt_gp_" + test + "_" + std::to_string(++calls) + "_stderr.txt");
  const std::string command = kExe + " evolve " + args + " >/dev/null 2>" + err.string();
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, readFile(err)};
}

pid_t spawnEvolve(const std::vector<std::string>& args) {
  std::vector<std::string> all{kExe, "evolve"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, kExe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

std::string csvWithoutSeconds(const fs::path& dir) {
  return test_support::withoutSecondsColumn(readFile(dir / "generations.csv"));
}

bool complete(const fs::path& dir, int generations) {
  return readFile(dir / "state.xml").find("generation=\"" + std::to_string(generations - 1) + "\"") != std::string::npos;
}

void expectSameRun(const fs::path& a, const fs::path& b, int generations) {
  EXPECT_EQ(csvWithoutSeconds(a), csvWithoutSeconds(b));
  EXPECT_EQ(readFile(a / "best.xml"), readFile(b / "best.xml"));
  for (int g = 0; g < generations; ++g) {
    char name[64];
    std::snprintf(name, sizeof name, "population/gen-%04d.xml", g);
    EXPECT_EQ(readFile(a / name), readFile(b / name)) << name;
  }
}

TEST(EvolveCommandTest, WritesACompleteRunFolder) {
  const fs::path dir = freshDir("cli_run");
  const Result r = evolve("--config " + kData + "/tiny.xml --out " + dir.string() + " --generations 4 --threads 1");
  ASSERT_EQ(r.status, 0) << r.err;
  // One progress line per generation, with best and mean fitness and the time left.
  EXPECT_NE(r.err.find("evolve: generation 0 (1/4)  best "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("evolve: generation 3 (4/4)  best "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" left\n"), std::string::npos) << r.err;
  for (const char* f : {"config.xml", "scenario.xml", "generations.csv", "best.xml", "state.xml",
                        "population/gen-0000.xml", "population/gen-0003.xml"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "population/gen-0004.xml"));
  // The effective configuration: flags over the file, the scenario copied into the folder.
  const std::string config = readFile(dir / "config.xml");
  EXPECT_NE(config.find("<run generations=\"4\" population=\"8\" evals=\"2\" threads=\"1\" seed=\"3\" budget=\"0\"/>"),
            std::string::npos)
      << config;
  EXPECT_NE(config.find("<scenario file=\"scenario.xml\" t_sim=\"12.000\" t_explore=\"1.000\"/>"), std::string::npos)
      << config;
  EXPECT_NE(readFile(dir / "scenario.xml").find("<Times explore=\"1\" control=\"12\"/>"), std::string::npos);
  // best.xml is a framed controller `check` accepts as it is.
  const fs::path out = dir / "check_output.txt";
  const std::string check = kExe + " check " + (dir / "best.xml").string() + " >" + out.string() + " 2>&1";
  EXPECT_EQ(std::system(check.c_str()), 0) << readFile(out);
  bt::Diagnostics problems;
  const auto best = xml::readTreeFile((dir / "best.xml").string(), test_support::library(), problems);
  ASSERT_TRUE(best) << bt::formatAll(problems);
  EXPECT_NE(gp::evolvedPart(*best->mainBody()), nullptr);
  const std::string csv = readFile(dir / "generations.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // the header and generations 0..3
}

TEST(EvolveCommandTest, KilledAtAnyMomentAndResumedGivesTheUninterruptedRun) {
  const int generations = 12;
  const fs::path straight = freshDir("cli_straight"), killed = freshDir("cli_killed");
  ASSERT_EQ(evolve("--config " + kData + "/tiny.xml --out " + straight.string()).status, 0);
  // Start, then kill -9 after a growing delay and resume, again and again (with changing
  // thread counts), until the run is complete.
  pid_t pid = spawnEvolve({"--config", kData + "/tiny.xml", "--out", killed.string(), "--threads", "1"});
  ASSERT_GT(pid, 0);
  int kills = 0;
  for (int attempt = 0; attempt < 150 && !complete(killed, generations); ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5 + (attempt * 7) % 60));
    if (::kill(pid, SIGKILL) == 0) ++kills;
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (complete(killed, generations)) break;
    // The same command with --resume added: it starts the run if the kill came before it began.
    pid = spawnEvolve({"--config", kData + "/tiny.xml", "--out", killed.string(), "--resume", "--threads",
                       attempt % 2 ? "1" : "2"});
    ASSERT_GT(pid, 0);
  }
  if (!complete(killed, generations)) {  // a very slow machine: finish without interruptions
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    ASSERT_EQ(evolve("--config " + kData + "/tiny.xml --out " + killed.string() + " --resume").status, 0);
  }
  EXPECT_GT(kills, 0);
  RecordProperty("kills", kills);
  expectSameRun(straight, killed, generations);
}

TEST(EvolveCommandTest, ResumeExtendsARunAndRefusesChangedParameters) {
  const fs::path straight = freshDir("cli_long"), extended = freshDir("cli_extended");
  ASSERT_EQ(evolve("--config " + kData + "/tiny.xml --out " + straight.string() + " --generations 6").status, 0);
  ASSERT_EQ(evolve("--config " + kData + "/tiny.xml --out " + extended.string() + " --generations 3").status, 0);
  const Result r = evolve("--out " + extended.string() + " --resume --generations 6 --threads 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("resuming"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("evolve: generation 2 "), std::string::npos) << r.err;  // not redone
  EXPECT_NE(r.err.find("evolve: generation 3 (4/6)"), std::string::npos) << r.err;
  expectSameRun(straight, extended, 6);

  const Result changed = evolve("--out " + extended.string() + " --resume --population 9");
  EXPECT_EQ(changed.status, 1);
  EXPECT_EQ(changed.err, "swarmbt evolve: the run in " + extended.string() +
                             " was made with other options: they give <run generations=\"6\" population=\"9\" "
                             "evals=\"4\" threads=\"1\" seed=\"1\" budget=\"0\"/> where " +
                             (extended / "config.xml").string() +
                             " has <run generations=\"6\" population=\"8\" evals=\"2\" threads=\"1\" seed=\"3\" budget=\"0\"/>; "
                             "resume with the options that started it, or with --out and --resume alone\n");
  const Result sameOptions =
      evolve("--config " + kData + "/tiny.xml --out " + extended.string() + " --resume --generations 7");
  EXPECT_EQ(sameOptions.status, 0) << sameOptions.err;
  EXPECT_NE(sameOptions.err.find("evolve: generation 6 (7/7)"), std::string::npos) << sameOptions.err;
  const Result done = evolve("--out " + extended.string() + " --resume");
  EXPECT_EQ(done.status, 0) << done.err;
  EXPECT_NE(done.err.find("is complete (7 generations)"), std::string::npos) << done.err;
}

TEST(EvolveCommandTest, StartsFromASeedTree) {
  const fs::path dir = freshDir("cli_seed");
  const Result r = evolve("--config " + kData + "/tiny.xml --seed-tree " + std::string(SWARMBT_SOURCE_DIR) +
                          "/examples/gp/seed.xml --out " + dir.string() + " --generations 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("from a seed tree"), std::string::npos) << r.err;
  const std::string pop = readFile(dir / "population/gen-0000.xml");
  EXPECT_NE(pop.find("<individual index=\"0\" origin=\"seed\""), std::string::npos);
  EXPECT_NE(pop.find("<individual index=\"7\" origin=\"variant\""), std::string::npos);
  EXPECT_EQ(pop.find("<Avoidance/>"), std::string::npos);  // the frame was removed
  // The seed is embedded in config.xml, so the folder alone can be resumed.
  EXPECT_NE(readFile(dir / "config.xml").find("<seed_tree>\n    <ReactiveFallback>\n      <ReactiveSequence>\n"
                                               "        <Porter arg0=\"15.875\"/>"),
            std::string::npos);
}

TEST(EvolveCommandTest, WarnsOfSeedTreeNodesOutsideThePrimitiveSet) {
  const fs::path dir = freshDir("cli_seed_outside");
  const Result r = evolve("--config " + kData + "/tiny_behaviours.xml --seed-tree " + std::string(SWARMBT_SOURCE_DIR) +
                          "/examples/controllers/transport.xml --out " + dir.string() + " --generations 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("evolve: warning: the seed tree uses Ifprob, Mulav, Ifsect, Sequence, Repeat, which the "
                       "primitive set does not have: the operators keep them where they are but never make new ones\n"),
            std::string::npos)
      << r.err;
  const Result clean = evolve("--config " + kData + "/tiny_behaviours.xml --seed-tree " + std::string(SWARMBT_SOURCE_DIR) +
                              "/examples/gp/seed.xml --out " + freshDir("cli_seed_inside").string() + " --generations 1");
  ASSERT_EQ(clean.status, 0) << clean.err;
  EXPECT_EQ(clean.err.find("warning"), std::string::npos) << clean.err;
}

TEST(EvolveCommandTest, ErrorsAreOneLineWithExitStatusOne) {
  const fs::path dir = freshDir("cli_errors");
  Result r = evolve("--config " + kData + "/tiny.xml --out " + (dir / "fresh").string() + " --generations 1");
  ASSERT_EQ(r.status, 0) << r.err;
  r = evolve("--config " + kData + "/tiny.xml --out " + (dir / "fresh").string() + " --generations 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "swarmbt evolve: " + (dir / "fresh").string() +
                       " already holds a run; continue it with --resume or choose another --out\n");
  const fs::path bad = dir / "bad.xml";
  test_support::writeFile(bad, "<evolution>\n  <run population=\"zero\"/>\n</evolution>\n");
  r = evolve("--config " + bad.string() + " --out " + (dir / "run").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, bad.string() + ":2: /evolution/run: population must be an integer in 1..1000000, got \"zero\"\n");
  const fs::path deep = dir / "deep.xml";
  test_support::writeFile(deep, "<BehaviorTree><Inverter><Inverter><Stop/></Inverter></Inverter></BehaviorTree>");
  test_support::writeFile(dir / "shallow.xml", "<evolution><depth init_min=\"0\" init_max=\"1\" max=\"1\"/></evolution>");
  r = evolve("--config " + (dir / "shallow.xml").string() + " --seed-tree " + deep.string() + " --out " +
             (dir / "run2").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, deep.string() + ": the seed tree has depth 2 (without the frame), more than the maximum depth 1\n");
  EXPECT_NE(evolve("--generations 3").status, 0);  // --out is required (CLI11)
}

/// The mean of the "fitness" figure of `simulate --json` output's runs.
double simulatedFitness(const std::string& json) {
  const std::string key = "\"mean\":{\"fitness\":";
  const auto at = json.find(key);
  return at == std::string::npos ? std::nan("") : std::stod(json.substr(at + key.size()));
}

TEST(EvolveCommandTest, ExtractTakesOutAnIndividualThatSimulatesAsItsFitnessSays) {
  const fs::path dir = freshDir("cli_extract");
  const Result r = evolve("--config " + kData + "/tiny.xml --seed-tree " + std::string(SWARMBT_SOURCE_DIR) +
                          "/examples/gp/seed.xml --out " + dir.string() + " --generations 1 --threads 1");
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path population = dir / "population/gen-0000.xml";
  const std::string text = readFile(population);
  const std::smatch seeds = [&] {
    std::smatch m;
    std::regex_search(text, m, std::regex("seeds=\"([0-9]+) ([0-9]+)\""));
    return m;
  }();
  ASSERT_EQ(seeds.size(), 3u) << text;
  // Every individual, framed, gives on the generation's two seeds the mean fitness written beside it.
  int differentFromMinusOne = 0;
  for (int index = 0; index < 8; ++index) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(text, m, std::regex("index=\"" + std::to_string(index) +
                                                      "\" origin=\"[a-z]+\" fitness=\"([-0-9.]+)\"")));
    const double written = std::stod(m[1]);
    differentFromMinusOne += written != -1.0;
    const fs::path controller = dir / ("individual-" + std::to_string(index) + ".xml");
    const Result x = swarmbt("extract " + population.string() + " --index " + std::to_string(index) + " -o " +
                             controller.string());
    ASSERT_EQ(x.status, 0) << x.err;
    EXPECT_EQ(readFile(controller).rfind("<!-- swarmbt extract: individual " + std::to_string(index) +
                                             " of generation 0 (" + population.string() + "), origin ",
                                         0),
              0u)
        << readFile(controller);
    double sum = 0.0;
    for (int s = 1; s <= 2; ++s) {
      const fs::path json = dir / "simulate.json";
      ASSERT_EQ(swarmbt("simulate " + controller.string() + " --scenario " + (dir / "scenario.xml").string() +
                            " --seed " + seeds[s].str() + " --runs 1 --json",
                        json)
                    .status,
                0);
      sum += simulatedFitness(readFile(json));
    }
    EXPECT_NEAR(sum / 2, written, 5e-7) << "individual " << index;
  }
  EXPECT_GT(differentFromMinusOne, 0);  // the comparison has something to compare
  // The seed itself (index 0) comes out as the seed tree was, frame and all.
  bt::Diagnostics problems;
  const auto seed = xml::readTreeFile(std::string(SWARMBT_SOURCE_DIR) + "/examples/gp/seed.xml",
                                      test_support::library(), problems);
  const auto first = xml::readTreeFile((dir / "individual-0.xml").string(), test_support::library(), problems);
  ASSERT_TRUE(seed && first) << bt::formatAll(problems);
  EXPECT_EQ(gp::Genome(*gp::evolvedPart(*first->mainBody())).text(test_support::library()),
            gp::unframed(*seed->mainBody())->text(test_support::library()));
}

TEST(EvolveCommandTest, ExtractErrorsNameTheFileAndLine) {
  const fs::path dir = freshDir("cli_extract_errors");
  const fs::path population = dir / "gen-0000.xml";
  test_support::writeFile(population,
                          "<population generation=\"0\">\n"
                          "  <individual index=\"0\" fitness=\"1\" normalised=\"0.5\">\n    <Stop/>\n  </individual>\n"
                          "  <individual index=\"1\" fitness=\"1\" normalised=\"0.5\">\n    <Itme/>\n  </individual>\n"
                          "  <individual index=\"2\" fitness=\"1\" normalised=\"0.5\"/>\n"
                          "</population>\n");
  Result r = swarmbt("extract " + population.string() + " --index 7");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, population.string() + ":1: /population: no individual with index 7: it holds 3 individuals, "
                                         "indices 0..2\n");
  r = swarmbt("extract " + population.string() + " --index 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(population.string() + ":6: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Itme"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean Item?"), std::string::npos) << r.err;
  r = swarmbt("extract " + population.string() + " --index 2");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, population.string() + ":8: /population/individual[index=2]: the individual holds no tree\n");
  r = swarmbt("extract " + (dir / "missing.xml").string() + " --index 0");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind((dir / "missing.xml").string() + ": ", 0), 0u) << r.err;
  r = swarmbt("extract " + std::string(SWARMBT_SOURCE_DIR) + "/examples/gp/deliver.xml --index 0");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(": /evolution: not a population file (population/gen-NNNN.xml) or a state.xml: its root is "
                       "<evolution>, not <population> or <evolution_state>\n"),
            std::string::npos)
      << r.err;
  r = swarmbt("extract " + population.string() + " --index 0 -o " + population.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("the output"), std::string::npos) << r.err;
  const fs::path good = dir / "stop.xml";
  r = swarmbt("extract " + population.string() + " --index 0 -o " + good.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(readFile(good).find("<ReactiveFallback>\n      <Avoidance/>\n      <Stop/>\n    </ReactiveFallback>"),
            std::string::npos)
      << readFile(good);
  // No origin attribute: the comment leaves it out.
  EXPECT_EQ(readFile(good).find("origin"), std::string::npos) << readFile(good);
}

}  // namespace
}  // namespace swarmbt
