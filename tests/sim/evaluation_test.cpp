// Whole runs: fitness, determinism, thread independence, the arena's walls over long random
// runs, porters' offsets, and the reference controller's delivery target.
#include <gtest/gtest.h>

#include <map>

#include "sim/constants.h"
#include "sim/evaluation.h"
#include "sim/trace.h"
#include "sim/world.h"
#include "tests/sim/controllers.h"
#include "tests/sim/sim_test_util.h"

namespace swarmbt::sim {
namespace {

using testing::TreeFactory;

const TreeFactory& exploration() {
  static const TreeFactory f = TreeFactory::fromText(testing::kExplorationXml);
  return f;
}
const TreeFactory& transport() {
  static const TreeFactory f = TreeFactory::fromFile("examples/controllers/transport.xml");
  return f;
}

TEST(Fitness, ALoadNeverLiftedWithOneCoveredPoint) {
  World world(testing::arenaWith({{2, 0.0, 0.0, 0.0}}), {{0.0, 0.325, 0.0}, {1.0, 1.0, 0.0}});
  world.beginScoring();
  for (int k = 0; k < 50; ++k) testing::scriptedStep(world, {});
  const Evaluation e = fitnessOf(world, 3);
  ASSERT_EQ(e.loads.size(), 1u);
  const LoadResult& l = e.loads[0];
  EXPECT_EQ(e.seed, 3u);
  EXPECT_FALSE(l.lifted);
  EXPECT_FALSE(l.delivered);
  EXPECT_NEAR(l.t_life_s, 5.0, 1e-9);
  EXPECT_NEAR(l.t_cover_s, 2.5, 1e-9);  // one of two points, all the time
  EXPECT_EQ(l.f1, 0.0);
  EXPECT_EQ(l.f2, -1.0);
  EXPECT_NEAR(l.f3, 0.5, 1e-9);
  EXPECT_NEAR(e.fitness, -0.5, 1e-9);
  EXPECT_NEAR(e.normalised, 0.5 / 3.0, 1e-9);
  EXPECT_EQ(e.lifted, 0);
  EXPECT_EQ(e.delivered, 0);
}

TEST(Fitness, JsonOfAnEvaluation) {
  Evaluation e;
  e.seed = 4;
  e.fitness = 1.25;
  e.normalised = 0.5;
  e.lifted = 1;
  e.delivered = 1;
  LoadResult l;
  l.id = 1;
  l.porters = 2;
  l.f1 = 0.25;
  l.f3 = 1.0;
  l.lifted = l.delivered = true;
  l.delivered_at_s = 57.3;
  l.t_life_s = 57.3;
  l.t_cover_s = 57.3;
  l.x_initial_m = -1.5;
  l.x_final_m = 1.25;
  e.loads.push_back(l);
  l.id = 2;
  l.delivered = false;
  l.lifted = false;
  l.f1 = 0;
  l.f2 = -1;
  l.f3 = 0.125;
  l.delivered_at_s = 0;
  e.loads.push_back(l);
  EXPECT_EQ(toJson(e),
            "{\"seed\":4,\"fitness\":1.25,\"normalised\":0.5,\"lifted\":1,\"delivered\":1,\"loads\":["
            "{\"id\":1,\"porters\":2,\"f1\":0.25,\"f2\":0,\"f3\":1,\"lifted\":true,\"delivered\":true,"
            "\"delivered_at\":57.3,\"t_cover\":57.3,\"x_initial\":-1.5,\"x_final\":1.25},"
            "{\"id\":2,\"porters\":2,\"f1\":0,\"f2\":-1,\"f3\":0.125,\"lifted\":false,\"delivered\":false,"
            "\"delivered_at\":null,\"t_cover\":57.3,\"x_initial\":-1.5,\"x_final\":1.25}]}");
}

TEST(Determinism, TheSameSeedGivesTheSameTrace) {
  ASSERT_TRUE(transport().ok()) << transport().problems();
  const Scenario s = thesisScenario();
  JsonLinesTrace a, b, c;
  const Evaluation ea = evaluate(s, exploration().factory(), transport().factory(), 5, &a);
  const Evaluation eb = evaluate(s, exploration().factory(), transport().factory(), 5, &b);
  evaluate(s, exploration().factory(), transport().factory(), 6, &c);
  EXPECT_EQ(hashText(a.text()), hashText(b.text()));
  EXPECT_EQ(a.text(), b.text());
  EXPECT_NE(hashText(a.text()), hashText(c.text()));
  EXPECT_EQ(toJson(ea), toJson(eb));
  // The trace does not change the run.
  EXPECT_EQ(toJson(evaluate(s, exploration().factory(), transport().factory(), 5)), toJson(ea));
}

TEST(Determinism, ResultsDoNotDependOnTheThreadCount) {
  const Scenario s = thesisScenario();
  const std::vector<std::uint64_t> seeds{11, 12, 13, 14, 15};
  const auto one = evaluateMany(s, exploration().factory(), transport().factory(), seeds, 1);
  const auto three = evaluateMany(s, exploration().factory(), transport().factory(), seeds, 3);
  ASSERT_EQ(one.size(), seeds.size());
  ASSERT_EQ(three.size(), seeds.size());
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    EXPECT_EQ(one[k].seed, seeds[k]);
    EXPECT_EQ(toJson(one[k]), toJson(three[k])) << "seed " << seeds[k];
  }
  std::size_t calls = 0;
  evaluateMany(s, exploration().factory(), exploration().factory(), std::span(seeds).first(2), 2,
               [&](std::size_t done, std::size_t total) {
                 EXPECT_EQ(total, 2u);
                 EXPECT_EQ(done, ++calls);
               });
  EXPECT_EQ(calls, 2u);
}

// Checks every step of a run: robots and loads inside the walls; carried loads keep their
// porters at the offsets they had when lifted (within 1 cm).
class ArenaCheck final : public TraceSink {
 public:
  void begin(const World& world, std::uint64_t) override { arena_ = world.scenario().arena(); }
  void step(const World& world) override {
    ++steps_;
    const double slack = 0.01;  // Box2D lets contacts overlap by a few millimetres
    for (std::size_t i = 0; i < world.robotCount(); ++i) {
      const bt::Vec2 p = world.robot(i).position_m;
      const double r = kRobotRadius_m - slack;
      if (!(p.x - r >= arena_.xmin_m && p.x + r <= arena_.xmax_m && p.y - r >= arena_.ymin_m &&
            p.y + r <= arena_.ymax_m))
        ++outside_;
      worst_ = std::max({worst_, arena_.xmin_m - (p.x - kRobotRadius_m), (p.x + kRobotRadius_m) - arena_.xmax_m,
                         arena_.ymin_m - (p.y - kRobotRadius_m), (p.y + kRobotRadius_m) - arena_.ymax_m});
    }
    for (std::size_t k = 0; k < world.loadCount(); ++k) {
      const LoadState& l = world.load(k);
      if (l.status == LoadStatus::Delivered) continue;
      for (const bt::Vec2& v : l.geometry.outline) {
        const bt::Vec2 g = toGlobal(v, l.position_m, l.angle_rad);
        if (!(g.x >= arena_.xmin_m - slack && g.x <= arena_.xmax_m + slack && g.y >= arena_.ymin_m - slack &&
              g.y <= arena_.ymax_m + slack))
          ++outside_;
      }
      if (l.status == LoadStatus::Carried) {
        auto& start = offsets_[k];
        if (start.empty()) {
          ++lifts_;
          for (int p : l.porters) start.push_back(world.robot(static_cast<std::size_t>(p)).position_m - l.position_m);
        }
        for (std::size_t q = 0; q < l.porters.size(); ++q) {
          const bt::Vec2 now = world.robot(static_cast<std::size_t>(l.porters[q])).position_m - l.position_m;
          maxOffsetError_ = std::max(maxOffsetError_, (now - start[q]).length());
        }
        ++carriedSteps_;
      } else {
        offsets_[k].clear();
      }
    }
  }
  void end(const Evaluation&) override {}

