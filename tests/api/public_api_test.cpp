// The library's public API (docs/library.md, issue 12): a program that includes only installed
// headers reads a shipped controller, ticks it with its own sensor readings, and gets exactly
// the votes `swarmbt tick` prints for the same readings.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bt/json.h"
#include "nodes/robot_io.h"
#include "xml/controller.h"

namespace swarmbt {
namespace {

const std::string kSource = SWARMBT_SOURCE_DIR;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string run(const std::string& command) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return {};
  std::string out;
  std::array<char, 4096> buffer;
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) out.append(buffer.data(), n);
  EXPECT_EQ(::pclose(pipe), 0) << command;
  return out;
}

/// Made-up sensor readings, as --set flags and as the library's struct.
struct Readings {
  std::string flags;
  nodes::RobotInputs inputs;
};

std::vector<Readings> readings() {
  using bt::Vec2;
  std::vector<Readings> out;
  out.push_back({"", {}});  // a robot that senses nothing
  nodes::RobotInputs crowded;
  crowded.vprox = Vec2::polar(0.5, 1.0);
  crowded.vattr = Vec2::polar(2.25, -0.75);
  crowded.sn = 3;
  out.push_back({"--set 'vprox=[0.5;1]' --set 'vattr=[2.25;-0.75]' --set sn=3", crowded});
  nodes::RobotInputs underLoad;
  underLoad.vlift = Vec2::polar(0.05, -2.0);
  underLoad.vhome = Vec2::polar(3.5, 0.25);
  underLoad.sp = 2;
  underLoad.sr = 1;
  underLoad.vrecr = Vec2::polar(0.4, 2.5);
  out.push_back({"--set 'vlift=[0.05;-2]' --set 'vhome=[3.5;0.25]' --set sp=2 --set sr=1 --set 'vrecr=[0.4;2.5]'",
                 underLoad});
  nodes::RobotInputs obstacle;
  obstacle.vprox = Vec2::polar(0.9, 0.2);
  out.push_back({"--set 'vprox=[0.9;0.2]'", obstacle});
  return out;
}

TEST(PublicApi, TickingAShippedControllerGivesTheVotesOfSwarmbtTick) {
  constexpr int kTicks = 6;
  int compared = 0;
  for (const char* file : {"examples/controllers/transport.xml", "examples/gp/seed.xml", "examples/trees/exploration.xml"}) {
    bt::Diagnostics problems;
    const auto controller = xml::Controller::readFile(kSource + "/" + file, problems);
    ASSERT_TRUE(controller) << bt::formatAll(problems);
    ASSERT_TRUE(problems.empty());
    for (const Readings& r : readings()) {
      for (const std::uint64_t seed : {1u, 9u}) {
        const std::string out = run("'" + std::string(SWARMBT_EXE) + "' tick '" + kSource + "/" + file + "' --ticks " +
                                    std::to_string(kTicks) + " --seed " + std::to_string(seed) + " " + r.flags);
        std::istringstream lines(out);
        auto tree = controller->build(seed);
        ASSERT_TRUE(tree);
        for (int t = 1; t <= kTicks; ++t) {
          std::string line;
          ASSERT_TRUE(std::getline(lines, line)) << file << " " << r.flags;
          std::string error;
          const bt::Json want = bt::parseJson(line, &error);
          ASSERT_FALSE(want.is_discarded()) << error;
          bt::Status status{};
          const nodes::RobotVotes votes = nodes::tickRobot(*tree, r.inputs, &status);
          const std::string where = std::string(file) + " seed " + std::to_string(seed) + " " + r.flags + " tick " +
                                    std::to_string(t);
          EXPECT_EQ(want["tick"], t);
          EXPECT_EQ(want["status"], std::string(bt::toString(status))) << where;
          // swarmbt tick prints exact numbers, so the comparison is exact.
          EXPECT_EQ(want["pvote"].get<double>(), votes.pvote) << where;
          EXPECT_EQ(want["vvote"][0].get<double>(), votes.vvote.length()) << where;
          EXPECT_EQ(want["vvote"][1].get<double>(), votes.vvote.angle()) << where;
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 3 * 4 * 2 * kTicks);
}

TEST(PublicApi, BadFilesGiveEveryProblemAndNoController) {
  bt::Diagnostics problems;
  EXPECT_FALSE(xml::Controller::readText(
      "<BehaviorTree><ReactiveSequence><Mulav arg0=\"{vvote}\"/><Ifsect arg0=\"{vprox}\" arg1=\"0\" arg2=\"300\"/>"
      "</ReactiveSequence></BehaviorTree>",
      "robot.xml", problems));
  ASSERT_EQ(problems.size(), 4u) << bt::formatAll(problems);
  const std::string mulav = "robot.xml:1: /BehaviorTree[MainTree]/ReactiveSequence/Mulav: missing arg";
  EXPECT_EQ(problems[0].format(), mulav + "1: Mulav takes 4 arguments (arg0..arg3)");
  EXPECT_EQ(problems[1].format(), mulav + "2: Mulav takes 4 arguments (arg0..arg3)");
  EXPECT_EQ(problems[2].format(), mulav + "3: Mulav takes 4 arguments (arg0..arg3)");
  EXPECT_EQ(problems[3].format(),
            "robot.xml:1: /BehaviorTree[MainTree]/ReactiveSequence/Ifsect: arg2 must be an integer in -128..127, "
            "got \"300\"");
  problems.clear();
  EXPECT_FALSE(xml::Controller::readFile("/no/such/tree.xml", problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].format(), "/no/such/tree.xml: cannot read the file: No such file or directory");
  EXPECT_EQ(xml::loadLibrary({"/no/such/library.xml"}, problems), nullptr);
  EXPECT_EQ(problems.size(), 2u);
}

/// The headers a file includes with #include "...".
std::vector<std::string> quotedIncludes(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::string prefix = "#include \"";
    if (line.rfind(prefix, 0) != 0) continue;
    out.push_back(line.substr(prefix.size(), line.find('"', prefix.size()) - prefix.size()));
  }
  return out;
}

TEST(PublicApi, PublicHeadersIncludeOnlyPublicHeaders) {
  std::set<std::string> installed;
  std::istringstream list(SWARMBT_PUBLIC_HEADERS);
  for (std::string h; std::getline(list, h, ',');) installed.insert(h);
  ASSERT_GT(installed.size(), 20u);
  for (const char* h : {"xml/controller.h", "nodes/robot_blackboard.h", "sim/evaluation.h", "gp/run.h", "bt/json.h"})
    EXPECT_TRUE(installed.count(h)) << h;
  for (const std::string& header : installed)
    for (const std::string& include : quotedIncludes(slurp(kSource + "/" + header)))
      EXPECT_TRUE(installed.count(include)) << header << " includes the internal header " << include;
  for (const std::string& include : quotedIncludes(slurp(kSource + "/tests/api/public_api_test.cpp")))
    EXPECT_TRUE(installed.count(include)) << "this test includes the internal header " << include;
}

}  // namespace
}  // namespace swarmbt
