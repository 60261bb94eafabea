// The generation loop and the output folder with a stub fitness (no physics): evaluation
// on shared seeds, results independent of the thread count, the files of a run, and resume
// after an interruption at any point giving exactly the files of an uninterrupted run.
#include "gp/run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <regex>
#include <set>

#include "gp/frame.h"
#include "gp/generation.h"
#include "gp/selection.h"
#include "gp_fixture.h"
#include "xml/builder.h"
#include "xml/tree_document.h"

namespace swarmbt {
namespace {

namespace fs = std::filesystem;
using test_support::freshDir;
using test_support::library;
using test_support::readFile;
using test_support::thesisSet;

gp::GpConfig smallConfig(int generations, int threads) {
  gp::GpConfig c = gp::thesisConfig();
  c.generations = generations;
  c.population = 12;
  c.evals = 3;
  c.threads = threads;
  c.seed = 77;
  c.elite = 2;
  c.init_depth_min = 1;
  c.init_depth_max = 4;
  c.p_param = 0.3;  // exercise every operator in a few generations
  c.p_point = 0.3;
  c.p_subtree = 0.3;
  return c;
}

gp::RunOutcome run(const fs::path& dir, const gp::GpConfig& config, bool resume,
                   std::function<bool(const gp::GenerationSummary&)> on_generation = {}) {
  return test_support::runWithStub(dir, config, resume, std::move(on_generation));
}

std::map<std::string, std::string> contents(const fs::path& dir) { return test_support::runFolderContents(dir); }

void expectSameRun(const fs::path& a, const fs::path& b) {
  const auto ca = contents(a), cb = contents(b);
  std::set<std::string> names;
  for (const auto& [k, v] : ca) names.insert(k);
  for (const auto& [k, v] : cb) names.insert(k);
  for (const auto& n : names) {
    ASSERT_TRUE(ca.count(n)) << n << " missing in " << a;
    ASSERT_TRUE(cb.count(n)) << n << " missing in " << b;
    EXPECT_EQ(ca.at(n), cb.at(n)) << n;
  }
}

TEST(EvaluationTest, EveryIndividualGetsTheMeanOverTheSameSeeds) {
  bt::Rng rng(1);
  gp::GpConfig c = smallConfig(1, 1);
  auto pop = gp::initialPopulation(c, thesisSet(), rng);
  pop.push_back(pop[0]);  // a duplicate is simulated once
  const auto seeds = gp::evaluationSeeds(5, 3, 4);
  ASSERT_EQ(seeds.size(), 4u);
  EXPECT_EQ(seeds, gp::evaluationSeeds(5, 3, 4));
  EXPECT_NE(seeds, gp::evaluationSeeds(5, 4, 4));
  EXPECT_NE(seeds, gp::evaluationSeeds(6, 3, 4));
  EXPECT_EQ(std::set<std::uint64_t>(seeds.begin(), seeds.end()).size(), 4u);
  std::atomic<int> calls{0};
  const gp::FitnessFunction counting = [&](const tinyxml2::XMLElement& e, std::uint64_t seed) {
    ++calls;
    return test_support::stubFitness(e, seed);
  };
  const auto made = gp::evaluatePopulation(pop, counting, seeds, 2, library());
  EXPECT_EQ(made, 12u * 4u);
  EXPECT_EQ(calls.load(), 48);
  for (auto& ind : pop) {
    tinyxml2::XMLDocument doc;
    const tinyxml2::XMLElement* framed = gp::appendFramed(ind.genome.top(), doc);
    double f = 0, n = 0;
    for (auto s : seeds) f += test_support::stubFitness(*framed, s).fitness, n += test_support::stubFitness(*framed, s).normalised;
    EXPECT_EQ(ind.fitness, f / 4);
    EXPECT_EQ(ind.normalised, n / 4);
    EXPECT_EQ(ind.size, ind.genome.size());
  }
  EXPECT_EQ(pop.back().fitness, pop.front().fitness);
}

TEST(EvaluationTest, TheControllerPassedToTheFitnessIsFramed) {
  bt::Rng rng(2);
  auto pop = gp::initialPopulation(smallConfig(1, 1), thesisSet(), rng);
  const auto seeds = gp::evaluationSeeds(1, 0, 1);
  std::atomic<int> framed{0};
  gp::evaluatePopulation(
      pop,
      [&](const tinyxml2::XMLElement& e, std::uint64_t) {
        bt::Diagnostics out;
        if (gp::evolvedPart(e) && xml::buildTree(e, library(), 1, out)) ++framed;
        return gp::FitnessResult{};
      },
      seeds, 2, library());
  EXPECT_EQ(framed.load(), 12);
}

TEST(EvaluationTest, AFailingFitnessIsRethrownAfterTheThreadsStop) {
  bt::Rng rng(2);
  auto pop = gp::initialPopulation(smallConfig(1, 1), thesisSet(), rng);
  const auto seeds = gp::evaluationSeeds(1, 0, 2);
  EXPECT_THROW(gp::evaluatePopulation(
                   pop, [](const tinyxml2::XMLElement&, std::uint64_t) -> gp::FitnessResult { throw std::logic_error("x"); },
                   seeds, 2, library()),
               std::logic_error);
  EXPECT_THROW(gp::evaluatePopulation(
                   pop, [](const tinyxml2::XMLElement&, std::uint64_t) { return gp::FitnessResult{NAN, 0}; }, seeds, 1,
                   library()),
               std::runtime_error);
}

TEST(GenerationTest, NextGenerationHasElitesCrossoverOffspringAndCopies) {
  gp::GpConfig c = gp::thesisConfig();
  bt::Rng rng(4);
  auto pop = gp::initialPopulation(c, thesisSet(), rng);
  ASSERT_EQ(pop.size(), 20u);
  gp::evaluatePopulation(pop, test_support::stubFitness, gp::evaluationSeeds(1, 0, 4), 1, library());
  std::vector<double> l, f;
  for (const auto& i : pop) l.push_back(i.size), f.push_back(i.fitness);
  const double cc = gp::parsimonyCoefficient(l, f);
  EXPECT_EQ(gp::parsimonyOf(pop, gp::thesisConfig()), cc);
  const auto elites = gp::bestIndices(gp::adjustedFitness(l, f, cc), 3);
  const auto next = gp::nextGeneration(pop, c, thesisSet(), rng);
  ASSERT_EQ(next.size(), 20u);
  for (int i = 0; i < 20; ++i) {
    const char* origin = i < 3 ? "elite" : i < 17 ? "crossover" : "reproduction";
    EXPECT_EQ(next[i].origin, origin) << i;
  }
  for (int i = 0; i < 3; ++i) EXPECT_EQ(next[i].genome.text(library()), pop[elites[i]].genome.text(library()));
  std::set<std::string> parents;
  for (const auto& p : pop) parents.insert(p.genome.text(library()));
  for (int i = 17; i < 20; ++i) EXPECT_TRUE(parents.count(next[i].genome.text(library())));
}

TEST(GenerationTest, ASeedTreeStartsThePopulationWithItsVariants) {
  gp::GpConfig c = gp::thesisConfig();
  bt::Diagnostics out;
  c.seed_tree = gp::readSeedTree(std::string(SWARMBT_SOURCE_DIR) + "/examples/gp/seed.xml", library(), out);
  ASSERT_TRUE(c.seed_tree) << bt::formatAll(out);
  bt::Rng rng(9);
  const auto pop = gp::initialPopulation(c, thesisSet(), rng);
  ASSERT_EQ(pop.size(), 20u);
  EXPECT_EQ(pop[0].origin, "seed");
  EXPECT_EQ(pop[0].genome.text(library()), c.seed_tree->text(library()));
  for (int i = 1; i < 20; ++i) {
    EXPECT_EQ(pop[i].origin, "variant");
    EXPECT_NE(pop[i].genome.text(library()), pop[0].genome.text(library())) << i;
    EXPECT_TRUE(xml::checkElement(pop[i].genome.top(), library(), out)) << bt::formatAll(out);
  }
}

TEST(RunTest, WritesTheOutputFolder) {
  const fs::path dir = freshDir("outputs");
  std::vector<gp::GenerationSummary> seen;
  const auto outcome = run(dir, smallConfig(4, 2), false, [&](const gp::GenerationSummary& s) {
    seen.push_back(s);
    return true;
  });
  ASSERT_TRUE(outcome.ok) << outcome.error;
  EXPECT_EQ(outcome.first_generation, 0);
  EXPECT_EQ(outcome.last_generation, 3);
  ASSERT_EQ(seen.size(), 4u);

  // generations.csv: the header and one row per generation, as the summaries said.
  const std::string csv = readFile(dir / "generations.csv");
  std::vector<std::string> lines;
  for (std::size_t p = 0, q; (q = csv.find('\n', p)) != std::string::npos; p = q + 1) lines.push_back(csv.substr(p, q - p));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0],
            "generation,best_fitness,best_normalised,mean_fitness,mean_normalised,best_size,mean_size,parsimony_c,"
            "evaluations,seconds,best_delivered,validation_fitness,validation_normalised,validation_delivered,"
            "validation_evaluations,fitness_sd,fitness_min,fitness_max,normalised_sd,normalised_min,normalised_max");
  for (int g = 0; g < 4; ++g) {
    EXPECT_EQ(lines[g + 1], gp::csvRow(seen[g]));
    EXPECT_EQ(seen[g].generation, g);
    EXPECT_GE(seen[g].best_fitness, seen[g].mean_fitness);
    // The spread is that of the population file's fitness figures.
    char name[64];
    std::snprintf(name, sizeof name, "population/gen-%04d.xml", g);
    const std::string population = readFile(dir / name);
    std::vector<double> f;
    const std::regex fitness(" fitness=\"([-0-9.]+)\"");
    for (std::sregex_iterator it(population.begin(), population.end(), fitness), end;
         it != end; ++it)
      f.push_back(std::stod((*it)[1]));
    ASSERT_EQ(f.size(), static_cast<std::size_t>(smallConfig(4, 2).population));
    const double n = static_cast<double>(f.size());
    double mean = 0, squares = 0;
    for (double v : f) mean += v / n;
    for (double v : f) squares += (v - mean) * (v - mean);
    EXPECT_NEAR(seen[g].fitness_sd, std::sqrt(squares / n), 2e-6);
    EXPECT_NEAR(seen[g].fitness_min, *std::min_element(f.begin(), f.end()), 1e-6);
    EXPECT_NEAR(seen[g].fitness_max, *std::max_element(f.begin(), f.end()), 1e-6);
    EXPECT_EQ(seen[g].fitness_max, seen[g].best_fitness);
    EXPECT_LE(seen[g].normalised_min, seen[g].mean_normalised);
    EXPECT_GE(seen[g].normalised_max, seen[g].mean_normalised);
  }
  EXPECT_EQ(seen[0].evaluations, 36u);  // 12 individuals x 3 seeds (the first generation has no duplicates)
  EXPECT_LE(seen[3].evaluations, 4u * 36u);