  long steps_ = 0, outside_ = 0, carriedSteps_ = 0, lifts_ = 0;
  double worst_ = -1;  // largest overlap of a robot with a wall's line (m); negative: none
  double maxOffsetError_ = 0;

 private:
  Region arena_;
  std::map<std::size_t, std::vector<bt::Vec2>> offsets_;
};

TEST(Arena, NothingLeavesTheArenaOverLongRandomRuns) {
  const Scenario s = thesisScenario();
  for (const char* xml : {testing::kRammerXml, testing::kJitterXml, testing::kExplorationXml}) {
    const TreeFactory f = TreeFactory::fromText(xml);
    ASSERT_TRUE(f.ok()) << f.problems();
    for (std::uint64_t seed : {1, 2}) {
      ArenaCheck check;
      evaluate(s, f.factory(), f.factory(), seed, &check);
      EXPECT_EQ(check.steps_, 1300);
      EXPECT_EQ(check.outside_, 0) << xml << " seed " << seed << ": worst overlap " << check.worst_;
    }
  }
}

TEST(Arena, PortersKeepTheirOffsetsWhileCarrying) {
  const Scenario s = thesisScenario();
  ArenaCheck check;
  for (std::uint64_t seed : {1, 2, 3}) evaluate(s, exploration().factory(), transport().factory(), seed, &check);
  EXPECT_EQ(check.outside_, 0);
  EXPECT_GE(check.lifts_, 6);
  EXPECT_GT(check.carriedSteps_, 1000);
  EXPECT_LT(check.maxOffsetError_, 0.01);
}

TEST(Arena, PortersOfThreeAndFourPorterLoadsKeepTheirOffsets) {
  bt::Diagnostics d;
  const auto s = readScenarioFile(std::string(SWARMBT_SOURCE_DIR) + "/examples/scenarios/mixed.xml", d);
  ASSERT_TRUE(s) << bt::formatAll(d);
  ArenaCheck check;
  for (std::uint64_t seed : {1, 3}) evaluate(*s, exploration().factory(), transport().factory(), seed, &check);
  EXPECT_EQ(check.outside_, 0);
  EXPECT_GE(check.lifts_, 3);
  EXPECT_GT(check.carriedSteps_, 500);
  EXPECT_LT(check.maxOffsetError_, 0.01);
}

TEST(ReferenceController, DeliversTheThesisLoads) {
  // examples/controllers/transport.xml over seeds 1..20 of the thesis scenario: at least 2 of
  // the 3 loads delivered on average, every load delivered at least once.
  ASSERT_TRUE(transport().ok()) << transport().problems();
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t k = 1; k <= 20; ++k) seeds.push_back(k);
  const auto runs = evaluateMany(thesisScenario(), exploration().factory(), transport().factory(), seeds, 2);
  const MeanEvaluation m = mean(runs);
  EXPECT_GE(m.delivered, 2.0);
  for (std::size_t k = 0; k < 3; ++k) {
    int delivered = 0;
    for (const Evaluation& e : runs) delivered += e.loads[k].delivered ? 1 : 0;
    EXPECT_GE(delivered, 1) << "load " << k + 1;
  }
  for (const Evaluation& e : runs)
    for (const LoadResult& l : e.loads)
      if (l.delivered) {
        EXPECT_GT(l.delivered_at_s, 0.0);
        EXPECT_LE(l.delivered_at_s, 120.0);
        EXPECT_GT(l.x_final_m, 1.0);
      }
}

}  // namespace
}  // namespace swarmbt::sim

