// The continuous task (Scenario::loads_return, docs/simulator.md "The continuous task"): a
// delivered load is back at once at its start pose, resting, and can be delivered again; the
// fitness keeps to each load's first life; the run goes on to the end; the deliveries show in
// the output only when the scenario is continuous.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "bt/file_io.h"
#include "bt/json.h"
#include "sim/evaluation.h"
#include "sim/scenario.h"
#include "sim/trace.h"
#include "sim/world.h"
#include "tests/sim/controllers.h"
#include "tests/sim/sim_test_util.h"

namespace swarmbt::sim {
namespace {

using testing::arenaWith;
using testing::scriptedStep;

const std::string kSource = SWARMBT_SOURCE_DIR;

Scenario continuous(Scenario s) {
  s.loads_return = true;
  return s;
}

TEST(ContinuousTask, ADeliveredLoadIsBackAtItsStartPoseResting) {
  // Robot 2's camera sees the load's body at its start (guiding markers) and again after the
  // respawn: a robot under the start pose is no obstacle (loads collide with walls only).
  World world(continuous(arenaWith({{2, 0.0, 0.0, 0.0}})),
              {{0.0, 0.325, 0.0}, {0.0, -0.325, 0.0}, {0.2, 0.0, 0.0}});
  world.beginScoring();
  scriptedStep(world, {{127.0, {}}, {127.0, {}}});
  ASSERT_EQ(world.load(0).status, LoadStatus::Carried);
  int steps = 0;
  while (world.robot(0).position_m.x < 1.6 && steps < 200) {
    scriptedStep(world, {{0.0, {1.0, 0.0}}, {0.0, {1.0, 0.0}}});
    ++steps;
  }
  ASSERT_LT(steps, 200);
  world.sense();
  EXPECT_FALSE(world.percept(2).load_seen);  // the load is away
  const double controllerTime = world.scoredTime_s();
  testing::setVotes(world, {{-128.0, {}}, {0.0, {1.0, 0.0}}});
  world.communicate();
  world.act();
  world.physics();

  const LoadState& l = world.load(0);
  EXPECT_EQ(l.status, LoadStatus::Resting);
  EXPECT_EQ(l.deliveries, 1);
  EXPECT_EQ(l.position_m, (bt::Vec2{0.0, 0.0}));
  EXPECT_EQ(l.angle_rad, 0.0);
  EXPECT_TRUE(l.porters.empty());
  EXPECT_NEAR(l.delivered_at_s, controllerTime + 0.1, 1e-9);
  EXPECT_GT(l.position_delivered_m.x, 1.5);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_FALSE(world.robot(i).platform_up);
    EXPECT_EQ(world.robot(i).carrying, -1);
  }
  EXPECT_FALSE(world.allDelivered());
  // It rests there (a static body) and is seen there; the porters at the nest lose their group.
  for (int k = 0; k < 10; ++k) scriptedStep(world, {});
  EXPECT_EQ(world.load(0).position_m, (bt::Vec2{0.0, 0.0}));
  EXPECT_EQ(world.load(0).status, LoadStatus::Resting);
  EXPECT_TRUE(world.percept(2).load_seen);
  EXPECT_EQ(world.percept(2).seen_load, 0);
  EXPECT_EQ(world.robot(0).group, 0);
  EXPECT_EQ(world.robot(1).group, 0);