  // Each generation's population file: every genome with its fitness, matching the table.
  for (int g = 0; g < 4; ++g) {
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile((dir / gp::populationFileName(g)).c_str()), tinyxml2::XML_SUCCESS) << g;
    const tinyxml2::XMLElement* pop = doc.RootElement();
    EXPECT_STREQ(pop->Name(), "population");
    EXPECT_EQ(pop->IntAttribute("generation"), g);
    int count = 0;
    double best = -1e300, sum = 0;
    for (const tinyxml2::XMLElement* i = pop->FirstChildElement("individual"); i; i = i->NextSiblingElement()) {
      EXPECT_EQ(i->IntAttribute("index"), count);
      ++count;
      best = std::max(best, i->DoubleAttribute("fitness"));
      sum += i->DoubleAttribute("fitness");
      ASSERT_NE(i->FirstChildElement(), nullptr);
      EXPECT_EQ(i->IntAttribute("size"), xml::treeStats(*i->FirstChildElement()).nodes);
      bt::Diagnostics out;
      EXPECT_TRUE(xml::checkElement(*i->FirstChildElement(), library(), out)) << bt::formatAll(out);
    }
    EXPECT_EQ(count, 12);
    EXPECT_NEAR(best, seen[g].best_fitness, 1e-6);
    EXPECT_NEAR(sum / 12, seen[g].mean_fitness, 1e-6);
  }

  // best.xml: a framed controller that reads, checks and builds as it is.
  bt::Diagnostics out;
  const auto best = xml::readTreeFile((dir / "best.xml").string(), library(), out);
  ASSERT_TRUE(best) << bt::formatAll(out);
  EXPECT_TRUE(xml::buildTree(*best, library(), 1, out)) << bt::formatAll(out);
  ASSERT_NE(gp::evolvedPart(*best->mainBody()), nullptr);
  double best_so_far = -1e300;
  for (const auto& s : seen) best_so_far = std::max(best_so_far, s.best_fitness);
  const std::string text = readFile(dir / "best.xml");
  char note[64];
  std::snprintf(note, sizeof note, "mean fitness %.6f", best_so_far);
  EXPECT_NE(text.find(note), std::string::npos) << text;

  // config.xml: the effective configuration, which reads back.
  const auto config = gp::readConfigFile((dir / "config.xml").string(), out);
  ASSERT_TRUE(config) << bt::formatAll(out);
  EXPECT_EQ(config->seed, 77u);
  EXPECT_EQ(config->generations, 4);

  // A second run into the same folder is refused.
  const auto again = run(dir, smallConfig(4, 2), false);
  EXPECT_FALSE(again.ok);
  EXPECT_EQ(again.error, dir.string() + " already holds a run; continue it with --resume or choose another --out");
}