namespace swarmbt::sim {
namespace {

TEST(Evaluate, NullTreesVoteNothingAndStageTimesAreCounted) {
  Scenario s = thesisScenario();
  s.t_explore_s = 1.0;
  s.t_sim_s = 2.0;
  const ControllerFactory none = [](std::size_t, std::uint64_t) { return std::unique_ptr<bt::Tree>(); };
  StageTimes times;
  const Evaluation e = evaluate(s, none, ControllerFactory{}, 9, nullptr, &times);
  EXPECT_EQ(times.steps, 30);
  EXPECT_GT(times.physics_s, 0.0);
  EXPECT_EQ(e.lifted, 0);
  EXPECT_EQ(e.delivered, 0);
  ASSERT_EQ(e.loads.size(), 3u);
  for (const LoadResult& l : e.loads) {
    EXPECT_EQ(l.f1, 0.0);  // nobody moved a load
    EXPECT_EQ(l.f2, -1.0);
    EXPECT_NEAR(l.t_life_s, 2.0, 1e-12);
  }
  // Robots that vote nothing stay where they were placed.
  World placed(s, 9);
  const bt::Vec2 start = placed.robot(0).position_m;
  std::vector<bt::Tree*> noTrees(placed.robotCount(), nullptr);
  for (int k = 0; k < 20; ++k) placed.step(noTrees);
  EXPECT_NEAR((placed.robot(0).position_m - start).length(), 0.0, 1e-9);
}

}  // namespace
}  // namespace swarmbt::sim