  const Evaluation e = fitnessOf(world, 1);
  EXPECT_TRUE(e.continuous);
  EXPECT_EQ(e.delivered, 1);
  EXPECT_EQ(e.deliveries, 1);
  EXPECT_EQ(e.loads[0].deliveries, 1);
  EXPECT_EQ(e.loads[0].x_final_m, l.position_delivered_m.x);  // X at the delivery, not at the start
}

// A load in the nest zone: its porters are at the nest while under its lifting points, so a
// lift and a lower deliver it, and after the respawn they are under its points again.
Scenario nestLoad(bool loads_return) {
  Scenario s = arenaWith({{2, 1.7, 0.0, 0.0}, {2, -1.5, 0.0, 0.0}});
  s.loads_return = loads_return;
  return s;
}
const std::vector<RobotPlacement> kNestPorters = {{1.7, 0.325, 0.0}, {1.7, -0.325, 0.0}, {-1.5, 0.325, 0.0}};

TEST(ContinuousTask, ARespawnedLoadIsLiftedAndDeliveredAgain) {
  World world(nestLoad(true), kNestPorters);
  world.beginScoring();
  scriptedStep(world, {{1.0, {}}, {1.0, {}}});
  ASSERT_EQ(world.load(0).status, LoadStatus::Carried);
  scriptedStep(world, {{-1.0, {}}, {-1.0, {}}});
  EXPECT_EQ(world.load(0).status, LoadStatus::Resting);
  EXPECT_EQ(world.load(0).deliveries, 1);
  EXPECT_NEAR(world.load(0).delivered_at_s, 0.2, 1e-12);

  scriptedStep(world, {{1.0, {}}, {1.0, {}}});
  EXPECT_EQ(world.load(0).status, LoadStatus::Carried);
  EXPECT_EQ(world.robot(0).carrying, 0);
  scriptedStep(world, {{-1.0, {}}, {-1.0, {}}});
  EXPECT_EQ(world.load(0).status, LoadStatus::Resting);
  EXPECT_EQ(world.load(0).deliveries, 2);
  EXPECT_EQ(world.load(0).position_m, (bt::Vec2{1.7, 0.0}));
  EXPECT_NEAR(world.load(0).delivered_at_s, 0.2, 1e-12);  // the first delivery's
  EXPECT_FALSE(world.allDelivered());

  const Evaluation e = fitnessOf(world, 1);
  EXPECT_EQ(e.delivered, 1);
  EXPECT_EQ(e.deliveries, 2);
  EXPECT_EQ(e.loads[0].deliveries, 2);
  EXPECT_EQ(e.loads[1].deliveries, 0);
  EXPECT_TRUE(e.loads[0].delivered);
  EXPECT_FALSE(e.loads[1].delivered);
}

TEST(ContinuousTask, WithoutTheOptionADeliveredLoadIsGoneAndCountedOnce) {
  World world(nestLoad(false), kNestPorters);
  world.beginScoring();
  scriptedStep(world, {{1.0, {}}, {1.0, {}}});
  scriptedStep(world, {{-1.0, {}}, {-1.0, {}}});
  EXPECT_EQ(world.load(0).status, LoadStatus::Delivered);
  EXPECT_EQ(world.load(0).deliveries, 1);
  scriptedStep(world, {{1.0, {}}, {1.0, {}}});
  EXPECT_EQ(world.load(0).status, LoadStatus::Delivered);
  const Evaluation e = fitnessOf(world, 1);
  EXPECT_FALSE(e.continuous);
  EXPECT_EQ(e.deliveries, 1);
  EXPECT_EQ(e.loads[0].deliveries, 1);
}

void expectSameFirstLife(const Evaluation& a, const Evaluation& b) {
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_EQ(a.normalised, b.normalised);
  EXPECT_EQ(a.lifted, b.lifted);
  EXPECT_EQ(a.delivered, b.delivered);
  EXPECT_EQ(a.task, b.task);
  ASSERT_EQ(a.loads.size(), b.loads.size());
  for (std::size_t k = 0; k < a.loads.size(); ++k) {
    const LoadResult &x = a.loads[k], &y = b.loads[k];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.f1, y.f1) << "load " << k;
    EXPECT_EQ(x.f2, y.f2) << "load " << k;
    EXPECT_EQ(x.f3, y.f3) << "load " << k;
    EXPECT_EQ(x.lifted, y.lifted) << "load " << k;
    EXPECT_EQ(x.delivered, y.delivered) << "load " << k;
    EXPECT_EQ(x.delivered_at_s, y.delivered_at_s) << "load " << k;
    EXPECT_EQ(x.t_life_s, y.t_life_s) << "load " << k;
    EXPECT_EQ(x.t_cover_s, y.t_cover_s) << "load " << k;
    EXPECT_EQ(x.x_initial_m, y.x_initial_m) << "load " << k;
    EXPECT_EQ(x.x_final_m, y.x_final_m) << "load " << k;
    EXPECT_EQ(x.nest_gap_initial_m, y.nest_gap_initial_m) << "load " << k;
    EXPECT_EQ(x.nest_gap_final_m, y.nest_gap_final_m) << "load " << k;
    EXPECT_EQ(x.progress, y.progress) << "load " << k;
    EXPECT_EQ(x.task, y.task) << "load " << k;
  }
}

