// The robot model's optional settings (`<Model>`, sim/model_settings.h): reading and writing
// them, the draws per run, and each setting on a hand-built situation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "sim/evaluation.h"
#include "sim/model_settings.h"
#include "sim/scenario.h"
#include "sim/trace.h"
#include "sim/world.h"
#include "tests/sim/controllers.h"
#include "tests/sim/sim_test_util.h"

namespace swarmbt::sim {
namespace {

using testing::arenaWith;
using testing::scriptedStep;
using testing::Vote;

std::optional<Scenario> read(const std::string& model, bt::Diagnostics& d) {
  return readScenarioText("<Scenario>\n" + model + "\n<Load porters=\"2\" x=\"0\" y=\"0\"/></Scenario>", "m.xml", d);
}

Scenario withModel(Scenario s, const std::string& attributes) {
  bt::Diagnostics d;
  const auto m = read("<Model " + attributes + "/>", d);
  EXPECT_TRUE(m) << bt::formatAll(d);
  if (m) s.model = m->model;
  return s;
}

// A 2-porter load at the origin (lifting points (0, ±0.325)) and its two porters on them.
Scenario twoPorterLoad() { return arenaWith({{2, 0.0, 0.0, 0.0}}); }
const std::vector<RobotPlacement> kPorters = {{0.0, 0.325, 0.0}, {0.0, -0.325, 0.0}};

TEST(ModelSettings, TheElementReadsAndWritesBack) {
  bt::Diagnostics d;
  const auto s = read("<Model platform_wait=\"1\" group=\"exact\" home_offset=\"0.95\" lift_radius=\"0.05\"/>", d);
  ASSERT_TRUE(s) << bt::formatAll(d);
  EXPECT_FALSE(s->model.varies());
  const ModelSettings m = s->model.settingsOfRun(7);
  EXPECT_EQ(m.platform_wait_s, 1.0);
  EXPECT_EQ(m.platformWaitSteps(), 10);
  EXPECT_TRUE(m.exact_group);
  EXPECT_EQ(m.home_offset_m, 0.95);
  EXPECT_EQ(m.lift_radius_m, 0.05);
  EXPECT_NE(writeScenarioText(*s).find(
                "  <Model platform_wait=\"1\" group=\"exact\" home_offset=\"0.95\" lift_radius=\"0.05\"/>\n"),
            std::string::npos);

  const auto varied = read("<Model platform_wait=\"0.5..1.5\" group=\"atleast|exact\" draw=\"1\"/>", d);
  ASSERT_TRUE(varied) << bt::formatAll(d);
  EXPECT_TRUE(varied->model.varies());
  const std::string text = writeScenarioText(*varied);
  EXPECT_NE(text.find("  <Model platform_wait=\"0.5..1.5\" group=\"atleast|exact\" draw=\"1\"/>\n"), std::string::npos);
  const auto back = readScenarioText(text, "back.xml", d);
  ASSERT_TRUE(back) << bt::formatAll(d);
  EXPECT_EQ(writeScenarioText(*back), text);
  // Without the element nothing is written and every setting is SPEC's.
  EXPECT_EQ(writeScenarioText(thesisScenario()).find("Model"), std::string::npos);
  EXPECT_EQ(thesisScenario().model.settingsOfRun(3), ModelSettings{});
}

TEST(ModelSettings, BadValuesAreErrorsNamingTheLine) {
  bt::Diagnostics d;
  EXPECT_FALSE(read("<Model platform_wait=\"soon\" group=\"most\" home_offset=\"3\" lift_radius=\"0.05..0.01\" "
                    "draw=\"1.5\" wheels=\"2\"/>",
                    d));
  EXPECT_EQ(bt::formatAll(d),
            "m.xml:2: /Scenario/Model: platform_wait must be a number of 0..5, a range a..b or a list a|b, got \"soon\"\n"
            "m.xml:2: /Scenario/Model: group must be \"atleast\" or \"exact\" (or a list of them like \"atleast|exact\"), "
            "got \"most\"\n"
            "m.xml:2: /Scenario/Model: home_offset must be within 0..2, got \"3\"\n"
            "m.xml:2: /Scenario/Model: lift_radius's range must go from the smaller value to the larger, got "
            "\"0.05..0.01\"\n"
            "m.xml:2: /Scenario/Model: draw must be a whole number of settings in 0..8, got \"1.5\"\n"
            "m.xml:2: /Scenario/Model: unknown attribute wheels (expected platform_wait, group, home_offset, "
            "lift_radius, camera_length, camera_width, load_turn, heading, draw)\n");
  d.clear();
  EXPECT_FALSE(read("<Model/>", d));
  EXPECT_EQ(bt::formatAll(d),
            "m.xml:2: /Scenario/Model: <Model> sets nothing (expected platform_wait, group, home_offset, lift_radius, "
            "camera_length, camera_width, load_turn or heading)\n");
  d.clear();
  EXPECT_FALSE(read("<Model platform_wait=\"1..2..3\"/>", d));
  EXPECT_EQ(bt::formatAll(d),
            "m.xml:2: /Scenario/Model: platform_wait must be a value, a range a..b or a list a|b, got \"1..2..3\"\n");
}

TEST(ModelSettings, EachRunDrawsItsOwnSettingsFromItsSeed) {
  bt::Diagnostics d;
  const auto s = read("<Model platform_wait=\"0.5..1.5\" group=\"atleast|exact\" home_offset=\"0.6..1\"/>", d);
  ASSERT_TRUE(s) << bt::formatAll(d);
  std::set<bool> groups;
  std::set<double> waits;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const ModelSettings m = s->model.settingsOfRun(seed);
    EXPECT_EQ(m, s->model.settingsOfRun(seed));  // the same seed, the same model
    EXPECT_GE(m.platform_wait_s, 0.5);
    EXPECT_LT(m.platform_wait_s, 1.5);
    EXPECT_GE(m.home_offset_m, 0.6);
    EXPECT_LT(m.home_offset_m, 1.0);
    EXPECT_EQ(m.lift_radius_m, 0.0);  // not given: SPEC's
    groups.insert(m.exact_group);
    waits.insert(m.platform_wait_s);
  }
  EXPECT_EQ(groups.size(), 2u);
  EXPECT_EQ(waits.size(), 50u);
  // draw="1": each run changes exactly one of the varying settings from SPEC's.
  const auto one = read("<Model platform_wait=\"0.5..1.5\" home_offset=\"0.6..1\" lift_radius=\"0.05\" draw=\"1\"/>", d);
  ASSERT_TRUE(one) << bt::formatAll(d);
  int waited = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const ModelSettings m = one->model.settingsOfRun(seed);
    EXPECT_EQ(m.lift_radius_m, 0.05);  // fixed: in every run
    EXPECT_EQ((m.platform_wait_s > 0) + (m.home_offset_m > 0), 1) << "seed " << seed;
    waited += m.platform_wait_s > 0;
  }
  EXPECT_GT(waited, 10);
  EXPECT_LT(waited, 30);
}

