// `swarmbt simulate --tree-log / --tree-print` and `swarmbt tick --tree-print`
// (docs/tree-logs.md): the run's numbers do not change, the log's transitions are the
// statuses a direct tick gives, a tiny tree's transitions as worked out by hand, the Groot
// files' framing, and every bad input a one-line error with exit status 1.
#include <algorithm>
#include <map>

#include "bt/json.h"
#include "sim/evaluation.h"
#include "tests/app/command_fixture.h"

namespace swarmbt::test_support {
namespace {

class TreeLog : public CommandTest {
 protected:
  TreeLog() : CommandTest("treelog") {}
};

const std::string kTransport = std::string(SWARMBT_SOURCE_DIR) + "/examples/controllers/transport.xml";

std::vector<bt::Json> jsonLines(const std::string& text) {
  std::vector<bt::Json> out;
  for (const std::string& line : lines(text)) {
    std::string error;
    out.push_back(bt::parseJson(line, &error));
    EXPECT_TRUE(error.empty()) << error << ": " << line;
  }
  return out;
}

std::uint32_t le32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(s.at(at + static_cast<std::size_t>(i)));
  return v;
}

// Coins: a tree that reads only constants and its scratchpad, with random nodes, so that its
// statuses change often whatever the robot senses.
constexpr const char* kCoins = R"(<BehaviorTree ID="MainTree">
  <ReactiveFallback>
    <Sequence>
      <Ifprob arg0="{szero}" arg1="1.000" arg2="0.000"/>
      <Repeat arg0="3"><Movcs arg0="{sscr}" arg1="5"/></Repeat>
      <Ifprob arg0="{sscr}" arg1="1.000" arg2="5.000"/>
    </Sequence>
    <Inverter><Ifprob arg0="{szero}" arg1="2.000" arg2="0.500"/></Inverter>
  </ReactiveFallback>
</BehaviorTree>)";

// The run's --json output is the same, byte for byte, with every kind of tree logging, and
// the logs are the same every time.
TEST_F(TreeLog, NumbersAreTheSameWithLoggingOn) {
  const Result plain = run({"simulate", kTransport, "--json"});
  ASSERT_EQ(plain.status, 0) << plain.err;
  const Result all = run({"simulate", kTransport, "--json", "--tree-log", "all", "--tree-log-out", "all.jsonl"});
  ASSERT_EQ(all.status, 0) << all.err;
  EXPECT_EQ(all.out, plain.out);
  EXPECT_EQ(all.err, "");
  const Result again = run({"simulate", kTransport, "--json", "--tree-log", "all", "--tree-log-out", "again.jsonl"});
  EXPECT_EQ(slurp(work() / "again.jsonl"), slurp(work() / "all.jsonl"));
  for (const char* format : {"groot1", "groot2"}) {
    const Result g = run({"simulate", kTransport, "--json", "--tree-log", "3", "--tree-log-format", format,
                          "--tree-log-out", std::string("robot3.") + format, "--tree-log-behaviours", "subtree"});
    ASSERT_EQ(g.status, 0) << g.err;
    EXPECT_EQ(g.out, plain.out) << format;
  }
  const Result printed = run({"simulate", kTransport, "--json", "--tree-print", "3"});
  ASSERT_EQ(printed.status, 0) << printed.err;
  EXPECT_EQ(printed.out, plain.out);
  EXPECT_GT(lines(printed.err).size(), 10u);
  // With several runs the first one is logged (as --trace): the numbers are still the same.
  const Result two = run({"simulate", kTransport, "--json", "--runs", "2"});
  const Result twoLogged = run({"simulate", kTransport, "--json", "--runs", "2", "--tree-log", "0", "--tree-log-out", "two.jsonl"});
  ASSERT_EQ(twoLogged.status, 0) << twoLogged.err;
  EXPECT_EQ(twoLogged.out, two.out);
}