TEST(RunTest, OneAndTwoThreadsGiveTheSameRun) {
  const fs::path one = freshDir("threads1"), two = freshDir("threads2");
  ASSERT_TRUE(run(one, smallConfig(6, 1), false).ok);
  ASSERT_TRUE(run(two, smallConfig(6, 2), false).ok);
  expectSameRun(one, two);
  const auto a = contents(one);
  EXPECT_EQ(a.size(), 6u + 3u);  // 6 population files, best.xml, generations.csv, state.xml
}

TEST(RunTest, ADifferentSeedGivesADifferentRun) {
  const fs::path a = freshDir("seedA"), b = freshDir("seedB");
  gp::GpConfig other = smallConfig(2, 2);
  other.seed = 78;
  ASSERT_TRUE(run(a, smallConfig(2, 2), false).ok);
  ASSERT_TRUE(run(b, other, false).ok);
  EXPECT_NE(readFile(a / "population/gen-0001.xml"), readFile(b / "population/gen-0001.xml"));
}

TEST(ResumeTest, ExtendingAFinishedRunEqualsRunningStraight) {
  const fs::path straight = freshDir("straight"), resumed = freshDir("extended");
  ASSERT_TRUE(run(straight, smallConfig(7, 2), false).ok);
  ASSERT_TRUE(run(resumed, smallConfig(3, 1), false).ok);
  const auto outcome = run(resumed, smallConfig(7, 2), true);
  ASSERT_TRUE(outcome.ok) << outcome.error;
  EXPECT_EQ(outcome.first_generation, 3);
  EXPECT_EQ(outcome.last_generation, 6);
  expectSameRun(straight, resumed);
}