TEST(ContinuousTask, TheFitnessIsOfTheFirstLife) {
  // The same script with and without the option: delivered in step 2; then the porters sit
  // under the respawned load's points (coverage would grow), lift it, carry it west out of
  // the nest zone and put it down there (X would change). Load 2 is covered by robot 2 in both.
  World once(nestLoad(false), kNestPorters), again(nestLoad(true), kNestPorters);
  const std::vector<std::vector<testing::Vote>> script = [] {
    std::vector<std::vector<testing::Vote>> s = {{{1.0, {}}, {1.0, {}}}, {{-1.0, {}}, {-1.0, {}}}};
    for (int k = 0; k < 30; ++k) s.push_back({});
    s.push_back({{1.0, {}}, {1.0, {}}});
    for (int k = 0; k < 12; ++k) s.push_back({{0.0, {-1.0, 0.0}}, {0.0, {-1.0, 0.0}}});
    s.push_back({{-1.0, {}}, {-1.0, {}}});
    for (int k = 0; k < 5; ++k) s.push_back({});
    return s;
  }();
  for (World* w : {&once, &again}) {
    w->beginScoring();
    for (const auto& votes : script) scriptedStep(*w, votes);
  }
  ASSERT_EQ(once.load(0).status, LoadStatus::Delivered);
  ASSERT_EQ(again.load(0).status, LoadStatus::Resting);
  EXPECT_EQ(again.load(0).deliveries, 1);  // put down outside the nest zone the second time
  EXPECT_LT(again.load(0).position_m.x, 1.6);
  EXPECT_EQ(again.load(0).cover_s, once.load(0).cover_s);
  EXPECT_GT(once.load(1).cover_s[1], 4.0);
  const Evaluation a = fitnessOf(once, 5), b = fitnessOf(again, 5);
  expectSameFirstLife(a, b);
  EXPECT_EQ(a.deliveries, 1);
  EXPECT_EQ(b.deliveries, 1);
}

// Steps of a run, counted.
class StepCount final : public TraceSink {
 public:
  void begin(const World&, std::uint64_t) override {}
  void step(const World&) override { ++steps; }
  void end(const Evaluation&) override {}
  int steps = 0;
};

Scenario oneLoad(bool loads_return) {
  bt::Diagnostics d;
  auto s = readScenarioFile(kSource + "/examples/scenarios/one_load.xml", d);
  EXPECT_TRUE(s) << bt::formatAll(d);
  s->loads_return = loads_return;
  return *s;
}

TEST(ContinuousTask, TheRunGoesOnToTheEndAndTheFirstLifeIsTheThesisRun) {
  // The reference controller on one_load.xml with 300 s, seed 2: the thesis' task ends at the
  // delivery; the continuous one runs the whole controller time and delivers again, and its
  // fitness is exactly that of the thesis' run (one load: the world is the same up to its
  // delivery).
  const auto explore = testing::TreeFactory::fromText(testing::kExplorationXml);
  const auto transport = testing::TreeFactory::fromFile("examples/controllers/transport.xml");
  ASSERT_TRUE(transport.ok()) << transport.problems();
  Scenario thesisTask = oneLoad(false), continuousTask = oneLoad(true);
  thesisTask.t_sim_s = continuousTask.t_sim_s = 300.0;
  StepCount once, again;
  const Evaluation a = evaluate(thesisTask, explore.factory(), transport.factory(), 2, &once);
  const Evaluation b = evaluate(continuousTask, explore.factory(), transport.factory(), 2, &again);
  const int all = continuousTask.exploreSteps() + continuousTask.controlSteps();
  ASSERT_EQ(a.delivered, 1);
  EXPECT_LT(once.steps, all);
  EXPECT_EQ(again.steps, all);
  EXPECT_EQ(a.deliveries, 1);
  EXPECT_EQ(b.deliveries, 6);
  EXPECT_EQ(b.loads[0].deliveries, b.deliveries);
  expectSameFirstLife(a, b);
}