// Two porters vote to lift in every step; the load goes up in step `expected` (1-based).
int liftStep(const Scenario& s, const std::vector<int>& silentSteps = {}) {
  World world(s, kPorters);
  for (int step = 1; step <= 40; ++step) {
    const bool silent = std::find(silentSteps.begin(), silentSteps.end(), step) != silentSteps.end();
    scriptedStep(world, {{silent ? 0.0 : 1.0, {}}, {silent ? 0.0 : 1.0, {}}});
    if (world.load(0).status == LoadStatus::Carried) return step;
  }
  return -1;
}

TEST(ModelSettings, APlatformWaitsForAVoteHeldThatLong) {
  EXPECT_EQ(liftStep(twoPorterLoad()), 1);  // SPEC: at once
  const Scenario waiting = withModel(twoPorterLoad(), "platform_wait=\"1\"");
  EXPECT_EQ(liftStep(waiting), 10);
  EXPECT_EQ(liftStep(waiting, {6}), 16);  // a step without a vote starts the count again
  EXPECT_EQ(liftStep(withModel(twoPorterLoad(), "platform_wait=\"0.25\"")), 3);  // 0.25 s: 3 steps (rounded)

  // Lowering waits too: votes to lower in single steps never put the load down.
  World world(waiting, kPorters);
  for (int step = 0; step < 10; ++step) scriptedStep(world, {{1.0, {}}, {1.0, {}}});
  ASSERT_EQ(world.load(0).status, LoadStatus::Carried);
  for (int step = 0; step < 30; ++step) scriptedStep(world, {{step % 2 == 0 ? -1.0 : 0.0, {}}, {}});  // ends with 0
  EXPECT_EQ(world.load(0).status, LoadStatus::Carried);
  for (int step = 1; step <= 10; ++step) {
    scriptedStep(world, {{-1.0, {}}, {}});  // one porter's vote is the group's p_goal
    EXPECT_EQ(world.load(0).status, step < 10 ? LoadStatus::Carried : LoadStatus::Resting) << "step " << step;
  }
}

