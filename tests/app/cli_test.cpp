// The core subcommands of the `swarmbt` program (issue 2): check, fmt, expand, tick. Each test
// runs the built program (SWARMBT_EXE) in a temporary directory of its own and compares its
// stdout, stderr and exit status with what the issue and SPEC §3-§6 say.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/command_fixture.h"

namespace swarmbt {
namespace {

using test_support::Lines;
using test_support::lines;
using test_support::Result;
using test_support::slurp;
namespace fs = std::filesystem;

/// The vector field `name` of a tick line, [r, θ].
std::pair<double, double> vectorField(const std::string& line, const std::string& name) {
  const auto at = line.find("\"" + name + "\":[");
  if (at == std::string::npos) return {NAN, NAN};
  const auto start = at + name.size() + 4;
  const auto comma = line.find(',', start);
  return {std::stod(line.substr(start, comma - start)), std::stod(line.substr(comma + 1))};
}

class CliTest : public test_support::CommandTest {
 protected:
  CliTest() : CommandTest("cli") {}
  std::string read(const std::string& name) { return slurp(work() / name); }
  /// Copies a fixture of tests/data/xml into the work directory.
  void copyFixture(const std::string& name) {
    fs::copy_file(fs::path(SWARMBT_SOURCE_DIR) / "tests/data/xml" / name, work() / name);
  }
  std::string fixture(const std::string& name) { return slurp(fs::path(SWARMBT_SOURCE_DIR) / "tests/data/xml" / name); }
  /// Names of the files in the work directory, sorted.
  Lines listing() {
    Lines names;
    for (const auto& e : fs::directory_iterator(work())) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

const char* kExploration = R"(<BehaviorTree ID="MainTree">
  <ReactiveFallback>
    <ReactiveSequence>
      <Ifsect arg0="{vprox}" arg1="0" arg2="127"/>
      <Mulav arg0="{vscr}" arg1="{vzero}" arg2="-1.000" arg3="{vprox}"/>
      <Movpv arg0="{vvote}" arg1="{vscr}" arg2="64"/>
    </ReactiveSequence>
    <Movcv arg0="{vvote}" arg1="0"/>
  </ReactiveFallback>
</BehaviorTree>
)";

const char* kBadTree = R"(<BehaviorTree>
  <ReactiveSequence>
    <Mulav arg0="{vprox}" arg1="{vhome}" arg2="-5.000" arg3="{vprox}"/>
    <Ifprob arg0="{sn}" arg1="5.3" arg2="0"/>
    <Zorglub/>
  </ReactiveSequence>
</BehaviorTree>
)";

const Lines kBadTreeProblems{
    "bad.xml:3: /BehaviorTree[MainTree]/ReactiveSequence/Mulav: arg0 is written, but {vprox} is read-only",
    "bad.xml:4: /BehaviorTree[MainTree]/ReactiveSequence/Ifprob: arg1 must be a multiple of 0.125 (5.3 fixed point), "
    "got \"5.3\"; the nearest legal values are 5.250 and 5.375",
    "bad.xml:5: /BehaviorTree[MainTree]/ReactiveSequence/Zorglub: unknown node <Zorglub>",
};

// ---------------------------------------------------------------- check

TEST_F(CliTest, CheckPrintsOkWithNodesAndDepthForGoodFiles) {
  write("exploration.xml", kExploration);
  write("one.xml", "<BehaviorTree><Attraction arg0=\"2.5\"/></BehaviorTree>");
  copyFixture("canonical.xml");
  const Result r = run({"check", "exploration.xml", "one.xml", "canonical.xml"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "exploration.xml: ok (6 nodes, depth 2)\none.xml: ok (1 node, depth 0)\n"
                   "canonical.xml: ok (14 nodes, depth 4)\n");
  EXPECT_EQ(r.err, "");
}

TEST_F(CliTest, CheckReportsAllProblemsOnStderrAndExits1) {
  write("good.xml", kExploration);
  write("bad.xml", kBadTree);
  const Result r = run({"check", "good.xml", "bad.xml", "good.xml"});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "good.xml: ok (6 nodes, depth 2)\ngood.xml: ok (6 nodes, depth 2)\n");
  EXPECT_EQ(lines(r.err), kBadTreeProblems);
}

TEST_F(CliTest, CheckNamesMissingEmptyAndMalformedFiles) {
  write("empty.xml", "");
  write("broken.xml", "<root>\n  <BehaviorTree ID=\"A\">\n    <Stop>\n  </BehaviorTree>\n</root>\n");
  const Result r = run({"check", "none.xml", "empty.xml", "broken.xml"});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(lines(r.err), (Lines{"none.xml: cannot read the file: No such file or directory",
                                 "empty.xml: empty file: expected an XML document with <root> or <BehaviorTree>",
                                 "broken.xml:3: malformed XML: a closing tag does not match its opening tag"}));
}

TEST_F(CliTest, CheckNeedsAFile) {
  const Result r = run({"check"});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("FILE is required"), std::string::npos) << r.err;
}

TEST_F(CliTest, EveryCoreCommandHasHelp) {
  for (const char* command : {"check", "fmt", "expand", "tick"}) {
    const Result r = run({command, "--help"});
    EXPECT_EQ(r.status, 0) << command;
    EXPECT_NE(r.out.find("Usage:"), std::string::npos) << command << ": " << r.out;
    EXPECT_NE(r.out.find("--library"), std::string::npos) << command;
  }
  const Result top = run({"--help"});
  EXPECT_EQ(top.status, 0);
  for (const char* command : {"check", "fmt", "expand", "tick"}) EXPECT_NE(top.out.find(command), std::string::npos);
}

TEST_F(CliTest, BadCommandsAndFlagsGiveANonZeroExit) {
  write("t.xml", kExploration);
  const std::vector<std::vector<std::string>> bad{
      {},
      {"nosuchcommand"},
      {"check", "--bogus", "t.xml"},
      {"fmt"},
      {"fmt", "t.xml", "--bogus"},
      {"expand"},
      {"tick"},
      {"tick", "t.xml", "--ticks", "0"},
      {"tick", "t.xml", "--ticks", "abc"},
      {"tick", "t.xml", "--ticks"},
      {"tick", "t.xml", "--seed", "x"},
      {"tick", "t.xml", "--set"},
      {"tick", "t.xml", "--library", "missing.xml"},
  };
  for (const auto& args : bad) {
    const Result r = run(args);
    EXPECT_NE(r.status, 0) << ::testing::PrintToString(args);
    EXPECT_NE(r.status, -1) << "crashed: " << ::testing::PrintToString(args);
    EXPECT_FALSE(r.err.empty()) << ::testing::PrintToString(args);
  }
}

// ---------------------------------------------------------------- fmt

TEST_F(CliTest, FmtWritesCanonicalCompactXmlOnStdout) {
  copyFixture("explicit_v4.xml");
  copyFixture("messy_compact.xml");
  for (const char* name : {"explicit_v4.xml", "messy_compact.xml"}) {
    const Result r = run({"fmt", name});
    EXPECT_EQ(r.status, 0) << name;
    EXPECT_EQ(r.out, fixture("canonical.xml")) << name;
    EXPECT_EQ(r.err, "") << name;
    EXPECT_EQ(read(name), fixture(name)) << "fmt without -i changed " << name;
  }
}

TEST_F(CliTest, FmtOfItsOwnOutputIsTheIdentity) {
  copyFixture("groot1_v3.xml");
  const Result first = run({"fmt", "groot1_v3.xml"});
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_EQ(first.out, fixture("groot1_v3.canonical.xml"));
  write("once.xml", first.out);
  const Result second = run({"fmt", "once.xml"});
  EXPECT_EQ(second.status, 0);
  EXPECT_EQ(second.out, first.out);
}

TEST_F(CliTest, FmtInPlaceRewritesTheFileAndLeavesNoTemporaryFile) {
  copyFixture("messy_compact.xml");
  const Result r = run({"fmt", "-i", "messy_compact.xml"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(read("messy_compact.xml"), fixture("canonical.xml"));
  EXPECT_EQ(listing(), Lines{"messy_compact.xml"});
  // Idempotent, with the long flag too.
  const Result again = run({"fmt", "--in-place", "messy_compact.xml"});
  EXPECT_EQ(again.status, 0);
  EXPECT_EQ(read("messy_compact.xml"), fixture("canonical.xml"));
  EXPECT_EQ(listing(), Lines{"messy_compact.xml"});
}

TEST_F(CliTest, FmtOfABadFileChangesNothingAndExits1) {
  write("bad.xml", kBadTree);
  const Result r = run({"fmt", "-i", "bad.xml"});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(lines(r.err), kBadTreeProblems);
  EXPECT_EQ(read("bad.xml"), kBadTree);
  EXPECT_EQ(listing(), Lines{"bad.xml"});
  const Result toStdout = run({"fmt", "bad.xml"});
  EXPECT_EQ(toStdout.status, 1);
  EXPECT_EQ(toStdout.out, "");
}

// ---------------------------------------------------------------- expand

const char* kWithBehaviours = R"(<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveFallback>
      <Avoidance/>
      <SubTree ID="Gather"/>
    </ReactiveFallback>
  </BehaviorTree>
  <BehaviorTree ID="Gather">
    <ReactiveSequence>
      <NeighbourCount arg0="-2" arg1="3"/>
      <Attraction arg0="2.5"/>
    </ReactiveSequence>
  </BehaviorTree>
</root>
)";

const char* kWithBehavioursExpanded = R"(<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <Mulav arg0="{vscr}" arg1="{vzero}" arg2="0.500" arg3="{vprox}"/>
        <Ifsect arg0="{vscr}" arg1="0" arg2="127"/>
        <Mulav arg0="{vvote}" arg1="{vzero}" arg2="-5.000" arg3="{vprox}"/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Ifprob arg0="{sn}" arg1="-2.000" arg2="3.000"/>
        <ReactiveSequence>
          <ReactiveFallback>
            <ReactiveSequence>
              <Ifprob arg0="{sn}" arg1="15.000" arg2="0.500"/>
              <Mulav arg0="{vscr}" arg1="{vzero}" arg2="2.500" arg3="{vattr}"/>
            </ReactiveSequence>
            <Movcv arg0="{vscr}" arg1="0"/>
          </ReactiveFallback>
          <Mulav arg0="{vvote}" arg1="{vscr}" arg2="-5.000" arg3="{vprox}"/>
        </ReactiveSequence>
      </ReactiveSequence>
    </ReactiveFallback>
  </BehaviorTree>
</root>
)";

TEST_F(CliTest, ExpandGivesPrimitiveNodesOnly) {
  write("tree.xml", kWithBehaviours);
  const Result r = run({"expand", "tree.xml"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, kWithBehavioursExpanded);
  EXPECT_EQ(r.err, "");
  // The expansion is a good tree, and already canonical.
  write("expanded.xml", r.out);
  EXPECT_EQ(run({"check", "expanded.xml"}).out, "expanded.xml: ok (14 nodes, depth 5)\n");
  EXPECT_EQ(run({"fmt", "expanded.xml"}).out, r.out);
  EXPECT_EQ(run({"expand", "expanded.xml"}).out, r.out);
}

TEST_F(CliTest, ExpandWritesToAFileWithOutput) {
  write("tree.xml", kWithBehaviours);
  const Result r = run({"expand", "tree.xml", "-o", "out.xml"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(read("out.xml"), kWithBehavioursExpanded);
  EXPECT_EQ(listing(), (Lines{"out.xml", "tree.xml"}));
}

TEST_F(CliTest, ExpandOfABadFileExits1) {
  write("bad.xml", kBadTree);
  const Result r = run({"expand", "bad.xml"});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(lines(r.err), kBadTreeProblems);
}

// ---------------------------------------------------------------- --library

const char* kUserLibrary = R"(<root>
  <BehaviorTree ID="Wander" kind="Action" arg0="f5: strength">
    <Mulav arg0="{vvote}" arg1="{vzero}" arg2="$arg0" arg3="{vattr}"/>
  </BehaviorTree>
  <BehaviorTree ID="Crowded" kind="Condition" arg0="fx53: centre">
    <NeighbourCount arg0="15" arg1="$arg0"/>
  </BehaviorTree>
</root>
)";

const char* kUsesLibrary = R"(<BehaviorTree>
  <ReactiveFallback>
    <Crowded arg0="2.5"/>
    <Wander arg0="-2"/>
  </ReactiveFallback>
</BehaviorTree>
)";

TEST_F(CliTest, LibraryAddsUserBehavioursToEveryCommand) {
  write("mine.xml", kUserLibrary);
  write("tree.xml", kUsesLibrary);
  write("plain.xml", kExploration);
  // Without the library the behaviours are unknown.
  const Result without = run({"check", "tree.xml"});
  EXPECT_EQ(without.status, 1);
  EXPECT_EQ(lines(without.err), (Lines{"tree.xml:3: /BehaviorTree[MainTree]/ReactiveFallback/Crowded: unknown node <Crowded>",
                                       "tree.xml:4: /BehaviorTree[MainTree]/ReactiveFallback/Wander: unknown node <Wander>"}));
  // --library before the files takes one file; every later name is a tree.
  const Result check = run({"check", "--library", "mine.xml", "tree.xml", "plain.xml"});
  EXPECT_EQ(check.status, 0) << check.err;
  EXPECT_EQ(check.out, "tree.xml: ok (3 nodes, depth 1)\nplain.xml: ok (6 nodes, depth 2)\n");
  const Result fmt = run({"fmt", "tree.xml", "--library", "mine.xml"});
  EXPECT_EQ(fmt.status, 0) << fmt.err;
  EXPECT_EQ(fmt.out, R"(<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Crowded arg0="2.500"/>
      <Wander arg0="-2.000"/>
    </ReactiveFallback>
  </BehaviorTree>
</root>
)");
  const Result expand = run({"expand", "--library", "mine.xml", "tree.xml"});
  EXPECT_EQ(expand.status, 0) << expand.err;
  EXPECT_EQ(expand.out, R"(<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Ifprob arg0="{sn}" arg1="15.000" arg2="2.500"/>
      <Mulav arg0="{vvote}" arg1="{vzero}" arg2="-2.000" arg3="{vattr}"/>
    </ReactiveFallback>
  </BehaviorTree>
</root>
)");
  // sn = 0: not crowded, so Wander votes -2 vattr = (2, π) with vattr = (1, 0).
  const Result tick = run({"tick", "--library", "mine.xml", "tree.xml", "--ticks", "2"});
  EXPECT_EQ(tick.status, 0) << tick.err;
  EXPECT_EQ(tick.out, "{\"tick\":1,\"status\":\"SUCCESS\",\"pvote\":0,\"vvote\":[2,-3.141592653589793],\"sscr\":0,\"vscr\":[0,0]}\n"
                      "{\"tick\":2,\"status\":\"SUCCESS\",\"pvote\":0,\"vvote\":[2,-3.141592653589793],\"sscr\":0,\"vscr\":[0,0]}\n");
}

TEST_F(CliTest, ABadLibraryIsReportedAndExits1) {
  write("lib.xml", R"(<root>
  <BehaviorTree ID="Loop">
    <Sequence>
      <Loop/>
    </Sequence>
  </BehaviorTree>
</root>
)");
  write("tree.xml", kExploration);
  for (const char* command : {"check", "fmt", "expand", "tick"}) {
    const Result r = run({command, "tree.xml", "--library", "lib.xml"});
    EXPECT_EQ(r.status, 1) << command;
    EXPECT_EQ(r.out, "") << command;
    EXPECT_EQ(r.err, "lib.xml:4: /BehaviorTree[Loop]/Sequence/Loop: behaviour Loop uses itself (Loop -> Loop)\n") << command;
  }
}

// ---------------------------------------------------------------- tick

TEST_F(CliTest, TickPrintsOneJsonLineOfTheIssuesForm) {
  write("t.xml", "<BehaviorTree><Movcv arg0=\"{vvote}\" arg1=\"0\"/></BehaviorTree>");
  const Result r = run({"tick", "t.xml", "--set", "vscr=[0.5;3.14159]"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "{\"tick\":1,\"status\":\"SUCCESS\",\"pvote\":0,\"vvote\":[1,0],\"sscr\":0,\"vscr\":[0.5,3.14159]}\n");
  EXPECT_EQ(r.err, "");
}

TEST_F(CliTest, TickTicksNTimesAndPrintsEveryTick) {
  write("t.xml", "<BehaviorTree><Sequence><Movcs arg0=\"{pvote}\" arg1=\"-128\"/><Mulas arg0=\"{sscr}\" arg1=\"{sscr}\" "
                 "arg2=\"0.5\" arg3=\"{sn}\"/></Sequence></BehaviorTree>");
  // sn is held at 3 before every tick; sscr starts at 10 and keeps its value between ticks.
  const Result r = run({"tick", "t.xml", "--ticks", "3", "--set", "sn=3", "--set", "sscr=10"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.out), (Lines{
                              "{\"tick\":1,\"status\":\"SUCCESS\",\"pvote\":-128,\"vvote\":[0,0],\"sscr\":11.5,\"vscr\":[0,0]}",
                              "{\"tick\":2,\"status\":\"SUCCESS\",\"pvote\":-128,\"vvote\":[0,0],\"sscr\":13,\"vscr\":[0,0]}",
                              "{\"tick\":3,\"status\":\"SUCCESS\",\"pvote\":-128,\"vvote\":[0,0],\"sscr\":14.5,\"vscr\":[0,0]}",
                          }));
}

TEST_F(CliTest, TickHoldsReadOnlyEntriesAndStartsFromTheDefaults) {
  // vvote = vhome + vprox: --set values before every tick; unset entries hold the defaults
  // of a robot sensing nothing: vattr = vlift = (1, 0).
  write("t.xml", R"(<BehaviorTree><Sequence>
  <Mulav arg0="{vvote}" arg1="{vhome}" arg2="1" arg3="{vprox}"/>
  <Mulav arg0="{vscr}" arg1="{vattr}" arg2="1" arg3="{vlift}"/>
</Sequence></BehaviorTree>)");
  const Result r = run({"tick", "t.xml", "--ticks", "2", "--set", "vhome=[1;0]", "--set", "{vprox}=[1;1.5707963267948966]"});
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string line = "\"status\":\"SUCCESS\",\"pvote\":0,\"vvote\":[1.4142135623730951,0.7853981633974483],"
                           "\"sscr\":0,\"vscr\":[2,0]}";
  EXPECT_EQ(lines(r.out), (Lines{"{\"tick\":1," + line, "{\"tick\":2," + line}));
}

TEST_F(CliTest, TickPrintsAnglesInMinusPiToPi) {
  write("t.xml", "<BehaviorTree><AlwaysSuccess/></BehaviorTree>");
  EXPECT_EQ(run({"tick", "t.xml", "--set", "vscr=[1;3.141592653589793]"}).out,
            "{\"tick\":1,\"status\":\"SUCCESS\",\"pvote\":0,\"vvote\":[0,0],\"sscr\":0,\"vscr\":[1,-3.141592653589793]}\n");
  const auto [r, theta] = vectorField(run({"tick", "t.xml", "--set", "vscr=[2;7]"}).out, "vscr");
  EXPECT_NEAR(r, 2.0, 1e-12);
  EXPECT_NEAR(theta, 7 - 2 * std::numbers::pi, 1e-12);
  EXPECT_EQ(run({"tick", "t.xml", "--set", "vscr=[0;2]"}).out,  // a zero vector has angle 0
            "{\"tick\":1,\"status\":\"SUCCESS\",\"pvote\":0,\"vvote\":[0,0],\"sscr\":0,\"vscr\":[0,0]}\n");
}

TEST_F(CliTest, TickShowsTheOneWriteRule) {
  // A tree writing vvote twice: RUNNING, and the second write happens on the next tick.
  write("t.xml", R"(<BehaviorTree>
  <Sequence>
    <Movcv arg0="{vvote}" arg1="64"/>
    <Movcv arg0="{vvote}" arg1="0"/>
  </Sequence>
</BehaviorTree>)");
  const Result r = run({"tick", "t.xml", "--ticks", "3"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.out),
            (Lines{"{\"tick\":1,\"status\":\"RUNNING\",\"pvote\":0,\"vvote\":[1,1.5707963267948966],\"sscr\":0,\"vscr\":[0,0]}",
                   "{\"tick\":2,\"status\":\"SUCCESS\",\"pvote\":0,\"vvote\":[1,0],\"sscr\":0,\"vscr\":[0,0]}",
                   "{\"tick\":3,\"status\":\"RUNNING\",\"pvote\":0,\"vvote\":[1,1.5707963267948966],\"sscr\":0,\"vscr\":[0,0]}"}));
}

TEST_F(CliTest, TickIsDeterministicForASeed) {
  write("t.xml", kExploration);
  const std::vector<std::string> base{"tick", "t.xml", "--ticks", "5", "--set", "vprox=[0.5;0.2]"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  };
  const Result a = with({"--seed", "7"}), b = with({"--seed", "7"}), c = with({"--seed", "8"});
  const Result d = with({}), e = with({"--seed", "1"});
  for (const Result* r : {&a, &b, &c, &d, &e}) {
    EXPECT_EQ(r->status, 0) << r->err;
    EXPECT_EQ(lines(r->out).size(), 5u);
  }
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
  EXPECT_EQ(d.out, e.out);  // the default seed is 1
  // Every vote is a unit vector within ±π/2 of ∠(-vprox) = 0.2 - π.
  for (const auto& line : lines(a.out)) {
    const auto [r, theta] = vectorField(line, "vvote");
    EXPECT_NEAR(r, 1.0, 1e-12) << line;
    double offset = theta - (0.2 - std::numbers::pi);
    while (offset < -std::numbers::pi) offset += 2 * std::numbers::pi;
    while (offset >= std::numbers::pi) offset -= 2 * std::numbers::pi;
    EXPECT_LE(std::abs(offset), std::numbers::pi / 2 + 1e-12) << line;
  }
}

// Issue 30 item 1: a Groot 2 save of several trees has no main_tree_to_execute; compact finds
// the tree that no other uses and writes it out.
TEST_F(CliTest, CompactOfAGroot2SaveWithoutMainTreeFindsTheTopTree) {
  write("saved.xml", "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<root BTCPP_format=\"4\">\n"
                     "  <BehaviorTree ID=\"Search\">\n    <Action ID=\"Stop\"/>\n  </BehaviorTree>\n"
                     "  <BehaviorTree ID=\"Top\">\n    <Sequence>\n      <SubTree ID=\"Search\" _autoremap=\"true\"/>\n"
                     "    </Sequence>\n  </BehaviorTree>\n"
                     "  <TreeNodesModel>\n    <Action ID=\"Stop\"/>\n  </TreeNodesModel>\n</root>\n");
  const Result r = run({"compact", "saved.xml"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<root BTCPP_format=\"4\" main_tree_to_execute=\"Top\">\n"
                   "  <BehaviorTree ID=\"Search\">\n    <Stop/>\n  </BehaviorTree>\n"
                   "  <BehaviorTree ID=\"Top\">\n    <Sequence>\n      <SubTree ID=\"Search\"/>\n    </Sequence>\n"
                   "  </BehaviorTree>\n</root>\n");
}

// Issue 30 item 1: --main-tree NAME picks the tree that runs, on every command that reads a
// tree: a Groot 2 save of two unrelated trees (no main_tree_to_execute, no MainTree) is refused
// without it and read with it.
TEST_F(CliTest, MainTreeOptionPicksTheTreeThatRuns) {
  write("two.xml", "<root BTCPP_format=\"4\">\n"
                   "  <BehaviorTree ID=\"Wander\">\n    <Action ID=\"Exploration\"/>\n  </BehaviorTree>\n"
                   "  <BehaviorTree ID=\"Halt\">\n    <Action ID=\"Stop\"/>\n  </BehaviorTree>\n</root>\n");
  Result r = run({"check", "two.xml"});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "two.xml:1: several trees, no main_tree_to_execute, no MainTree and not exactly one tree "
                   "that no other uses: say which tree runs\n");
  r = run({"fmt", "two.xml", "--main-tree", "Halt"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "<root BTCPP_format=\"4\" main_tree_to_execute=\"Halt\">\n"
                   "  <BehaviorTree ID=\"Wander\">\n    <Exploration/>\n  </BehaviorTree>\n"
                   "  <BehaviorTree ID=\"Halt\">\n    <Stop/>\n  </BehaviorTree>\n</root>\n");
  // Before the subcommand too, and over a main_tree_to_execute the file has.
  write("named.xml", r.out);
  r = run({"--main-tree", "Wander", "check", "named.xml"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "named.xml: ok (1 node, depth 0)\n");
  r = run({"tick", "named.xml", "--main-tree", "Wander"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"vvote\":[1,0]"), std::string::npos) << r.out;  // Exploration votes to go on
  r = run({"tick", "named.xml"});
  EXPECT_NE(r.out.find("\"vvote\":[0,0]"), std::string::npos) << r.out;  // Stop votes to stand still
  r = run({"simulate", "named.xml", "--main-tree", "Wander", "--runs", "1", "--json"});
  EXPECT_EQ(r.status, 0) << r.err;
  r = run({"check", "two.xml", "--main-tree", "Hlat"});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "two.xml:1: --main-tree names no tree of the file: \"Hlat\" (did you mean Halt?)\n");
  // Groot files too (compact), and the program's own trees are not affected (simulate above
  // ran its exploration tree as always).
  r = run({"compact", "two.xml", "--main-tree", "Wander"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("main_tree_to_execute=\"Wander\""), std::string::npos) << r.out;
}

// Issue 30 item 11: one long run shows its progress through simulated time, and the run is the
// same as without it (the progress is a sink that sees every step and changes nothing).
TEST_F(CliTest, OneLongRunShowsItsProgressThroughSimulatedTime) {
  write("t.xml", kExploration);
  write("many.xml", "<Scenario>\n<Arena width=\"12\" height=\"12\"/>\n"
                    "<Robots count=\"200\" xmin=\"0\" xmax=\"5.5\" ymin=\"-5.5\" ymax=\"5.5\"/>\n"
                    "<Times explore=\"0\" control=\"35\"/>\n<Load porters=\"2\" x=\"-4\" y=\"0\"/>\n</Scenario>\n");
  // 200 robots x 350 steps = 70,000 robot-steps: too short to show anything.
  const Result shortRun = run({"simulate", "t.xml", "--scenario", "many.xml", "--json"});
  EXPECT_EQ(shortRun.status, 0) << shortRun.err;
  EXPECT_EQ(shortRun.err, "");
  write("more.xml", "<Scenario>\n<Arena width=\"12\" height=\"12\"/>\n"
                    "<Robots count=\"400\" xmin=\"0\" xmax=\"5.5\" ymin=\"-5.5\" ymax=\"5.5\"/>\n"
                    "<Times explore=\"5\" control=\"50\"/>\n<Load porters=\"2\" x=\"-4\" y=\"0\"/>\n</Scenario>\n");
  const Result shown = run({"simulate", "t.xml", "--scenario", "more.xml", "--json"});  // 400 x 550 = 220,000
  EXPECT_EQ(shown.status, 0) << shown.err;
  EXPECT_EQ(shown.err, "simulate: 10/55 s simulated\nsimulate: 20/55 s simulated\nsimulate: 30/55 s simulated\n"
                       "simulate: 40/55 s simulated\nsimulate: 50/55 s simulated\nsimulate: 55/55 s simulated\n");
  const Result traced = run({"simulate", "t.xml", "--scenario", "more.xml", "--json", "--trace", "more.trace"});
  EXPECT_EQ(traced.out, shown.out);  // the same run, with the trace written too
  EXPECT_EQ(traced.err, shown.err);
  EXPECT_TRUE(fs::exists(work() / "more.trace"));
}

// Issue 30 item 3: a vector goes in as tick prints it, [r,theta]; [r;theta] is read too.
TEST_F(CliTest, TickReadsVectorsInTheFormItPrints) {
  write("t.xml", "<BehaviorTree><Mulav arg0=\"{vvote}\" arg1=\"{vzero}\" arg2=\"1\" arg3=\"{vprox}\"/></BehaviorTree>");
  const Result comma = run({"tick", "t.xml", "--set", "vprox=[0.5,1.5]"});
  EXPECT_EQ(comma.status, 0) << comma.err;
  EXPECT_EQ(comma.out, "{\"tick\":1,\"status\":\"SUCCESS\",\"pvote\":0,\"vvote\":[0.5,1.5],\"sscr\":0,\"vscr\":[0,0]}\n");
  const Result semicolon = run({"tick", "t.xml", "--set", "vprox=[0.5;1.5]"});
  EXPECT_EQ(semicolon.out, comma.out);
}

TEST_F(CliTest, TickRefusesBadSettings) {
  write("t.xml", kExploration);
  const std::vector<std::pair<std::string, std::string>> cases{
      {"foo=1", "swarmbt tick: --set foo=1: unknown blackboard entry foo"},
      {"vprox=3", "swarmbt tick: --set vprox=3: vprox is a vector: give [r,theta] with theta in radians"},
      {"vprox={vhome}", "swarmbt tick: --set vprox={vhome}: vprox is a vector: give [r,theta] with theta in radians"},
      {"sn=[1;0]", "swarmbt tick: --set sn=[1;0]: sn is a scalar: give a number"},
      {"sn=abc", "swarmbt tick: --set sn=abc: the value is not a number, [r,theta] vector or {entry}"},
      {"sn=", "swarmbt tick: --set sn=: the value is an empty value"},
      {"vprox=[-1;0]", "swarmbt tick: --set vprox=[-1;0]: the value is a vector with a negative length"},
      {"pvote=1", "swarmbt tick: --set pvote=1: pvote is reset before every tick and cannot be set"},
      {"vvote=[1;0]", "swarmbt tick: --set vvote=[1;0]: vvote is reset before every tick and cannot be set"},
      {"szero=1", "swarmbt tick: --set szero=1: szero is a constant and cannot be set"},
      {"vzero=[1;0]", "swarmbt tick: --set vzero=[1;0]: vzero is a constant and cannot be set"},
      {"sn", "swarmbt tick: --set sn: expected NAME=VALUE"},
  };
  for (const auto& [setting, message] : cases) {
    const Result r = run({"tick", "t.xml", "--set", setting});
    EXPECT_EQ(r.status, 1) << setting;
    EXPECT_EQ(r.out, "") << setting;
    EXPECT_EQ(r.err, message + "\n") << setting;
  }
}

TEST_F(CliTest, TickOfABadOrMissingTreeExits1) {
  write("bad.xml", kBadTree);
  const Result r = run({"tick", "bad.xml"});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(lines(r.err), kBadTreeProblems);
  const Result missing = run({"tick", "none.xml"});
  EXPECT_EQ(missing.status, 1);
  EXPECT_EQ(missing.err, "none.xml: cannot read the file: No such file or directory\n");
}

// ---- issue 10: one exit-code rule, numbers, limits, files kept as they are ----------------

TEST_F(CliTest, EveryUsageErrorExits1) {
  write("t.xml", kExploration);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"check"}, {"check", "t.xml", "--no-such-option"}, {"tick", "t.xml", "--ticks", "0"},
        {"tick", "t.xml", "--seed", "-1"}, {"tick", "t.xml", "--seed", ""}, {"tick", "t.xml", "--seed", "18446744073709551616"},
        {"tick", "t.xml", "--ticks", "0x10"}, {"tick", "t.xml", "--ticks", "+-1"}, {"nosuchcommand"},
        {"check", "--max-nodes", "0", "t.xml"}}) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 1) << args.size() << " " << (args.size() > 1 ? args[1] + " " + args.back() : args[0]) << ": " << r.err;
    EXPECT_FALSE(r.err.empty());
  }
  EXPECT_EQ(run({"--help"}).status, 0);
  EXPECT_EQ(run({"--version"}).status, 0);
}

