// `mpirun -n K swarmbt evolve` (issue 13, docs/cluster.md) on localhost with the tiny scenario
// of tests/data/gp/tiny.xml: the same run as one process whatever K and the threads per rank,
// --resume across rank counts, a killed worker and a hung worker. Built only with MPI.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "tests/gp/gp_fixture.h"

extern char** environ;

namespace swarmbt {
namespace {

namespace fs = std::filesystem;
using test_support::freshDir;
using test_support::readFile;

const std::string kExe = SWARMBT_EXE;
const std::string kMpirun = SWARMBT_MPIRUN;
const std::string kTiny = std::string(SWARMBT_SOURCE_DIR) + "/tests/data/gp/tiny.xml";

std::vector<std::string> mpirun(int ranks) {
  return {kMpirun, "--allow-run-as-root", "--oversubscribe", "-n", std::to_string(ranks), kExe};
}

/// Runs a command line; its exit status (−1 if it did not exit).
int run(std::vector<std::string> args, const fs::path& err = "/dev/null") {
  std::string command;
  for (const auto& a : args) command += "'" + a + "' ";
  command += ">/dev/null 2>'" + err.string() + "'";
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

void expectSameRun(const fs::path& a, const fs::path& b, int generations) {
  EXPECT_EQ(test_support::withoutSecondsColumn(readFile(a / "generations.csv")),
            test_support::withoutSecondsColumn(readFile(b / "generations.csv")));
  EXPECT_EQ(readFile(a / "best.xml"), readFile(b / "best.xml"));
  for (int g = 0; g < generations; ++g) {
    char name[64];
    std::snprintf(name, sizeof name, "population/gen-%04d.xml", g);
    EXPECT_EQ(readFile(a / name), readFile(b / name)) << name;
  }
}

std::vector<std::string> evolve(const fs::path& out, int generations, int threads) {
  return {"evolve", "--config", kTiny, "--out", out.string(), "--generations", std::to_string(generations),
          "--threads", std::to_string(threads)};
}

TEST(MpiEvolve, AnyRankCountGivesTheOneProcessRun) {
  const fs::path local = freshDir("mpi_local"), three = freshDir("mpi_three"), two = freshDir("mpi_two");
  ASSERT_EQ(run(std::vector<std::string>{kExe} + evolve(local, 6, 1)), 0);
  const fs::path err = three / "../mpi_three.err";
  ASSERT_EQ(run(mpirun(3) + evolve(three, 6, 1), err), 0) << readFile(err);
  ASSERT_EQ(run(mpirun(2) + evolve(two, 6, 2)), 0);
  expectSameRun(local, three, 6);
  expectSameRun(local, two, 6);
  // Progress names the ranks and the simulations per second.
  EXPECT_NE(readFile(err).find("evolve: MPI: 3 ranks, "), std::string::npos) << readFile(err);
  EXPECT_NE(readFile(err).find(" simulations/s in the last evaluation ("), std::string::npos);
}

TEST(MpiEvolve, ResumeContinuesWithAnotherRankCount) {
  const fs::path local = freshDir("mpi_resume_local"), split = freshDir("mpi_resume_split");
  ASSERT_EQ(run(std::vector<std::string>{kExe} + evolve(local, 6, 1)), 0);
  ASSERT_EQ(run(mpirun(2) + evolve(split, 3, 1)), 0);
  ASSERT_EQ(run(mpirun(3) + std::vector<std::string>{"evolve", "--out", split.string(), "--resume", "--generations", "6"}), 0);
  expectSameRun(local, split, 6);
}

pid_t spawn(const std::vector<std::string>& args, const fs::path& err) {
  std::vector<std::string> all = args;
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, all[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

/// The pid of the swarmbt process of MPI rank `rank` writing to `out` (−1: none yet).
pid_t rankProcess(int rank, const fs::path& out) {
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string cmdline = readFile(entry.path() / "cmdline"), env = readFile(entry.path() / "environ");
    if (cmdline.find(out.string()) == std::string::npos || cmdline.find(kMpirun) != std::string::npos) continue;
    if (env.find(std::string("OMPI_COMM_WORLD_RANK=") + std::to_string(rank) + '\0') != std::string::npos)
      return static_cast<pid_t>(std::stoi(name));
  }
  return -1;
}

int lines(const fs::path& file) {
  const std::string text = readFile(file);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

/// The pid of rank `rank` of the job writing to `out`, once `generations` rows are written.
pid_t rankOnceRunning(int rank, const fs::path& out, int generations) {
  pid_t worker = -1;
  for (int k = 0; k < 600 && (worker < 0 || lines(out / "generations.csv") < generations); ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (worker < 0) worker = rankProcess(rank, out);
  }
  return worker;
}

TEST(MpiEvolve, AKilledWorkerIsReportedAndResumeFinishesTheRun) {
  const int generations = 150;
  const fs::path local = freshDir("mpi_kill_local"), killed = freshDir("mpi_kill");
  const fs::path err = killed.string() + ".err";
  ASSERT_EQ(run(std::vector<std::string>{kExe} + evolve(local, generations, 1)), 0);
  const pid_t job = spawn(mpirun(3) + evolve(killed, generations, 1), err);
  ASSERT_GT(job, 0);
  const pid_t worker = rankOnceRunning(1, killed, 10);
  ASSERT_GT(worker, 0);
  ASSERT_LT(lines(killed / "generations.csv"), generations + 1) << "the run ended before the kill";
  ::kill(worker, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(job, &status, 0), job);
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  // Rank 0 says what happened when the launcher stops it with SIGTERM. Open MPI may instead tear
  // the job down before rank 0's last line is forwarded; then its own notice names the dead rank.
  const std::string said = readFile(err);
  EXPECT_TRUE(said.find("swarmbt evolve: the MPI job was stopped (a rank died, or the launcher was interrupted); "
                        "every finished generation is saved in " +
                        killed.string() + ": continue with --resume") != std::string::npos ||
              said.find("process rank 1 with PID") != std::string::npos)
      << said;
  ASSERT_EQ(run({kExe, "evolve", "--out", killed.string(), "--resume", "--threads", "2"}), 0);
  expectSameRun(local, killed, generations);
}

TEST(MpiEvolve, AHungWorkerIsReportedByRankZero) {
  const fs::path hung = freshDir("mpi_hung");
  const fs::path err = hung.string() + ".err";
  const pid_t job = spawn(mpirun(3) + evolve(hung, 400, 1) + std::vector<std::string>{"--mpi-timeout", "1"}, err);
  ASSERT_GT(job, 0);
  const pid_t worker = rankOnceRunning(2, hung, 5);
  ASSERT_GT(worker, 0);
  ::kill(worker, SIGSTOP);  // alive, but never answers again
  const std::string want = "swarmbt evolve: MPI rank 2 has not answered for 1 s";
  for (int k = 0; k < 500 && readFile(err).find(want) == std::string::npos; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_NE(readFile(err).find(want), std::string::npos) << readFile(err);
  EXPECT_NE(readFile(err).find("the finished generations are saved: continue with --resume"), std::string::npos);
  ::kill(worker, SIGKILL);
  ::kill(worker, SIGCONT);
  ::kill(job, SIGKILL);  // Open MPI's launcher may wait for the stopped process
  int status = 0;
  ::waitpid(job, &status, 0);
}

/// stdout of a command line.
std::string output(const std::vector<std::string>& args) {
  std::string command;
  for (const auto& a : args) command += "'" + a + "' ";
  command += "2>/dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  std::string out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  EXPECT_EQ(::pclose(pipe), 0) << command;
  return out;
}

// Every rank parses the same command line; only rank 0 reports a mistake in it (or prints the
// help), and the job fails (or succeeds) as one process would.
TEST(MpiCommandLine, RankZeroAloneReportsABadCommandLine) {
  const fs::path dir = freshDir("mpi_usage");
  const fs::path err = dir / "err.txt";
  EXPECT_NE(run(mpirun(3) + std::vector<std::string>{"evolve", "--config", kTiny}, err), 0);
  const std::string text = readFile(err);
  std::size_t count = 0;
  for (std::size_t at = text.find("--out is required"); at != std::string::npos; at = text.find("--out is required", at + 1))
    ++count;
  EXPECT_EQ(count, 1u) << text;
  const fs::path help = dir / "help.txt";
  std::vector<std::string> helpCommand = mpirun(2) + std::vector<std::string>{"evolve", "--help"};
  std::string command;
  for (const auto& a : helpCommand) command += "'" + a + "' ";
  command += ">'" + help.string() + "' 2>/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string usage = readFile(help);
  EXPECT_NE(usage.find("--generations"), std::string::npos) << usage;
  EXPECT_EQ(usage.find("Usage"), usage.rfind("Usage")) << "the help, once";
}

TEST(MpiSimulate, RanksGiveTheOneProcessResultsByteForByte) {
  const std::string tree = std::string(SWARMBT_SOURCE_DIR) + "/examples/controllers/transport.xml";
  const std::string mixed = std::string(SWARMBT_SOURCE_DIR) + "/examples/scenarios/mixed.xml";
  const std::vector<std::string> thesis{"simulate", tree, "--runs", "5", "--json"};
  const std::string one = output(std::vector<std::string>{kExe} + thesis);
  ASSERT_GT(one.size(), 1000u);
  EXPECT_EQ(output(mpirun(3) + thesis + std::vector<std::string>{"--threads", "1"}), one);
  // With a trace the first run stays on rank 0; text output too.
  const fs::path dir = freshDir("mpi_simulate");
  const std::vector<std::string> traced{"simulate", tree, "--scenario", mixed, "--runs", "4", "--seed", "5",
                                        "--trace", (dir / "t.jsonl").string()};
  const std::string oneText = output(std::vector<std::string>{kExe} + traced);
  const std::string oneTrace = readFile(dir / "t.jsonl");
  EXPECT_EQ(output(mpirun(2) + traced), oneText);
  EXPECT_EQ(readFile(dir / "t.jsonl"), oneTrace);
}

// `swarmbt robustness` spreads its runs (trees x values x seeds) over the ranks and prints the
// one-process table byte for byte, as JSON and as text.
TEST(MpiRobustness, RanksGiveTheOneProcessTableByteForByte) {
  const std::string source = SWARMBT_SOURCE_DIR;
  const std::vector<std::string> args{"robustness", source + "/examples/controllers/transport.xml",
                                      source + "/examples/gp/seed.xml", "--axis", "miss", "--values", "0,0.2",
                                      "--runs", "3"};
  for (const std::vector<std::string>& format : {std::vector<std::string>{"--json"}, std::vector<std::string>{}}) {
    const std::string one = output(std::vector<std::string>{kExe} + args + format);
    ASSERT_GT(one.size(), 200u);
    EXPECT_EQ(output(mpirun(3) + args + format + std::vector<std::string>{"--threads", "1"}), one);
  }
}

}  // namespace
}  // namespace swarmbt
