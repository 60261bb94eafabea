// Opens replay pages in a real headless browser (Debian's chromium) and checks, from the DOM
// after the page's script ran, that the page loaded the trace and that moving the time slider
// moves the robots to where the trace and `swarmbt snapshot` put them.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <regex>

#include "tests/viz/fixture_trace.h"
#include "tests/viz/test_util.h"
#include "viz/scene_svg.h"
#include "viz/svg_text.h"
#include "viz/trace.h"

namespace swarmbt::viz {
namespace {

using testing::attribute;
using testing::firstTag;
using testing::firstText;
using testing::groupWithId;
using testing::shellQuote;
using testing::tagWithId;

/// The browser: $SWARMBT_CHROMIUM, else Debian's chromium; "" when there is none.
std::string findChromium() {
  if (const char* env = std::getenv("SWARMBT_CHROMIUM"); env && *env) return env;
  for (const char* path : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (::access(path, X_OK) == 0) return path;
  return "";
}

/// Declares `var`, the browser, or skips the test, loudly, when there is none.
#define REQUIRE_CHROMIUM(var)                                                                                    \
  const std::string var = findChromium();                                                                        \
  if (var.empty())                                                                                               \
  GTEST_SKIP() << "chromium is not installed (apt-get install -y chromium): the replay page was NOT checked in a " \
                  "browser"

/// The DOM of `url` after its scripts ran, as chromium --dump-dom prints it.
std::string dumpDom(const std::string& chromium, const std::string& url, const testing::TempDir& dir) {
  static int run = 0;
  const std::string profile = dir.file("profile" + std::to_string(run++));
  std::filesystem::create_directories(profile);
  const std::string command =
      "timeout 120 " + shellQuote(chromium) +
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
      " --disable-component-update --disable-sync --user-data-dir=" +
      shellQuote(profile) + " --virtual-time-budget=5000 --dump-dom " + shellQuote(url) + " 2>" +
      shellQuote(dir.file("chromium.log"));
  const testing::RunResult result = testing::runCommand(command, false);
  EXPECT_EQ(result.exit_code, 0) << command << "\n" << testing::readText(dir.file("chromium.log"));
  return result.output;
}

/// What a robot looks like in a page or an SVG: the attributes the replay changes.
std::string robotLook(const std::string& doc, int i) {
  const std::string g = groupWithId(doc, "robot-" + std::to_string(i));
  const std::string circle = firstTag(g, "circle"), text = firstTag(g, "text");
  return attribute(firstTag(g, "g"), "transform") + " heading " + attribute(firstTag(g, "line"), "transform") +
         " fill " + attribute(circle, "fill") + " stroke " + attribute(circle, "stroke") + " label '" +
         firstText(g, "text") + "' " + attribute(text, "fill");
}

std::string loadLook(const std::string& doc, int id) {
  const std::string g = groupWithId(doc, "load-" + std::to_string(id));
  const std::string polygon = firstTag(g, "polygon");
  return attribute(firstTag(g, "g"), "transform") + " " + attribute(firstTag(g.substr(1), "g"), "transform") +
         " opacity " + attribute(firstTag(g, "g"), "opacity") + " fill-opacity " + attribute(polygon, "fill-opacity") +
         " dash " + attribute(polygon, "stroke-dasharray");
}

TEST(ReplayBrowser, ReplayPageLoadsTheTraceAndTheSliderMovesTheRobots) {
  REQUIRE_CHROMIUM(chromium);
  testing::TempDir dir("browser");
  const testing::FixtureSpec spec{.robots = 16, .loads = 3, .duration_s = 130, .t_explore_s = 10};
  const std::string trace_path = dir.file("run.trace");
  testing::writeText(trace_path, testing::fixtureTrace(spec));
  const std::string html = dir.file("run.html");
  const std::string svg = dir.file("frame.svg");
  const std::string exe = shellQuote(SWARMBT_EXE);
  ASSERT_EQ(testing::runCommand(exe + " replay " + shellQuote(trace_path) + " -o " + shellQuote(html)).exit_code, 0);
  ASSERT_EQ(testing::runCommand(exe + " snapshot " + shellQuote(trace_path) + " --time 5 -o " + shellQuote(svg)).exit_code, 0);

  const std::string start = dumpDom(chromium, "file://" + html, dir);
  const std::string at5 = dumpDom(chromium, "file://" + html + "#t=5", dir);

  // The script ran and read the whole trace.
  for (const std::string* dom : {&start, &at5}) {
    EXPECT_EQ(firstText(*dom, "div id=\"status\""), "16 robots, 3 loads, 130.0 s") << dom->substr(0, 2000);
    EXPECT_EQ(attribute(firstTag(*dom, "body"), "data-ready"), "1");
  }
  EXPECT_EQ(attribute(tagWithId(start, "scene"), "data-step"), "0");
  EXPECT_EQ(firstText(start, "span id=\"clock\""), "t = 0.1 s (explore)");
  EXPECT_EQ(attribute(tagWithId(at5, "scene"), "data-step"), "49");
  EXPECT_EQ(attribute(tagWithId(at5, "scene"), "data-time"), "5");
  EXPECT_EQ(firstText(at5, "span id=\"clock\""), "t = 5.0 s (explore)");
  EXPECT_EQ(attribute(firstTag(at5, "input id=\"slider\""), "max"), "1299");

  // Moving the slider moved robot 0 to where the trace has it at 5 s.
  bt::Diagnostics diagnostics;
  const auto trace = readTrace(trace_path, diagnostics);
  ASSERT_TRUE(trace.has_value()) << bt::formatAll(diagnostics);
  const SceneLayout L = sceneLayout(trace->header);
  auto expected = [&](std::size_t step, int robot) {
    const RobotSample& r = trace->steps[step].robots[robot];
    return "translate(" + formatNumber(L.xPx(r.x_m), 2) + " " + formatNumber(L.yPx(r.y_m), 2) + ")";
  };
  const std::string robot0_start = attribute(tagWithId(start, "robot-0"), "transform");
  const std::string robot0_at5 = attribute(tagWithId(at5, "robot-0"), "transform");
  EXPECT_EQ(robot0_start, expected(0, 0));
  EXPECT_EQ(robot0_at5, expected(49, 0));
  EXPECT_NE(robot0_start, robot0_at5);

  // Every robot and load is drawn as `swarmbt snapshot --time 5` draws it: porters 2 and 3
  // with their platforms up in group 1, load 1 carried.
  const std::string snapshot = testing::readText(svg);
  for (int i = 0; i < spec.robots; ++i) EXPECT_EQ(robotLook(at5, i), robotLook(snapshot, i)) << "robot " << i;
  for (int id = 1; id <= spec.loads; ++id) EXPECT_EQ(loadLook(at5, id), loadLook(snapshot, id)) << "load " << id;
  EXPECT_NE(robotLook(at5, 2).find("fill #1f77b4 stroke #1f77b4 label '1' #ffffff"), std::string::npos)
      << robotLook(at5, 2);
  EXPECT_NE(loadLook(at5, 1).find("fill-opacity 0.6 dash none"), std::string::npos) << loadLook(at5, 1);
  EXPECT_NE(robotLook(start, 2), robotLook(at5, 2));
  EXPECT_EQ(firstText(at5, "text id=\"time\""), firstText(snapshot, "text id=\"time\""));
}

TEST(ReplayBrowser, PlayButtonAdvancesTheReplay) {
  REQUIRE_CHROMIUM(chromium);
  testing::TempDir dir("play");
  const std::string trace_path = dir.file("run.trace");
  testing::writeText(trace_path, testing::fixtureTrace());
  const std::string html = dir.file("run.html");
  ASSERT_EQ(testing::runCommand(shellQuote(SWARMBT_EXE) + " replay " + shellQuote(trace_path) + " -o " + shellQuote(html))
                .exit_code,
            0);
  // Press play, as a user would, with a script added at the end of the page. The browser runs
  // the page on virtual time (--virtual-time-budget=5000: 5 s pass at once, the same each run).
  auto playAt = [&](const std::string& speed) {
    std::string page = testing::readText(html);
    page.insert(page.rfind("</body>"), "<script>document.getElementById('speed').value = '" + speed +
                                           "'; document.getElementById('play').click();</script>");
    const std::string path = dir.file("play" + speed + ".html");
    testing::writeText(path, page);
    return dumpDom(chromium, "file://" + path, dir);
  };
  // At 32x the 10 s run is over after 0.3 s: the replay stopped at the last step.
  const std::string fast = playAt("32");
  EXPECT_EQ(firstText(fast, "div id=\"status\""), "4 robots, 2 loads, 10.0 s");
  EXPECT_EQ(attribute(tagWithId(fast, "scene"), "data-step"), "99");
  EXPECT_EQ(firstText(fast, "button id=\"play\""), "Play");
  EXPECT_EQ(firstText(fast, "span id=\"clock\""), "t = 10.0 s (control)");
  // At 1x it is still playing, somewhere after the start and before the end.
  const std::string slow = playAt("1");
  const std::string step = attribute(tagWithId(slow, "scene"), "data-step");
  ASSERT_FALSE(step.empty()) << slow.substr(0, 2000);
  EXPECT_GT(std::stoi(step), 0) << "playing moved the replay forward";
  EXPECT_LT(std::stoi(step), 99);
  EXPECT_EQ(firstText(slow, "button id=\"play\""), "Pause");
  EXPECT_NE(attribute(tagWithId(slow, "robot-0"), "transform"),
            attribute(tagWithId(testing::readText(html), "robot-0"), "transform"));
}

// The replay pages of two simulated runs: the shipped failures scenario (two robots stop for
// good at random times; the run of seed 1 ends with the third delivery at 62.5 s, after the
// first failure) and the continuous task (loads come back after each delivery). At the last step every
// robot and the time line look as `swarmbt snapshot` draws them: the failed robots grey, the
// deliveries counted.
TEST(ReplayBrowser, FailedRobotsAndDeliveriesAreDrawnAsTheSnapshotDrawsThem) {
  REQUIRE_CHROMIUM(chromium);
  testing::TempDir dir("failures");
  const std::string exe = shellQuote(SWARMBT_EXE);
  const std::string tree = shellQuote(std::string(SWARMBT_SOURCE_DIR) + "/examples/controllers/transport.xml");
  for (const char* name : {"failures", "continuous"}) {
    const std::string scenario = shellQuote(std::string(SWARMBT_SOURCE_DIR) + "/examples/scenarios/" + name + ".xml");
    const std::string trace_path = dir.file(std::string(name) + ".trace"), html = dir.file(std::string(name) + ".html"),
                      svg = dir.file(std::string(name) + ".svg");
    const testing::RunResult sim = testing::runCommand(exe + " simulate " + tree + " --scenario " + scenario + " --trace " +
                                                       shellQuote(trace_path) + " --replay " + shellQuote(html));
    ASSERT_EQ(sim.exit_code, 0) << sim.output;
    ASSERT_EQ(testing::runCommand(exe + " snapshot " + shellQuote(trace_path) + " -o " + shellQuote(svg)).exit_code, 0);
    bt::Diagnostics diagnostics;
    const auto trace = readTrace(trace_path, diagnostics);
    ASSERT_TRUE(trace.has_value()) << bt::formatAll(diagnostics);
    const TraceStep& last = trace->steps.back();

    const std::string end = dumpDom(chromium, "file://" + html + "#t=100000", dir);
    EXPECT_EQ(attribute(firstTag(end, "body"), "data-ready"), "1") << end.substr(0, 2000);
    const std::string snapshot = testing::readText(svg);
    int failed = 0;
    for (std::size_t i = 0; i < last.robots.size(); ++i) {
      const int r = static_cast<int>(i);
      EXPECT_EQ(robotLook(end, r), robotLook(snapshot, r)) << name << " robot " << i;
      EXPECT_EQ(robotLook(end, r).find("fill #9e9e9e") != std::string::npos, last.robots[i].failed) << robotLook(end, r);
      failed += last.robots[i].failed;
    }
    EXPECT_EQ(firstText(end, "text id=\"time\""), firstText(snapshot, "text id=\"time\""));
    EXPECT_EQ(firstText(end, "span id=\"clock\""), firstText(snapshot, "text id=\"time\""));
    if (std::string(name) == "failures") {
      EXPECT_EQ(failed, 1) << "of the 2 robots that fail, one fails before the last delivery (62.5 s)";
      EXPECT_EQ(firstText(end, "span id=\"clock\""), "t = 62.5 s (control)");
    } else {
      EXPECT_EQ(failed, 0);
      const int n = deliveriesAt(last);
      EXPECT_GT(n, 0);
      EXPECT_EQ(firstText(end, "span id=\"clock\""), "t = 610.0 s (control), " + std::to_string(n) + " deliveries");
    }
  }
}

// Issue 14: the replay page of a simulated 1,024-robot run (the shipped swarm1024 scenario,
// shortened to 45 s) opens and plays. Its 450 steps x 1,024 robots are more than
// kReplayMaxRobotSteps, so the page keeps every second step (and the last).
TEST(ReplayBrowser, AThousandRobotReplayOpensAndPlays) {
  REQUIRE_CHROMIUM(chromium);
  testing::TempDir dir("swarm");
  std::string scenario = testing::readText(std::string(SWARMBT_SOURCE_DIR) + "/examples/scenarios/swarm1024.xml");
  scenario = std::regex_replace(scenario, std::regex("<Times explore=\"10\" control=\"120\"/>"),
                                "<Times explore=\"2\" control=\"43\"/>");
  ASSERT_NE(scenario.find("control=\"43\""), std::string::npos);
  testing::writeText(dir.file("swarm.xml"), scenario);
  const std::string html = dir.file("swarm.html");
  const testing::RunResult sim = testing::runCommand(
      shellQuote(SWARMBT_EXE) + " simulate " + shellQuote(std::string(SWARMBT_SOURCE_DIR) + "/examples/controllers/transport.xml") +
      " --scenario " + shellQuote(dir.file("swarm.xml")) + " --replay " + shellQuote(html));
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const std::string page = testing::readText(html);
  EXPECT_LT(page.size(), 8'000'000u) << "the page of 226 frames of 1,024 robots";
  EXPECT_GT(page.size(), 3'000'000u);
  EXPECT_NE(page.find("226 of the 450 steps shown"), std::string::npos);

  // Opened at #t=30 it shows the last frame kept at or before 30 s: step 298 (t = 29.9), frame
  // 149 (recorded before pressing play). Then at 32x the remaining 15 s take 0.5 s of the 5 s of
  // virtual time: it played to the last frame.
  std::string played = page;
  played.insert(played.rfind("</body>"),
                "<script>document.body.setAttribute('data-start', document.getElementById('scene').getAttribute("
                "'data-step') + ' ' + document.getElementById('scene').getAttribute('data-time'));"
                "document.getElementById('speed').value = '32'; document.getElementById('play').click();</script>");
  testing::writeText(dir.file("play.html"), played);
  const std::string end = dumpDom(chromium, "file://" + dir.file("play.html") + "#t=30", dir);
  EXPECT_EQ(firstText(end, "div id=\"status\""), "1024 robots, 216 loads, 45.0 s") << end.substr(0, 2000);
  EXPECT_EQ(attribute(firstTag(end, "body"), "data-ready"), "1");
  EXPECT_EQ(attribute(firstTag(end, "body"), "data-start"), "149 29.9");
  EXPECT_EQ(attribute(tagWithId(end, "scene"), "data-step"), "225");
  EXPECT_EQ(attribute(tagWithId(end, "scene"), "data-time"), "45");
  EXPECT_EQ(firstText(end, "button id=\"play\""), "Play");
  EXPECT_NE(attribute(tagWithId(end, "robot-1023"), "transform"), attribute(tagWithId(page, "robot-1023"), "transform"));
}

}  // namespace
}  // namespace swarmbt::viz
