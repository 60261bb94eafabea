// The replay, snapshot and plot subcommands of the swarmbt program, run as a user runs them.
#include <gtest/gtest.h>

#include "tests/viz/fixture_trace.h"
#include "tests/viz/test_util.h"
#include "viz/fitness_plot.h"
#include "viz/replay.h"
#include "viz/scene_svg.h"
#include "viz/trace.h"

namespace swarmbt::viz {
namespace {

using testing::runCommand;
using testing::shellQuote;

const std::string kData = std::string(SWARMBT_SOURCE_DIR) + "/tests/data/viz/";
const std::string kExe = shellQuote(SWARMBT_EXE);

bool haveRsvgConvert() { return runCommand("command -v rsvg-convert >/dev/null").exit_code == 0; }

class VizCommands : public ::testing::Test {
 protected:
  void SetUp() override { testing::writeText(trace_, testing::fixtureTrace()); }
  Trace trace() const {
    bt::Diagnostics diagnostics;
    return *readTrace(trace_, diagnostics);
  }
  testing::TempDir dir_{"cli"};
  std::string trace_ = dir_.file("run.trace");
};

TEST_F(VizCommands, ReplayWritesThePage) {
  const std::string out = dir_.file("run.html");
  const auto r = runCommand(kExe + " replay " + shellQuote(trace_) + " -o " + shellQuote(out));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "wrote " + out + ": 4 robots, 2 loads, 10.0 s\n");
  EXPECT_EQ(testing::readText(out), replayHtml(trace(), "run.html"));
}

TEST_F(VizCommands, ReplayNamesTheBadLines) {
  const auto r = runCommand(kExe + " replay " + shellQuote(kData + "bad_steps.trace") + " -o " +
                            shellQuote(dir_.file("x.html")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.output, kData + "bad_steps.trace:2: not valid JSON: column 29: syntax error while parsing object - unexpected string literal; expected '}'\n" + kData +
                          "bad_steps.trace:3: robots: has 1 entries, the header says 2\n");
  EXPECT_FALSE(std::filesystem::exists(dir_.file("x.html")));
  EXPECT_NE(runCommand(kExe + " replay " + shellQuote(trace_)).exit_code, 0) << "-o is required";
}

TEST_F(VizCommands, SnapshotDrawsTheFrameAtTheTime) {
  const std::string out = dir_.file("frame.svg");
  auto r = runCommand(kExe + " snapshot " + shellQuote(trace_) + " --time 5 -o " + shellQuote(out));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "wrote " + out + ": t = 5.0 s (control)\n");
  EXPECT_EQ(testing::readText(out), sceneSvg(trace(), 49, true));

  // A continuous-task trace: the message counts the deliveries too, as the frame's time line.
  std::string continuous = testing::fixtureTrace();
  continuous.insert(continuous.find('\n') - 1, ",\"continuous\":true");
  testing::writeText(dir_.file("continuous.trace"), continuous);
  const auto c = runCommand(kExe + " snapshot " + shellQuote(dir_.file("continuous.trace")) + " --time 5 -o " +
                            shellQuote(dir_.file("c.svg")));
  EXPECT_EQ(c.exit_code, 0) << c.output;
  EXPECT_EQ(c.output, "wrote " + dir_.file("c.svg") + ": t = 5.0 s (control), 0 deliveries\n");

  r = runCommand(kExe + " snapshot " + shellQuote(trace_) + " -o " + shellQuote(out));  // default: the end
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(testing::readText(out), sceneSvg(trace(), 99, true));

  r = runCommand(kExe + " snapshot " + shellQuote(trace_) + " --time 10.5 -o " + shellQuote(out));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.output, trace_ + ": --time 10.5 is outside the run, 0 to 10 s\n");
  r = runCommand(kExe + " snapshot " + shellQuote(trace_) + " --time -1 -o " + shellQuote(out));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.output, trace_ + ": --time -1 is outside the run, 0 to 10 s\n");
  EXPECT_NE(runCommand(kExe + " snapshot " + shellQuote(trace_) + " --time soon -o " + shellQuote(out)).exit_code, 0);
}

TEST_F(VizCommands, PlotDrawsEveryRun) {
  const std::string out = dir_.file("fitness.svg");
  auto r = runCommand(kExe + " plot " + shellQuote(kData + "run_a") + " " + shellQuote(kData + "run_b/") + " -o " +
                      shellQuote(out));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "wrote " + out + " (2 runs)\n");
  bt::Diagnostics diagnostics;
  const std::vector<FitnessRun> runs = {*readFitnessRun(kData + "run_a", diagnostics),
                                        *readFitnessRun(kData + "run_b", diagnostics)};
  EXPECT_EQ(testing::readText(out), fitnessPlotSvg(runs, {}));

  r = runCommand(kExe + " plot " + shellQuote(kData + "run_a") + " --ymin 0 --ymax 1 --title T -o " + shellQuote(out));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  PlotOptions fixed;
  fixed.y_min = 0;
  fixed.y_max = 1;
  fixed.title = "T";
  EXPECT_EQ(testing::readText(out), fitnessPlotSvg({runs[0]}, fixed));
}