TEST(ModelSettings, TheExactGroupRuleRefusesASurplusPorter) {
  // A third robot on the first lifting point: three robots report the 2-porter load.
  const std::vector<RobotPlacement> three = {{0.0, 0.325, 0.0}, {0.0, -0.325, 0.0}, {0.01, 0.325, 0.0}};
  {
    World world(twoPorterLoad(), three);
    world.sense();
    world.communicate();
    EXPECT_EQ(world.robot(0).group, 1);  // SPEC: at least m
    EXPECT_EQ(world.robot(2).group, 1);
  }
  const Scenario exact = withModel(twoPorterLoad(), "group=\"exact\"");
  World world(exact, three);
  world.sense();
  world.communicate();
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(world.robot(i).group, 0) << "robot " << i;
  // Exactly two form the group.
  World pair(exact, kPorters);
  pair.sense();
  pair.communicate();
  EXPECT_EQ(pair.robot(0).group, 1);
  EXPECT_EQ(pair.robot(1).group, 1);
}

TEST(ModelSettings, TheHomeOffsetIsTakenFromTheCentreDistance) {
  // A robot 0.8 m west of the nest marker at (2.5, 0), heading east (θ = 0).
  const std::vector<RobotPlacement> one = {{1.7, 0.0, 0.0}};
  World spec(twoPorterLoad(), one);
  spec.sense();
  EXPECT_NEAR(spec.percept(0).vhome.x, 0.8 - 1.0 + 0.35, 1e-6);  // Box2D keeps positions in floats  // SPEC: d − r_nest + 2R + 0.1
  World thesis(withModel(twoPorterLoad(), "home_offset=\"0.95\""), one);
  thesis.sense();
  EXPECT_EQ(thesis.percept(0).vhome.x, 0.0);  // max(0.8 − 0.95, 0)
  World far(withModel(twoPorterLoad(), "home_offset=\"0.5\""), one);
  far.sense();
  EXPECT_NEAR(far.percept(0).vhome.x, 0.3, 1e-6);  // Box2D keeps positions in floats
  EXPECT_NEAR(far.percept(0).vhome.y, 0.0, 1e-6);  // Box2D keeps positions in floats
}

TEST(ModelSettings, TheLiftRadiusDecidesWhoIsAtALiftingPoint) {
  // 0.035 m east of the lifting point (0, 0.325): inside SPEC's camera square.
  const std::vector<RobotPlacement> near = {{0.035, 0.325, 0.0}};
  auto loadSeen = [&](const Scenario& s) {
    World world(s, near);
    world.sense();
    return world.robot(0).load_seen;
  };
  EXPECT_EQ(loadSeen(twoPorterLoad()), 1);
  EXPECT_EQ(loadSeen(withModel(twoPorterLoad(), "lift_radius=\"0.05\"")), 1);
  EXPECT_EQ(loadSeen(withModel(twoPorterLoad(), "lift_radius=\"0.03\"")), 0);
  World world(withModel(twoPorterLoad(), "lift_radius=\"0.03\""), near);
  world.sense();
  EXPECT_TRUE(world.percept(0).load_seen);  // still sees the load, and where its point is
  EXPECT_NEAR(world.percept(0).lift_range_m, 0.035, 1e-6);  // Box2D keeps positions in floats
}

TEST(ModelSettings, ALargerPlatformCameraSeesTheLoadSooner) {
  // The 2-porter load's body is 0.370 m x 0.9 m (x from −0.185 to 0.185); a robot 0.06 m east
  // of its edge, heading east (θ = 0, the body's x axis east).
  const std::vector<RobotPlacement> beside = {{0.185 + 0.06, 0.0, 0.0}};
  auto seen = [&](const Scenario& s) {
    World world(s, beside);
    world.sense();
    return world.percept(0).load_seen;
  };
  EXPECT_FALSE(seen(twoPorterLoad()));                                           // SPEC: 0.08 m square
  EXPECT_TRUE(seen(withModel(twoPorterLoad(), "camera_length=\"0.14\"")));      // 0.14 m along x
  EXPECT_FALSE(seen(withModel(twoPorterLoad(), "camera_width=\"0.2425\"")));    // wider along y only
  World world(withModel(twoPorterLoad(), "camera_length=\"0.14\" camera_width=\"0.2425\""), beside);
  world.sense();
  EXPECT_TRUE(world.percept(0).load_seen);
  EXPECT_EQ(world.robot(0).load_seen, 0);  // no marker in view: guided to the nearest point
  EXPECT_NEAR(world.percept(0).lift_range_m, std::hypot(0.245, 0.325), 1e-6);
}

