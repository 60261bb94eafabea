// Lifetime fitness (gp/fitness_memory.h): the means over a genome's simulations since it
// appeared, kept across generations and across a resume, the same on 1 and 2 threads; off, a
// run is what it was.
#include "gp/fitness_memory.h"

#include <gtest/gtest.h>

#include "gp/run.h"
#include "gp_fixture.h"

namespace swarmbt {
namespace {

namespace fs = std::filesystem;
using test_support::freshDir;
using test_support::library;

gp::Individual individual(const std::string& tree, double fitness, double delivered = 0) {
  std::string error;
  gp::Individual ind;
  ind.genome = *gp::Genome::parse(tree, &error);
  ind.fitness = ind.normalised = fitness;
  ind.delivered = delivered;
  return ind;
}

TEST(LifetimeFitness, IsTheMeanOverEverySimulationSinceTheGenomeAppeared) {
  gp::FitnessMemory memory;
  std::vector<gp::Individual> first{individual("<Home/>", 0.8, 2), individual("<Stop/>", 0.2)};
  gp::applyLifetimeFitness(first, memory, 2, library());
  EXPECT_DOUBLE_EQ(first[0].fitness, 0.8);  // new genomes: this generation's means
  ASSERT_EQ(memory.size(), 2u);

  // Home again (twice in the population: one lifetime), Stop gone, Position new.
  std::vector<gp::Individual> second{individual("<Home/>", 0.4, 1), individual("<Position/>", 0.6),
                                     individual("<Home/>", 0.4, 1)};
  gp::applyLifetimeFitness(second, memory, 2, library());
  EXPECT_DOUBLE_EQ(second[0].fitness, (0.8 * 2 + 0.4 * 2) / 4);
  EXPECT_DOUBLE_EQ(second[0].normalised, (0.8 * 2 + 0.4 * 2) / 4);
  EXPECT_DOUBLE_EQ(second[0].delivered, 1.5);
  EXPECT_DOUBLE_EQ(second[2].fitness, second[0].fitness);
  EXPECT_DOUBLE_EQ(second[1].fitness, 0.6);
  ASSERT_EQ(memory.size(), 2u);  // Stop is forgotten
  EXPECT_EQ(memory.at(second[0].genome.text(library())).runs, 4u);

  // Stop comes back: a new lifetime.
  std::vector<gp::Individual> third{individual("<Stop/>", 0.5)};
  gp::applyLifetimeFitness(third, memory, 2, library());
  EXPECT_DOUBLE_EQ(third[0].fitness, 0.5);
  EXPECT_EQ(memory.size(), 1u);
}

gp::GpConfig lifetimeConfig(int generations, int threads, bool lifetime) {
  gp::GpConfig c = gp::thesisConfig();
  c.generations = generations;
  c.population = 10;
  c.evals = 2;
  c.threads = threads;
  c.seed = 23;
  c.elite = 3;
  c.init_depth_min = 1;
  c.init_depth_max = 3;
  c.parsimony = "none";
  c.max_size = 25;
  c.lifetime_fitness = lifetime;
  return c;
}

TEST(LifetimeFitness, ARunIsTheSameOnOneAndTwoThreadsAndAcrossAResume) {
  const fs::path one = freshDir("life1"), two = freshDir("life2"), resumed = freshDir("liferesumed"),
                 off = freshDir("lifeoff");
  ASSERT_TRUE(test_support::runWithStub(one, lifetimeConfig(6, 1, true), false).ok);
  ASSERT_TRUE(test_support::runWithStub(two, lifetimeConfig(6, 2, true), false).ok);
  ASSERT_TRUE(test_support::runWithStub(resumed, lifetimeConfig(6, 2, true), false,
                                        [](const gp::GenerationSummary& s) { return s.generation < 2; })
                  .ok);
  ASSERT_TRUE(test_support::runWithStub(resumed, lifetimeConfig(6, 1, true), true).ok);
  ASSERT_TRUE(test_support::runWithStub(off, lifetimeConfig(6, 1, false), false).ok);
  const auto a = test_support::runFolderContents(one);
  EXPECT_EQ(a, test_support::runFolderContents(two));
  EXPECT_EQ(a, test_support::runFolderContents(resumed));
  EXPECT_NE(a.at("state.xml").find("<lifetime runs=\""), std::string::npos);
  const auto b = test_support::runFolderContents(off);
  EXPECT_EQ(b.at("state.xml").find("<lifetime"), std::string::npos);
  EXPECT_NE(a.at("generations.csv"), b.at("generations.csv"));  // the elites' fitness is their lifetime mean
  // An elite of the last generation that was also in the one before has more than 2 runs.
  std::string why;
  const auto st = gp::readRunState(one.string(), library(), &why);
  ASSERT_TRUE(st) << why;
  std::uint64_t most = 0;
  for (const auto& [text, life] : st->lifetimes) most = std::max(most, life.runs);
  EXPECT_GT(most, 2u);
  EXPECT_NE(test_support::readFile(one / "config.xml").find("<evaluation lifetime=\"true\"/>"), std::string::npos);
  EXPECT_EQ(test_support::readFile(off / "config.xml").find("<evaluation"), std::string::npos);
}

}  // namespace
}  // namespace swarmbt
