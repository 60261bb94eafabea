// `swarmbt simulate`: text and JSON output, traces, thread independence and errors.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <string>

#include "bt/file_io.h"
#include "sim/evaluation.h"
#include "sim/trace.h"
#include "tests/sim/controllers.h"
#include "viz/json.h"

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
  const auto doc = viz::parseJson(one.out, &why);
  ASSERT_TRUE(doc) << why;
  ASSERT_TRUE(doc->find("scenario") && doc->find("scenario")->isString());
  EXPECT_EQ(doc->find("scenario")->string, "thesis");
  const viz::JsonValue* runs = doc->find("runs");
  ASSERT_TRUE(runs && runs->isArray());
  ASSERT_EQ(runs->array.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const viz::JsonValue& run = runs->array[k];
    EXPECT_EQ(run.find("seed")->number, static_cast<double>(k + 1));
    for (const char* key : {"fitness", "normalised", "lifted", "delivered"})
      EXPECT_TRUE(run.find(key) && run.find(key)->isNumber()) << key;
    const viz::JsonValue* loads = run.find("loads");
    ASSERT_TRUE(loads && loads->isArray());
    ASSERT_EQ(loads->array.size(), 3u);
    for (const char* key : {"id", "porters", "f1", "f2", "f3"})
      EXPECT_TRUE(loads->array[0].find(key) && loads->array[0].find(key)->isNumber()) << key;
    EXPECT_EQ(loads->array[0].find("lifted")->kind, viz::JsonValue::Kind::Bool);
    EXPECT_TRUE(loads->array[0].find("delivered_at"));
  }
  const viz::JsonValue* mean = doc->find("mean");
  ASSERT_TRUE(mean && mean->isObject());
  for (const char* key : {"fitness", "normalised", "lifted", "delivered"})
    EXPECT_TRUE(mean->find(key) && mean->find(key)->isNumber()) << key;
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