TEST(ContinuousTask, JsonHasDeliveriesOnlyWhenContinuous) {
  World world(nestLoad(true), kNestPorters);
  world.beginScoring();
  scriptedStep(world, {{1.0, {}}, {1.0, {}}});
  scriptedStep(world, {{-1.0, {}}, {-1.0, {}}});
  Evaluation e = fitnessOf(world, 1);
  const std::string on = bt::jsonText(toJsonValue(e, -1, true));
  EXPECT_NE(on.find("\"delivered\":1,\"deliveries\":1,\"task\":"), std::string::npos) << on;
  EXPECT_NE(on.find("\"lifted\":true,\"delivered\":true,\"deliveries\":1,\"delivered_at\":0.2,"), std::string::npos)
      << on;
  EXPECT_NE(on.find("\"lifted\":false,\"delivered\":false,\"deliveries\":0,\"delivered_at\":null,"), std::string::npos)
      << on;
  const std::vector<Evaluation> runs = {e, e};
  const std::string mean_on = bt::jsonText(toJsonValue(mean(runs)));
  EXPECT_NE(mean_on.find(",\"delivered\":1,\"deliveries\":1,\"task\":"), std::string::npos) << mean_on;

  e.continuous = false;
  const std::string off = bt::jsonText(toJsonValue(e, -1, true));
  EXPECT_EQ(off.find("deliveries"), std::string::npos) << off;
  const std::vector<Evaluation> offRuns = {e};
  EXPECT_EQ(bt::jsonText(toJsonValue(mean(offRuns))).find("deliveries"), std::string::npos);
}

TEST(ContinuousTask, TheTraceShowsTheRespawnAndCountsDeliveries) {
  const auto loadsOf = [](const std::string& line) { return line.substr(line.find("\"loads\":")); };
  for (const bool loads_return : {false, true}) {
    World world(nestLoad(loads_return), kNestPorters);
    JsonLinesTrace trace;
    trace.begin(world, 1);
    world.beginScoring();
    for (const double pvote : {1.0, -1.0}) {
      scriptedStep(world, {{pvote, {}}, {pvote, {}}});
      trace.step(world);
    }
    trace.end(fitnessOf(world, 1));
    std::istringstream in(trace.text());
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    ASSERT_EQ(lines.size(), 4u);
    if (!loads_return) {
      EXPECT_EQ(lines[0].find("continuous"), std::string::npos);
      EXPECT_EQ(loadsOf(lines[1]), "\"loads\":[[1.7,0,0,1],[-1.5,0,0,0]]}");
      EXPECT_EQ(loadsOf(lines[2]), "\"loads\":[[1.7,0,0,2],[-1.5,0,0,0]]}");
      EXPECT_EQ(lines[3].find("deliveries"), std::string::npos);
    } else {
      EXPECT_NE(lines[0].find(",\"t_sim\":120,\"continuous\":true}"), std::string::npos) << lines[0];
      EXPECT_EQ(loadsOf(lines[1]), "\"loads\":[[1.7,0,0,1,0],[-1.5,0,0,0,0]]}");  // carried, not yet delivered
      EXPECT_EQ(loadsOf(lines[2]), "\"loads\":[[1.7,0,0,0,1],[-1.5,0,0,0,0]]}");  // at its start, delivered once
      EXPECT_NE(lines[3].find("\"delivered\":1,\"deliveries\":1,"), std::string::npos) << lines[3];
    }
  }
}

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "/swarmbt_continuous_" + std::to_string(::getpid()) + "_" + name;
}

