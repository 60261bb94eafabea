// The documented JSON outputs did not change by a byte when they moved to nlohmann-json
// (issue 12): tests/data/golden/ holds outputs of the binary of commit 5e73eb9, made by the
// commands of tests/data/golden/README.md, which these tests run again. `simulate --json` has
// since gained the task objective (issue 9: "task" per run and in the mean, "progress" and
// "task" per load); with exactly those fields taken out it must still be the golden file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace swarmbt {
namespace {

namespace fs = std::filesystem;

const std::string kSource = SWARMBT_SOURCE_DIR;
const std::string kExe = SWARMBT_EXE;
const fs::path kGolden = fs::path(kSource) / "tests/data/golden";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  EXPECT_TRUE(in) << "cannot read " << p;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `swarmbt ARGS` in `dir` and returns its stdout; the exit status must be 0.
std::string run(const std::string& args, const fs::path& dir = kSource) {
  const std::string command = "cd '" + dir.string() + "' && '" + kExe + "' " + args + " 2>/dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return {};
  std::string out;
  std::array<char, 4096> buffer;
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
  return out;
}

/// `simulate --json` output without the fields issue 9 added (after 5e73eb9): each run's and
/// the mean's "task", each load's "progress" and "task".
std::string withoutTaskFields(const std::string& json) {
  return std::regex_replace(json, std::regex(",\"(task|progress)\":[-0-9.eE+]+"), "");
}

/// The first byte where two texts differ, with some context, for a readable failure.
std::string firstDifference(const std::string& want, const std::string& got) {
  std::size_t i = 0;
  while (i < want.size() && i < got.size() && want[i] == got[i]) ++i;
  if (i == want.size() && i == got.size()) return "identical";
  const std::size_t from = i < 40 ? 0 : i - 40;
  return "byte " + std::to_string(i) + ": want ..." + want.substr(from, 80) + "... got ..." + got.substr(from, 80) + "...";
}

TEST(GoldenOutput, SimulateJsonOnTheThesisScenario) {
  const std::string want = slurp(kGolden / "simulate_thesis.json");
  const std::string got =
      withoutTaskFields(run("simulate examples/controllers/transport.xml --runs 4 --threads 2 --json"));
  EXPECT_EQ(got, want) << firstDifference(want, got);
}

TEST(GoldenOutput, SimulateJsonOnOneLoad) {
  const std::string want = slurp(kGolden / "simulate_one_load.json");
  const std::string got = withoutTaskFields(run(
      "simulate examples/controllers/transport.xml --scenario examples/scenarios/one_load.xml --seed 7 --runs 3 "
      "--threads 2 --json"));
  EXPECT_EQ(got, want) << firstDifference(want, got);
}

TEST(GoldenOutput, SimulateJsonOnTheMixedScenarioAsBeforeBigLoads) {
  // Made by commit 321a55f, before issue 15 (5- to 8-porter loads, flooded agreement): the
  // 3- and 4-porter loads still agree by SPEC §8's direct rule, bit for bit.
  const std::string want = slurp(kGolden / "simulate_mixed.json");
  const std::string got =
      run("simulate examples/controllers/transport.xml --scenario examples/scenarios/mixed.xml --runs 5 --json");
  EXPECT_EQ(got, want) << firstDifference(want, got);
}

/// The data the replay page embeds, between its <script id="trace-data"> tags.
std::pair<std::string, std::string> splitPage(const std::string& html) {
  const std::string open = "<script id=\"trace-data\" type=\"application/json\">";
  const std::size_t from = html.find(open);
  if (from == std::string::npos) return {html, ""};
  const std::size_t start = from + open.size(), end = html.find("</script>", start);
  return {html.substr(0, start) + html.substr(end), html.substr(start, end - start)};
}

TEST(GoldenOutput, TraceReplayAndJsonOfALiftingRun) {
  const fs::path dir = fs::temp_directory_path() / ("swarmbt_golden_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(kGolden / "lift_scenario.xml", dir / "lift_scenario.xml");
  const std::string got =
      withoutTaskFields(run("simulate '" + kSource + "/examples/controllers/transport.xml' --scenario lift_scenario.xml "
                            "--seed 6 --runs 2 --threads 1 --trace lift.jsonl --replay lift.html --json",
                            dir));
  const std::string want = slurp(kGolden / "simulate_lift.json");
  EXPECT_EQ(got, want) << firstDifference(want, got);
  const std::string wantTrace = slurp(kGolden / "lift.jsonl"), gotTrace = slurp(dir / "lift.jsonl");
  EXPECT_EQ(gotTrace, wantTrace) << firstDifference(wantTrace, gotTrace);

  // The page is the same byte for byte, but for the line breaks the old writer put between the
  // steps of the embedded data (white space between JSON tokens, not part of any value).
  const auto [wantPage, wantData] = splitPage(slurp(kGolden / "lift.html"));
  const auto [gotPage, gotData] = splitPage(slurp(dir / "lift.html"));
  EXPECT_EQ(gotPage, wantPage) << firstDifference(wantPage, gotPage);
  std::string wantFlat;
  for (const char c : wantData)
    if (c != '\n') wantFlat += c;
  ASSERT_GT(wantFlat.size(), 10000u);
  EXPECT_EQ(gotData, wantFlat) << firstDifference(wantFlat, gotData);
  fs::remove_all(dir);
}

TEST(GoldenOutput, Tick) {
  const std::pair<const char*, const char*> cases[] = {
      {"tick_transport.jsonl",
       "tick examples/controllers/transport.xml --ticks 4 --set 'vprox=[0.5;1]' --set sn=3 --set 'vlift=[0.05;-2]'"},
      {"tick_seed.jsonl",
       "tick examples/gp/seed.xml --ticks 6 --seed 9 --set 'vhome=[0.3;0.7]' --set sp=2 --set 'vscr=[1.25;-0.5]' "
       "--set sscr=0.3"},
      {"tick_exploration.jsonl", "tick examples/trees/exploration.xml --ticks 5 --seed 4 --set 'vprox=[0.9;0.2]'"},
  };
  for (const auto& [file, args] : cases) {
    const std::string want = slurp(kGolden / file);
    const std::string got = run(args);
    EXPECT_EQ(got, want) << file << ": " << firstDifference(want, got);
  }
}

}  // namespace
}  // namespace swarmbt