TEST_F(VizCommands, PlotNamesTheObjectiveOfTheRuns) {
  const std::string csv = testing::readText(kData + "run_a/generations.csv");
  for (const char* dir : {"task1", "task2", "thesis"}) testing::writeText(dir_.file(std::string(dir) + "/generations.csv"), csv);
  for (const char* dir : {"task1", "task2"})
    testing::writeText(dir_.file(std::string(dir) + "/config.xml"), "<evolution>\n  <objective name=\"task\"/>\n</evolution>\n");
  testing::writeText(dir_.file("thesis/config.xml"), "<evolution>\n  <objective name=\"thesis\"/>\n</evolution>\n");
  bt::Diagnostics diagnostics;
  const FitnessRun run = *readFitnessRun(dir_.file("task1"), diagnostics);
  FitnessRun run2 = run, run3 = run;
  run2.name = "task2";
  run3.name = "thesis";
  const std::string out = dir_.file("fitness.svg");
  auto r = runCommand(kExe + " plot " + shellQuote(dir_.file("task1")) + " " + shellQuote(dir_.file("task2")) + " -o " +
                      shellQuote(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  PlotOptions task;
  task.title = "Task objective per generation";
  task.y_label = "task objective";
  EXPECT_EQ(testing::readText(out), fitnessPlotSvg({run, run2}, task));
  r = runCommand(kExe + " plot " + shellQuote(dir_.file("task1")) + " " + shellQuote(dir_.file("thesis")) + " -o " +
                 shellQuote(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  PlotOptions mixed;
  mixed.title = "Fitness per generation";
  mixed.y_label = "normalised fitness or task objective";
  EXPECT_EQ(testing::readText(out), fitnessPlotSvg({run, run3}, mixed));
  // A table named on its own, with no config.xml beside it, is the thesis objective's.
  testing::writeText(dir_.file("lone.csv"), csv);
  r = runCommand(kExe + " plot " + shellQuote(dir_.file("lone.csv")) + " --title T -o " + shellQuote(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(testing::readText(out).find(">normalised fitness</text>"), std::string::npos);
  testing::writeText(dir_.file("task2/config.xml"), "<evolution>\n  <objective name=\"task\">\n</evolution>\n");
  r = runCommand(kExe + " plot " + shellQuote(dir_.file("task2")) + " -o " + shellQuote(dir_.file("f2.svg")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.output, dir_.file("task2") + "/config.xml:2: malformed XML: a closing tag does not match its opening tag\n");
  EXPECT_FALSE(std::filesystem::exists(dir_.file("f2.svg")));
}

TEST_F(VizCommands, PlotReportsMissingAndBadRuns) {
  const std::string out = dir_.file("fitness.svg");
  testing::writeText(dir_.file("bad/generations.csv"), "generation,best_normalised,mean_normalised\n0,0.5\n");
  const auto r = runCommand(kExe + " plot " + shellQuote(kData + "run_a") + " " + shellQuote(dir_.file("none")) + " " +
                            shellQuote(dir_.file("bad")) + " -o " + shellQuote(out));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.output, dir_.file("none") + "/generations.csv: cannot read the run's fitness table: No such file or directory\n" +
                          dir_.file("bad") + "/generations.csv:2: expected 3 fields as in the header, got 2\n");
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto swapped = runCommand(kExe + " plot " + shellQuote(kData + "run_a") + " --ymin 1 --ymax 0 -o " + shellQuote(out));
  EXPECT_EQ(swapped.exit_code, 1);
  EXPECT_EQ(swapped.output, "--ymin must be below --ymax\n");
  // A range past ±1e9 would make the axis arithmetic overflow (inf and NaN in the SVG).
  const auto huge = runCommand(kExe + " plot " + shellQuote(kData + "run_a") + " --ymax 1e300 -o " + shellQuote(out));
  EXPECT_EQ(huge.exit_code, 1);
  EXPECT_EQ(huge.output.substr(0, huge.output.find('\n')), "--ymax: must be within -1e9..1e9, got \"1e300\"");
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_NE(runCommand(kExe + " plot -o " + shellQuote(out)).exit_code, 0) << "a run directory is required";
}

TEST_F(VizCommands, PngBesideTheSvg) {
  if (!haveRsvgConvert()) GTEST_SKIP() << "rsvg-convert is not installed (apt-get install -y librsvg2-bin): --png NOT checked";
  const std::string plot = dir_.file("fitness.svg");
  auto r = runCommand(kExe + " plot " + shellQuote(kData + "run_a") + " -o " + shellQuote(plot) + " --png");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "wrote " + plot + " (1 run)\nwrote " + dir_.file("fitness.png") + "\n");
  const std::string frame = dir_.file("frame.svg");
  r = runCommand(kExe + " snapshot " + shellQuote(trace_) + " --time 5 -o " + shellQuote(frame) + " --png");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* png : {"fitness.png", "frame.png"}) {
    const std::string bytes = testing::readText(dir_.file(png));
    ASSERT_GT(bytes.size(), 24u) << png;
    EXPECT_EQ(bytes.substr(0, 8), "\x89PNG\r\n\x1a\n") << png;
    // The IHDR chunk holds the width: the SVG's 860 px (plot) or 800 px (frame).
    const auto width = (static_cast<unsigned char>(bytes[16]) << 24) | (static_cast<unsigned char>(bytes[17]) << 16) |
                       (static_cast<unsigned char>(bytes[18]) << 8) | static_cast<unsigned char>(bytes[19]);
    EXPECT_EQ(width, std::string(png) == "fitness.png" ? 860 : 800) << png;
  }
}

}  // namespace
}  // namespace swarmbt::viz