TEST_F(CliTest, ASeedIsReadWhole) {
  write("t.xml", kExploration);
  const Result max = run({"tick", "t.xml", "--seed", "18446744073709551615"});
  EXPECT_EQ(max.status, 0) << max.err;
  const Result plus = run({"tick", "t.xml", "--seed", "+7"});
  const Result seven = run({"tick", "t.xml", "--seed", "7"});
  EXPECT_EQ(plus.status, 0) << plus.err;
  EXPECT_EQ(plus.out, seven.out);
}

TEST_F(CliTest, LimitsAreOptionsBeforeOrAfterTheSubcommand) {
  write("t.xml", kExploration);
  const Result low = run({"check", "t.xml", "--max-nodes", "3"});
  EXPECT_EQ(low.status, 1);
  EXPECT_EQ(low.err, "t.xml:1: /BehaviorTree[MainTree]: the main tree MainTree has 6 nodes once SubTrees and behaviours "
                     "are inlined, more than the limit of 3 (--max-nodes raises it)\n");
  EXPECT_EQ(run({"--max-nodes", "3", "check", "t.xml"}).err, low.err);
  EXPECT_EQ(run({"check", "t.xml", "--max-nodes", "6"}).status, 0);
}

TEST_F(CliTest, FmtInPlaceThroughASymlinkFormatsTheTargetAndKeepsTheLinkAndMode) {
  write("target.xml", "<BehaviorTree><Movcs arg0=\"{pvote}\"   arg1=\"+1\"/></BehaviorTree>");
  fs::permissions(work() / "target.xml", fs::perms(0640));
  fs::create_symlink("target.xml", work() / "link.xml");
  const Result r = run({"fmt", "-i", "link.xml"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(work() / "link.xml"));
  EXPECT_EQ(read("target.xml"), "<root main_tree_to_execute=\"MainTree\">\n  <BehaviorTree ID=\"MainTree\">\n"
                                "    <Movcs arg0=\"{pvote}\" arg1=\"1\"/>\n  </BehaviorTree>\n</root>\n");
  EXPECT_EQ(fs::status(work() / "target.xml").permissions() & fs::perms::mask, fs::perms(0640));
}

// ---------------------------------------------------------------- outputs (issue 29)

// Item 7: a failed write to standard output is one line naming the command and the reason.
TEST_F(CliTest, AFailedWriteToStandardOutputIsOneLineAndStatus1) {
  if (::access("/dev/full", W_OK) != 0) GTEST_SKIP() << "no /dev/full";
  write("t.xml", kExploration);
  const std::vector<std::vector<std::string>> commands = {
      {"fmt", "t.xml"},        {"check", "t.xml"},  {"expand", "t.xml"},
      {"compact", "t.xml"},    {"groot", "t.xml"},  {"tick", "t.xml"},
      {"simulate", "t.xml", "--runs", "1", "--threads", "1"}};
  for (const auto& args : commands) {
    std::string command = "cd " + test_support::quote(work().string()) + " && " + test_support::quote(SWARMBT_EXE);
    for (const auto& a : args) command += " " + test_support::quote(a);
    command += " >/dev/full 2>err";
    const int raw = std::system(command.c_str());
    ASSERT_TRUE(raw != -1 && WIFEXITED(raw)) << args[0];
    EXPECT_EQ(WEXITSTATUS(raw), 1) << args[0];
    EXPECT_EQ(read("err"), "swarmbt " + args[0] + ": cannot write standard output: No space left on device\n") << args[0];
  }
}

// Item 3: an output that is a device is written into, never replaced by a regular file.
TEST_F(CliTest, AnOutputDeviceStaysADevice) {
  write("t.xml", kExploration);
  const Result r = run({"expand", "t.xml", "-o", "/dev/null"});
  EXPECT_EQ(r.status, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  if (::access("/dev/full", W_OK) == 0) {
    const Result full = run({"expand", "t.xml", "-o", "/dev/full"});
    EXPECT_EQ(full.status, 1);
    EXPECT_EQ(full.err, "swarmbt expand: cannot write /dev/full: write: No space left on device\n");
  }
}

// Item 6: --max-depth stops at the deepest tree a file can hold, and a SubTree chain that
// deep is checked, ticked and expanded into a file that reads back.
TEST_F(CliTest, TheDeepestAcceptedTreeIsExpandedIntoAFileThatReadsBack) {
  std::string text = "<root main_tree_to_execute=\"T0\">\n";
  for (int k = 0; k < 96; ++k)
    text += "<BehaviorTree ID=\"T" + std::to_string(k) + "\"><Inverter><SubTree ID=\"T" + std::to_string(k + 1) +
            "\"/></Inverter></BehaviorTree>\n";
  text += "<BehaviorTree ID=\"T96\"><AlwaysFailure/></BehaviorTree>\n</root>\n";
  write("chain.xml", text);
  const Result raised = run({"check", "chain.xml", "--max-depth", "97"});
  EXPECT_EQ(raised.status, 1);
  EXPECT_EQ(raised.err.substr(0, raised.err.find('\n')), "--max-depth: must be an integer in 1..96, got \"97\"");
  const Result checked = run({"check", "chain.xml", "--max-nesting", "1000"});
  EXPECT_EQ(checked.status, 0) << checked.err;
  const Result ticked = run({"tick", "chain.xml", "--max-nesting", "1000"});
  EXPECT_EQ(ticked.status, 0) << ticked.err;
  EXPECT_NE(ticked.out.find("\"status\":\"FAILURE\""), std::string::npos) << ticked.out;  // 96 Inverters over a FAILURE
  const Result expanded = run({"expand", "chain.xml", "--max-nesting", "1000", "-o", "flat.xml"});
  EXPECT_EQ(expanded.status, 0) << expanded.err;
  const Result back = run({"check", "flat.xml"});
  EXPECT_EQ(back.status, 0) << back.err;
}

// Item 8: a long command-line value is quoted by its start and length, as in files.
TEST_F(CliTest, LongCommandLineValuesAreQuotedByTheirStart) {
  write("t.xml", kExploration);
  const std::string nines(5000, '9');
  const std::string shown = std::string(80, '9') + "... (5000 bytes)";
  const Result seed = run({"simulate", "t.xml", "--seed", nines});
  EXPECT_EQ(seed.status, 1);
  EXPECT_EQ(seed.err.substr(0, seed.err.find('\n')),
            "--seed: must be an integer in 0..18446744073709551615, got \"" + shown + "\"");
  const Result values = run({"robustness", "t.xml", "--axis", "loss", "--values", "0," + nines + "x"});
  EXPECT_EQ(values.status, 1);
  EXPECT_EQ(values.err, "swarmbt robustness: --values: \"" + std::string(80, '9') + "... (5001 bytes)\" is not a number\n");
  const Result axis = run({"robustness", "t.xml", "--axis", std::string(5000, 'a'), "--values", "0"});
  EXPECT_EQ(axis.status, 1);
  EXPECT_EQ(axis.err.substr(0, axis.err.find(" (expected")),
            "swarmbt robustness: unknown axis \"" + std::string(80, 'a') + "... (5000 bytes)\"");
}

// Item 12: an output that is an input is refused before anything is written, through links.
TEST_F(CliTest, AnOutputThatIsAnInputIsRefusedAndTheInputKept) {
  write("t.xml", kExploration);
  fs::create_symlink("t.xml", work() / "link.xml");
  const std::vector<std::vector<std::string>> commands = {{"expand", "t.xml", "-o", "./t.xml"},
                                                          {"compact", "link.xml", "-o", "t.xml"},
                                                          {"groot", "t.xml", "-o", "link.xml"},
                                                          {"simulate", "t.xml", "--trace", "t.xml"},
                                                          {"simulate", "t.xml", "--replay", "link.xml"}};
  const std::vector<std::string> said = {"the output ./t.xml is the input t.xml", "the output t.xml is the input link.xml",
                                         "the output link.xml is the input t.xml", "the output t.xml is the input t.xml",
                                         "the output link.xml is the input t.xml"};
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const Result r = run(commands[i]);
    EXPECT_EQ(r.status, 1) << commands[i][0];
    EXPECT_EQ(r.err, "swarmbt " + commands[i][0] + ": " + said[i] + "; write to another file (nothing was written)\n");
    EXPECT_EQ(read("t.xml"), kExploration) << commands[i][0];
  }
  EXPECT_TRUE(fs::is_symlink(work() / "link.xml"));
}

// Item 12: seeds S, S+1, ... that would pass 2^64 - 1 are an error, not a wrap to seed 0.
TEST_F(CliTest, RunSeedsPastTheLargestSeedAreAnError) {
  write("t.xml", kExploration);
  const Result r = run({"simulate", "t.xml", "--seed", "18446744073709551615", "--runs", "2"});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "swarmbt simulate: --runs 2 from seed 18446744073709551615 goes past the largest seed, "
                   "18446744073709551615\n");
  const Result one = run({"simulate", "t.xml", "--seed", "18446744073709551615", "--runs", "1", "--json"});
  EXPECT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.out.find("\"runs\":[{\"seed\":18446744073709551615,"), std::string::npos) << one.out;
}

// Item 12: a run folder that cannot be created is named with the reason.
TEST_F(CliTest, ARunFolderThatCannotBeCreatedIsNamedWithTheReason) {
  if (::geteuid() == 0) {
    // root writes into read-only folders; a file in the way fails for everyone.
    write("file", "x");
    const Result r = run({"evolve", "--config", SWARMBT_SOURCE_DIR "/examples/gp/deliver.xml", "--out", "file/run", "--seed", "1"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("cannot create the run folder file/run: Not a directory"), std::string::npos) << r.err;
    return;
  }
  fs::create_directory(work() / "ro");
  fs::permissions(work() / "ro", fs::perms(0555));
  const Result r = run({"evolve", "--config", SWARMBT_SOURCE_DIR "/examples/gp/deliver.xml", "--out", "ro/run", "--seed", "1"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cannot create the run folder ro/run: Permission denied"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace swarmbt