std::string simulate(const std::string& args) {
  const std::string out = temp("stdout");
  const std::string command = std::string(SWARMBT_EXE) + " simulate " + kSource +
                              "/examples/controllers/transport.xml " + args + " >" + out + " 2>/dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return bt::readTextFile(out).value_or("");
}

TEST(ContinuousTask, SimulateShowsDeliveriesOnlyWhenContinuous) {
  const std::string file = temp("one_load_continuous.xml");
  ASSERT_TRUE(bt::writeFileAtomic(file, writeScenarioText(oneLoad(true))));
  const auto explore = testing::TreeFactory::fromText(testing::kExplorationXml);
  const auto transport = testing::TreeFactory::fromFile("examples/controllers/transport.xml");
  const Evaluation e = evaluate(oneLoad(true), explore.factory(), transport.factory(), 2);
  const std::string n = std::to_string(e.deliveries);

  const std::string text = simulate("--scenario " + file + " --seed 2");
  EXPECT_NE(text.find("  delivered 1/1  deliveries " + n + "  task "), std::string::npos) << text;
  EXPECT_NE(text.find(", deliveries " + n + "\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  delivered 1.00  deliveries " + n + ".00  task "), std::string::npos) << text;
  const std::string json = simulate("--scenario " + file + " --seed 2 --json");
  EXPECT_NE(json.find("\"delivered\":1,\"deliveries\":" + n + ",\"task\":"), std::string::npos) << json;
  EXPECT_NE(json.find("\"delivered\":true,\"deliveries\":" + n + ",\"delivered_at\":"), std::string::npos) << json;
  EXPECT_NE(json.find("\"mean\":{\"fitness\":"), std::string::npos) << json;
  EXPECT_NE(json.find(",\"deliveries\":" + n + ",\"task\":", json.find("\"mean\":")), std::string::npos) << json;

  const std::string plain = kSource + "/examples/scenarios/one_load.xml";
  EXPECT_EQ(simulate("--scenario " + plain + " --seed 2").find("deliveries"), std::string::npos);
  EXPECT_EQ(simulate("--scenario " + plain + " --seed 2 --json").find("deliveries"), std::string::npos);
}

TEST(ContinuousTask, ScenarioFilesKeepTheOption) {
  Scenario s = thesisScenario();
  s.loads_return = true;
  const std::string text = writeScenarioText(s);
  EXPECT_NE(text.find("  <Task continuous=\"true\"/>\n"), std::string::npos) << text;
  bt::Diagnostics d;
  const auto back = readScenarioText(text, "round.xml", d);
  ASSERT_TRUE(back) << bt::formatAll(d);
  EXPECT_TRUE(back->loads_return);
  EXPECT_EQ(writeScenarioText(*back), text);
  // Off: no <Task> line; continuous="false" reads as off.
  EXPECT_EQ(writeScenarioText(thesisScenario()).find("<Task"), std::string::npos);
  const std::string off = "<Scenario><Task continuous=\"false\"/><Load porters=\"2\" x=\"-1\" y=\"0\"/></Scenario>";
  const auto offBack = readScenarioText(off, "off.xml", d);
  ASSERT_TRUE(offBack) << bt::formatAll(d);
  EXPECT_FALSE(offBack->loads_return);

  // The shipped example: the thesis scenario, continuous, ten minutes.
  const auto example = readScenarioFile(kSource + "/examples/scenarios/continuous.xml", d);
  ASSERT_TRUE(example) << bt::formatAll(d);
  EXPECT_TRUE(example->loads_return);
  EXPECT_EQ(example->t_sim_s, 600.0);
  Scenario expected = thesisScenario();
  expected.name = "continuous";
  expected.t_sim_s = 600.0;
  expected.loads_return = true;
  EXPECT_EQ(writeScenarioText(*example), writeScenarioText(expected));
}

}  // namespace
}  // namespace swarmbt::sim