TEST(ModelSettings, TheLoadTurnTurnsEveryLoadAtTheStart) {
  const Scenario turned = withModel(twoPorterLoad(), "load_turn=\"1.5707963267948966\"");
  World world(turned, {{0.325, 0.0, 0.0}});  // where a lifting point is once the load is turned
  world.sense();
  EXPECT_EQ(world.load(0).angle_rad, 1.5707963267948966);
  EXPECT_EQ(world.robot(0).load_seen, 1);
  World plain(twoPorterLoad(), {{0.325, 0.0, 0.0}});
  plain.sense();
  EXPECT_EQ(plain.load(0).angle_rad, 0.0);
  EXPECT_FALSE(plain.percept(0).load_seen);  // 0.14 m beyond the body's edge
}

TEST(ModelSettings, TheCommandHeadingFollowsTheLastCommandAndFallsBackToTheBody) {
  // One robot far from the load, its body turned by 0.5 rad; it is commanded north for a step,
  // then to stop, then north again while its platform vote stops it.
  const std::vector<RobotPlacement> one = {{1.5, 1.0, 0.5}};
  const double north = std::numbers::pi / 2;
  auto headings = [&](const Scenario& s) {
    World world(s, one);
    std::vector<double> seen;
    for (const Vote& v : {Vote{0.0, {0.0, 1.0}}, Vote{0.0, {}}, Vote{1.0, {0.0, 1.0}}}) {
      scriptedStep(world, {v});
      world.sense();
      seen.push_back(world.robot(0).heading_rad);
    }
    return seen;
  };
  // SPEC: the direction of the velocity, kept while the robot slows down or stands.
  const std::vector<double> spec = headings(twoPorterLoad());
  EXPECT_NEAR(spec[0], north, 1e-6);
  EXPECT_NEAR(spec[1], north, 1e-6);
  EXPECT_NEAR(spec[2], north, 1e-6);
  // The command: north, then the body's 0.5 rad for the zero command and for the platform
  // vote (v_goal is zero while p_goal is not).
  const std::vector<double> command = headings(withModel(twoPorterLoad(), "heading=\"command\""));
  EXPECT_NEAR(command[0], north, 1e-12);
  EXPECT_EQ(command[1], 0.5);
  EXPECT_EQ(command[2], 0.5);
  // Before any command the heading is the body's, as in SPEC.
  World fresh(withModel(twoPorterLoad(), "heading=\"command\""), one);
  fresh.sense();
  EXPECT_EQ(fresh.robot(0).heading_rad, 0.5);
}

TEST(ModelSettings, SpecValuesGivenExplicitlyRunExactlyAsWithoutTheElement) {
  const auto explore = testing::TreeFactory::fromText(testing::kExplorationXml);
  const auto transport = testing::TreeFactory::fromFile("examples/controllers/transport.xml");
  ASSERT_TRUE(transport.ok()) << transport.problems();
  const Scenario plain = thesisScenario();
  const Scenario spec = withModel(plain,
                                  "platform_wait=\"0\" group=\"atleast\" home_offset=\"0\" lift_radius=\"0\" "
                                  "camera_length=\"0\" camera_width=\"0\" load_turn=\"0\" heading=\"motion\"");
  const Scenario waiting = withModel(plain, "platform_wait=\"1\"");
  JsonLinesTrace a, b, c;
  evaluate(plain, explore.factory(), transport.factory(), 3, &a);
  evaluate(spec, explore.factory(), transport.factory(), 3, &b);
  evaluate(waiting, explore.factory(), transport.factory(), 3, &c);
  EXPECT_EQ(a.text(), b.text());
  EXPECT_NE(a.text(), c.text());
}

}  // namespace
}  // namespace swarmbt::sim