TEST(ResumeTest, StoppingAfterAGenerationAndResumingEqualsRunningStraight) {
  const fs::path straight = freshDir("straight2"), resumed = freshDir("stopped");
  ASSERT_TRUE(run(straight, smallConfig(6, 2), false).ok);
  const auto first = run(resumed, smallConfig(6, 2), false, [](const gp::GenerationSummary& s) { return s.generation < 2; });
  ASSERT_TRUE(first.ok);
  EXPECT_EQ(first.last_generation, 2);
  ASSERT_TRUE(run(resumed, smallConfig(6, 2), true).ok);
  expectSameRun(straight, resumed);
}

TEST(ResumeTest, AKillBetweenTheFilesOfAGenerationIsSafe) {
  const fs::path straight = freshDir("straight3");
  ASSERT_TRUE(run(straight, smallConfig(6, 2), false).ok);
  // Generation 3 was being written when the run was killed. P: the folder after generation 2
  // (what state.xml still says); Q: after generation 3 (files of generation 3 written).
  const fs::path p = freshDir("P"), q = freshDir("Q");
  ASSERT_TRUE(run(p, smallConfig(3, 2), false).ok);
  ASSERT_TRUE(run(q, smallConfig(4, 2), false).ok);
  const auto copyFile = [](const fs::path& from, const fs::path& to) {
    fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  };
  // Killed after population/gen-0003.xml, with a half-written best.xml temporary left behind.
  const fs::path k1 = freshDir("kill1");
  fs::copy(p, k1, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  copyFile(q / "population/gen-0003.xml", k1 / "population/gen-0003.xml");
  test_support::writeFile(k1 / "best.xml.tmp.99999", "<!-- swarmbt ev");
  // Killed after generations.csv (everything but state.xml), with a torn state temporary.
  const fs::path k2 = freshDir("kill2");
  fs::copy(q, k2, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  copyFile(p / "state.xml", k2 / "state.xml");
  test_support::writeFile(k2 / "state.xml.tmp.99999", "<?xml version=\"1.0\"?><evolution_state gener");
  // Killed during generation 0: only config.xml (and the empty population folder) exist.
  const fs::path k3 = freshDir("kill3");
  fs::create_directories(k3 / "population");
  copyFile(p / "config.xml", k3 / "config.xml");
  for (const fs::path& k : {k1, k2, k3}) {
    const auto outcome = run(k, smallConfig(6, 1), true);
    ASSERT_TRUE(outcome.ok) << k << ": " << outcome.error;
    expectSameRun(straight, k);
    EXPECT_FALSE(fs::exists(k / "best.xml.tmp.99999"));
    EXPECT_FALSE(fs::exists(k / "state.xml.tmp.99999"));
  }
}

TEST(ResumeTest, ResumingAFinishedRunChangesNothingAndShorteningItIsRefused) {
  const fs::path dir = freshDir("finished");
  ASSERT_TRUE(run(dir, smallConfig(3, 2), false).ok);
  const auto before = contents(dir);
  const auto same = run(dir, smallConfig(3, 2), true);
  ASSERT_TRUE(same.ok) << same.error;
  EXPECT_EQ(same.first_generation, 3);
  EXPECT_EQ(same.last_generation, 2);
  EXPECT_EQ(contents(dir), before);
  const auto shorter = run(dir, smallConfig(2, 2), true);
  EXPECT_FALSE(shorter.ok);
  EXPECT_EQ(shorter.error, "the run already has 3 generations; --generations must be at least that");
  gp::GpConfig otherSeed = smallConfig(5, 2);
  otherSeed.seed = 1;
  const auto wrong = run(dir, otherSeed, true);
  EXPECT_FALSE(wrong.ok);
  EXPECT_EQ(wrong.error, "state.xml belongs to a run with seed 77, not 1");
}

TEST(ResumeTest, ACorruptStateIsAnError) {
  const fs::path dir = freshDir("corrupt");
  ASSERT_TRUE(run(dir, smallConfig(2, 2), false).ok);
  test_support::writeFile(dir / "state.xml", "<evolution_state generation=\"x\"/>");
  const auto outcome = run(dir, smallConfig(3, 2), true);
  EXPECT_FALSE(outcome.ok);
  EXPECT_EQ(outcome.error, (dir / "state.xml").string() + ": malformed <evolution_state> attributes");
}

}  // namespace
}  // namespace swarmbt