// The JSON log's shape: the tree line, then step lines in time order, each with the sensed
// entries, the votes and at least one transition; replaying the transitions of robot 3 gives
// what --tree-print printed for it.
TEST_F(TreeLog, JsonLogLines) {
  const Result r = run({"simulate", kTransport, "--seed", "2", "--tree-log", "3,1", "--tree-log-out", "log.jsonl",
                        "--tree-print", "3"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto log = jsonLines(slurp(work() / "log.jsonl"));
  ASSERT_GT(log.size(), 2u);
  const bt::Json& tree = log[0];
  EXPECT_EQ(tree["type"], "tree");
  EXPECT_EQ(tree["version"], 1);
  EXPECT_EQ(tree["seed"], 2);
  EXPECT_EQ(tree["robots"], bt::Json::array({1, 3}));
  EXPECT_EQ(tree["view"], "leaf");
  EXPECT_EQ(tree["main_tree"], "MainTree");
  const bt::Json& nodes = tree["nodes"];
  ASSERT_GT(nodes.size(), 20u);
  EXPECT_EQ(nodes[0]["uid"], 1);
  EXPECT_EQ(nodes[0]["id"], "ReactiveFallback");
  EXPECT_EQ(nodes[1]["name"], "Carrying");
  EXPECT_EQ(nodes[2]["id"], "Ifprob");
  EXPECT_EQ(nodes[2]["args"]["arg0"], "{sp}");
  EXPECT_EQ(nodes[2]["kind"], "Condition");
  std::map<int, std::string> names;
  for (const auto& n : nodes) names[n["uid"].get<int>()] = n["name"].get<std::string>();
  double last = 0;
  std::vector<std::string> printed;
  for (std::size_t i = 1; i < log.size(); ++i) {
    const bt::Json& s = log[i];
    ASSERT_EQ(s["type"], "step");
    const double t = s["t"].get<double>();
    EXPECT_GE(t, last);
    EXPECT_GT(t, 10.0);  // the exploration phase is not logged
    last = t;
    EXPECT_TRUE(s["robot"] == 1 || s["robot"] == 3);
    for (const char* entry : {"vprox", "vattr", "vrecr", "vhome", "vlift"}) EXPECT_EQ(s["inputs"][entry].size(), 2u);
    for (const char* entry : {"sn", "sr", "sp", "sg"}) EXPECT_TRUE(s["inputs"][entry].is_number());
    EXPECT_TRUE(s["pvote"].is_number());
    EXPECT_EQ(s["vvote"].size(), 2u);
    ASSERT_FALSE(s["transitions"].empty());
    if (s["robot"] != 3) continue;
    char time[32];
    std::snprintf(time, sizeof time, "%.1f", t);
    for (const auto& tr : s["transitions"])
      printed.push_back("t=" + std::string(time) + " robot 3  " + names[tr[0].get<int>()] + ": " +
                        tr[1].get<std::string>() + " -> " + tr[2].get<std::string>());
  }
  EXPECT_EQ(lines(r.err), printed);
}

// ReactiveSequence(Repeat 2 (AlwaysSuccess), AlwaysFailure), by hand: tick 1 RUNNING (Repeat
// has one success), tick 2 FAILURE (Repeat done, AlwaysFailure fails), tick 3 as tick 1.
// UIDs: 1 the sequence, 2 Repeat, 3 AlwaysSuccess, 4 AlwaysFailure.
TEST_F(TreeLog, TinyTreeByHand) {
  write("tiny.xml", R"(<BehaviorTree ID="MainTree">
  <ReactiveSequence>
    <Repeat arg0="2"><AlwaysSuccess/></Repeat>
    <AlwaysFailure/>
  </ReactiveSequence>
</BehaviorTree>)");
  const Lines expected = {"t=1  ReactiveSequence: IDLE -> RUNNING", "t=1  Repeat: IDLE -> RUNNING",
                          "t=1  AlwaysSuccess: IDLE -> SUCCESS",    "t=2  ReactiveSequence: RUNNING -> FAILURE",
                          "t=2  Repeat: RUNNING -> SUCCESS",        "t=2  AlwaysFailure: IDLE -> FAILURE",
                          "t=3  ReactiveSequence: FAILURE -> RUNNING", "t=3  Repeat: SUCCESS -> RUNNING",
                          "t=3  AlwaysFailure: FAILURE -> IDLE"};
  const Result tick = run({"tick", "tiny.xml", "--ticks", "3", "--tree-print"});
  ASSERT_EQ(tick.status, 0) << tick.err;
  EXPECT_EQ(lines(tick.err), expected);
  EXPECT_EQ(lines(tick.out).size(), 3u);  // stdout as without --tree-print

  const Result sim = run({"simulate", "tiny.xml", "--tree-log", "0", "--tree-log-out", "tiny.jsonl"});
  ASSERT_EQ(sim.status, 0) << sim.err;
  const auto log = jsonLines(slurp(work() / "tiny.jsonl"));
  ASSERT_GE(log.size(), 4u);
  EXPECT_EQ(log[0]["nodes"].size(), 4u);
  EXPECT_EQ(log[0]["nodes"][1]["args"]["arg0"], "2");
  EXPECT_EQ(log[0]["nodes"][0]["children"], bt::Json::array({2, 4}));
  EXPECT_EQ(log[1]["t"], 10.1);
  EXPECT_EQ(log[1]["transitions"], bt::Json::parse(R"([[1,"IDLE","RUNNING"],[2,"IDLE","RUNNING"],[3,"IDLE","SUCCESS"]])"));
  EXPECT_EQ(log[2]["t"], 10.2);
  EXPECT_EQ(log[2]["transitions"], bt::Json::parse(R"([[1,"RUNNING","FAILURE"],[2,"RUNNING","SUCCESS"],[4,"IDLE","FAILURE"]])"));
  EXPECT_EQ(log[3]["t"], 10.3);
  EXPECT_EQ(log[3]["transitions"], bt::Json::parse(R"([[1,"FAILURE","RUNNING"],[2,"SUCCESS","RUNNING"],[4,"FAILURE","IDLE"]])"));
  EXPECT_EQ(log[1]["pvote"], 0);
  EXPECT_EQ(log[1]["vvote"], bt::Json::array({0, 0}));
}

// Coins reads nothing a robot senses: robot 0 of a run ticks it as `swarmbt tick` does with the
// robot's seed. Replaying the log's transitions gives
// the status tick prints after every tick, and the same transitions as its --tree-print.
TEST_F(TreeLog, ReplayedTransitionsAreTheStatusesOfADirectTick) {
  write("coins.xml", kCoins);
  const Result sim = run({"simulate", "coins.xml", "--seed", "1", "--tree-log", "0", "--tree-log-out", "coins.jsonl"});
  ASSERT_EQ(sim.status, 0) << sim.err;
  const int ticks = 1200;  // the thesis scenario's 120 s of control; nothing is delivered
  const Result tick = run({"tick", "coins.xml", "--ticks", std::to_string(ticks), "--tree-print", "--seed",
                           std::to_string(sim::controllerSeed(1, 0))});
  ASSERT_EQ(tick.status, 0) << tick.err;
  const auto log = jsonLines(slurp(work() / "coins.jsonl"));
  std::map<int, std::string> names;
  for (const auto& n : log[0]["nodes"]) names[n["uid"].get<int>()] = n["name"].get<std::string>();
  // The log's transitions, by control step (t = 10 + 0.1 k).
  std::map<int, std::vector<bt::Json>> byStep;
  for (std::size_t i = 1; i < log.size(); ++i) {
    const int k = static_cast<int>(std::lround((log[i]["t"].get<double>() - 10.0) * 10));
    for (const auto& tr : log[i]["transitions"]) byStep[k].push_back(tr);
  }
  const auto statuses = jsonLines(tick.out);
  ASSERT_EQ(statuses.size(), static_cast<std::size_t>(ticks));
  std::string root = "IDLE";
  Lines fromLog;
  int rootChanges = 0;
  for (int k = 1; k <= ticks; ++k) {
    for (const auto& tr : byStep[k]) {
      EXPECT_EQ(tr[1].get<std::string>(), tr[0] == 1 ? root : tr[1].get<std::string>());
      if (tr[0] == 1) {
        root = tr[2].get<std::string>();
        ++rootChanges;
      }
      fromLog.push_back("t=" + std::to_string(k) + "  " + names[tr[0].get<int>()] + ": " + tr[1].get<std::string>() +
                        " -> " + tr[2].get<std::string>());
    }
    ASSERT_EQ(statuses[static_cast<std::size_t>(k - 1)]["status"], root) << "tick " << k;
  }
  EXPECT_GT(rootChanges, 50);  // the coins make the root change often
  EXPECT_EQ(lines(tick.err), fromLog);
}

// Groot 1's file: the 4-byte size of the tree's flatbuffer, then 12-byte transitions; Groot 2's:
// "BTCPP4-FileLogger2", protocol 1, the XML, the start time, then 9-byte transitions. Both hold
// robot 0's transitions, as many as the JSON log has.
TEST_F(TreeLog, GrootFilesFraming) {
  ASSERT_EQ(run({"simulate", kTransport, "--tree-log", "0", "--tree-log-out", "r0.jsonl"}).status, 0);
  std::size_t transitions = 0;
  const auto log = jsonLines(slurp(work() / "r0.jsonl"));
  for (std::size_t i = 1; i < log.size(); ++i) transitions += log[i]["transitions"].size();
  ASSERT_GT(transitions, 0u);

  const Result g1 = run({"simulate", kTransport, "--tree-log", "0", "--tree-log-format", "groot1", "--tree-log-out", "r0.fbl"});
  ASSERT_EQ(g1.status, 0) << g1.err;
  const std::string fbl = slurp(work() / "r0.fbl");
  const std::uint32_t header = le32(fbl, 0);
  ASSERT_LE(4 + header, fbl.size());
  EXPECT_EQ((fbl.size() - 4 - header) % 12, 0u);
  EXPECT_EQ((fbl.size() - 4 - header) / 12, transitions);
  // The first transition: the root, IDLE -> something, at 10.1 s.
  EXPECT_EQ(le32(fbl, 4 + header), 10u);
  EXPECT_EQ(le32(fbl, 4 + header + 4), 100000u);
  EXPECT_EQ(fbl[4 + header + 8], 1);
  EXPECT_EQ(fbl[4 + header + 10], 0);

  const Result g2 = run({"simulate", kTransport, "--tree-log", "0", "--tree-log-format", "groot2", "--tree-log-out", "r0.btlog"});
  ASSERT_EQ(g2.status, 0) << g2.err;
  const std::string btlog = slurp(work() / "r0.btlog");
  ASSERT_EQ(btlog.substr(0, 18), "BTCPP4-FileLogger2");
  EXPECT_EQ(btlog[18], 1);
  const std::uint32_t xml = le32(btlog, 19);
  EXPECT_EQ(btlog.substr(23, 5), "<root");
  EXPECT_NE(btlog.substr(23, xml).find("_uid=\"1\""), std::string::npos);
  const std::size_t start = 23 + xml;
  EXPECT_EQ(btlog.substr(start, 8), std::string(8, '\0'));
  EXPECT_EQ((btlog.size() - start - 8) % 9, 0u);
  EXPECT_EQ((btlog.size() - start - 8) / 9, transitions);
}

// Bad input: one line on stderr (a usage error: CLI11's line and "Run with --help"), exit
// status 1, nothing on stdout, and no log file.
TEST_F(TreeLog, BadInputIsAOneLineError) {
  write("coins.xml", kCoins);
  struct Case {
    std::vector<std::string> args;
    std::string says;
    bool usage = false;
    std::string tree = kTransport;
  };
  const std::vector<Case> cases = {
      {{"--tree-log", "16", "--tree-log-out", "x.jsonl"}, "robot 16 is not a robot of the run: it has 16 robots (0..15)"},
      {{"--tree-log", "0,,1", "--tree-log-out", "x.jsonl"}, "expected robot indices separated by commas"},
      {{"--tree-log", "-1", "--tree-log-out", "x.jsonl"}, "expected robot indices"},
      {{"--tree-log", "0", "--tree-log-out", "x.jsonl", "--tree-log-format", "xml"}, "is not json, groot1 or groot2"},
      {{"--tree-log", "0", "--tree-log-out", "x.jsonl", "--tree-log-behaviours", "tree"}, "is not leaf, subtree or inline"},
      {{"--tree-log", "0,1", "--tree-log-out", "x.jsonl", "--tree-log-format", "groot1"}, "holds one robot's tree"},
      {{"--tree-log", "all", "--tree-log-out", "x.jsonl", "--tree-log-format", "groot2"}, "holds one robot's tree"},
      {{"--tree-log", "0"}, "needs --tree-log-out", true},
      {{"--tree-log-out", "x.jsonl"}, "needs --tree-log", true},
      {{"--tree-log-format", "groot1"}, "need --tree-log", true},
      {{"--tree-log", "0", "--tree-log-out", "no/such/dir/x.jsonl"}, "cannot write no/such/dir/x.jsonl"},
      {{"--tree-print", "99"}, "--tree-print 99: not a robot of the run"},
      // 16 robots' coins for 120 s: about 5 MB.
      {{"--tree-log", "all", "--tree-log-out", "x.jsonl", "--tree-log-max-mb", "1"}, "grew past its cap of 1 MB", false,
       "coins.xml"},
      {{"--tree-log", "0", "--tree-log-out", "x.jsonl", "--tree-log-max-mb", "513"}, "must be an integer in 1..512", true},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"simulate", c.tree};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const Result r = run(args);
    std::string joined;
    for (const auto& a : c.args) joined += a + " ";
    EXPECT_EQ(r.status, 1) << joined;
    EXPECT_EQ(r.out, "") << joined;
    EXPECT_EQ(lines(r.err).size(), c.usage ? 2u : 1u) << joined << "\n" << r.err;
    EXPECT_TRUE(lines(r.err).empty() || lines(r.err)[0].find(c.says) != std::string::npos) << joined << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << joined << "\n" << r.err;
    EXPECT_FALSE(fs::exists(work() / "x.jsonl")) << joined;
  }
}

}  // namespace
}  // namespace swarmbt::test_support
