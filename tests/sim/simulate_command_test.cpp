// `swarmbt simulate`: text and JSON output, traces, thread independence and errors.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "bt/file_io.h"
#include "sim/evaluation.h"
#include "sim/trace.h"
#include "tests/sim/controllers.h"
#include "bt/json.h"

namespace swarmbt::sim {
namespace {

struct Result {
  int status = -1;
  std::string out, err;
};

const std::string kSource = SWARMBT_SOURCE_DIR;
const std::string kTransport = kSource + "/examples/controllers/transport.xml";

// A name of its own per process: ctest runs the tests of this program in parallel.
std::string temp(const std::string& name) {
  return ::testing::TempDir() + "/swarmbt_simcmd_" + std::to_string(::getpid()) + "_" + name;
}

Result simulate(const std::string& args) {
  const std::string out = temp("stdout"), err = temp("stderr");
  const std::string command = std::string(SWARMBT_EXE) + " simulate " + args + " >" + out + " 2>" + err;
  Result r;
  const int raw = std::system(command.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = bt::readTextFile(out).value_or("");
  r.err = bt::readTextFile(err).value_or("");
  return r;
}

TEST(SimulateCommand, JsonDoesNotDependOnThreads) {
  const Result one = simulate(kTransport + " --runs 3 --threads 1 --json");
  const Result two = simulate(kTransport + " --runs 3 --threads 2 --json");
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  std::string why;
  const bt::Json doc = bt::parseJson(one.out, &why);
  ASSERT_FALSE(doc.is_discarded()) << why;
  ASSERT_TRUE(doc.contains("scenario") && doc["scenario"].is_string());
  EXPECT_EQ(doc["scenario"], "thesis");
  ASSERT_TRUE(doc.contains("runs") && doc["runs"].is_array());
  const bt::Json& runs = doc["runs"];
  ASSERT_EQ(runs.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const bt::Json& run = runs[k];
    EXPECT_EQ(run["seed"].get<double>(), static_cast<double>(k + 1));
    for (const char* key : {"fitness", "normalised", "lifted", "delivered"})
      EXPECT_TRUE(run.contains(key) && run[key].is_number()) << key;
    ASSERT_TRUE(run.contains("loads") && run["loads"].is_array());
    const bt::Json& loads = run["loads"];
    ASSERT_EQ(loads.size(), 3u);
    for (const char* key : {"id", "porters", "f1", "f2", "f3"})
      EXPECT_TRUE(loads[0].contains(key) && loads[0][key].is_number()) << key;
    EXPECT_TRUE(loads[0]["lifted"].is_boolean());
    EXPECT_TRUE(loads[0].contains("delivered_at"));
  }
  ASSERT_TRUE(doc.contains("mean") && doc["mean"].is_object());
  for (const char* key : {"fitness", "normalised", "lifted", "delivered"})
    EXPECT_TRUE(doc["mean"].contains(key) && doc["mean"][key].is_number()) << key;
}

TEST(SimulateCommand, TraceIsBitIdenticalWhateverTheThreads) {
  const Result one = simulate(kTransport + " --seed 4 --runs 2 --threads 1 --trace " + temp("a.jsonl"));
  const Result two = simulate(kTransport + " --seed 4 --runs 2 --threads 2 --trace " + temp("b.jsonl"));
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(two.status, 0) << two.err;
  const std::string a = bt::readTextFile(temp("a.jsonl")).value_or("a");
  const std::string b = bt::readTextFile(temp("b.jsonl")).value_or("b");
  EXPECT_EQ(hashText(a), hashText(b));
  EXPECT_EQ(a, b);
  EXPECT_EQ(one.out, two.out);
  // The same as the library's trace of seed 4.
  const auto explore = testing::TreeFactory::fromText(testing::kExplorationXml);
  const auto transport = testing::TreeFactory::fromFile("examples/controllers/transport.xml");
  JsonLinesTrace trace;
  evaluate(thesisScenario(), explore.factory(), transport.factory(), 4, &trace);
  EXPECT_EQ(hashText(trace.text()), hashText(a));
}

TEST(SimulateCommand, TextOutput) {
  const Result r = simulate(kTransport + " --scenario " + kSource + "/examples/scenarios/one_load.xml --seed 7 --runs 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("seed 7: F ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\nseed 8: F "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  load 1 (2 porters): f1 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mean of 2 runs (one_load): F "), std::string::npos) << r.out;
}

TEST(SimulateCommand, ReplayPage) {
  const std::string page = temp("replay.html");
  const Result r = simulate(kTransport + " --replay " + page);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = bt::readTextFile(page).value_or("");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u) << html.substr(0, 40);
}

// --trace-every K keeps the step lines 0, K, 2K, ... and the last of the full trace, exactly,
// says so in the header, and changes nothing else (the summary, the printed results).
TEST(SimulateCommand, TraceEveryKeepsEveryKthStepAndTheLast) {
  const Result full = simulate(kTransport + " --trace " + temp("full.jsonl"));
  const Result tenth = simulate(kTransport + " --trace-every 10 --trace " + temp("tenth.jsonl"));
  ASSERT_EQ(full.status, 0) << full.err;
  ASSERT_EQ(tenth.status, 0) << tenth.err;
  EXPECT_EQ(full.out, tenth.out);
  auto lines = [](const std::string& text) {
    std::vector<std::string> out;
    for (std::size_t at = 0; at < text.size();) {
      const std::size_t end = text.find('\n', at);
      out.push_back(text.substr(at, end - at));
      at = end + 1;
    }
    return out;
  };
  const auto a = lines(bt::readTextFile(temp("full.jsonl")).value_or(""));
  const auto b = lines(bt::readTextFile(temp("tenth.jsonl")).value_or(""));
  ASSERT_EQ(a.size(), 668u);  // header, 666 steps (the third delivery at 66.6 s), summary
  ASSERT_EQ(b.size(), 70u);   // header, steps 0, 10, .., 660 and 665, summary
  std::string header = a.front();
  header.insert(header.size() - 1, ",\"trace_every\":10");
  EXPECT_EQ(b.front(), header);
  for (std::size_t k = 0; k < 67; ++k) EXPECT_EQ(b[1 + k], a[1 + 10 * k]) << "step " << 10 * k;
  EXPECT_EQ(b[68], a[666]);  // the last step
  EXPECT_EQ(b[69], a[667]);  // the summary
  EXPECT_EQ(a.front().find("trace_every"), std::string::npos);

  const Result alone = simulate(kTransport + " --trace-every 5");
  EXPECT_EQ(alone.status, 1);
  EXPECT_NE(alone.err.find("--trace-every: needs --trace or --replay"), std::string::npos) << alone.err;
  const Result zero = simulate(kTransport + " --trace-every 0 --trace " + temp("zero.jsonl"));
  EXPECT_EQ(zero.status, 1);
  EXPECT_NE(zero.err.find("--trace-every: must be an integer in 1..1000000, got \"0\""), std::string::npos) << zero.err;
}

TEST(SimulateCommand, Errors) {
  const Result scenario = simulate(kTransport + " --scenario " + kSource + "/tests/data/sim/overlapping_loads.xml");
  EXPECT_EQ(scenario.status, 1);
  EXPECT_NE(scenario.err.find("overlapping_loads.xml:4: /Scenario/Load[2]: the load overlaps load 1"),
            std::string::npos)
      << scenario.err;
  EXPECT_TRUE(scenario.out.empty());
  const std::string bad = temp("bad_tree.xml");
  ASSERT_TRUE(bt::writeFileAtomic(bad, "<BehaviorTree ID=\"MainTree\">\n  <Nonsense/>\n</BehaviorTree>\n"));
  const Result tree = simulate(bad);
  EXPECT_EQ(tree.status, 1);
  EXPECT_NE(tree.err.find("bad_tree.xml:2"), std::string::npos) << tree.err;
  const Result flags = simulate(kTransport + " --runs 0");
  EXPECT_NE(flags.status, 0);
}

}  // namespace
}  // namespace swarmbt::sim
