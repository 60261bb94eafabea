// Validation (gp/validation.h): seeds disjoint from training, candidates, the record, and a
// run that chooses best.xml on validation runs, reproducible on 1 and 2 threads and across
// --resume, with the figures in generations.csv, best.xml and state.xml.
#include "gp/validation.h"

#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <mutex>
#include <regex>
#include <set>

#include "gp/frame.h"
#include "gp/generation.h"
#include "gp/run.h"
#include "gp_fixture.h"
#include "xml/builder.h"

namespace swarmbt {
namespace {

namespace fs = std::filesystem;
using test_support::freshDir;
using test_support::library;
using test_support::readFile;
using test_support::thesisSet;

TEST(ValidationSeeds, AreFixedDistinctAndDisjointFromEveryTrainingSeed) {
  const auto v = gp::validationSeeds(1, 12);
  ASSERT_EQ(v.size(), 12u);
  EXPECT_EQ(v, gp::validationSeeds(1, 12));
  EXPECT_NE(v, gp::validationSeeds(2, 12));
  EXPECT_EQ(std::set<std::uint64_t>(v.begin(), v.end()).size(), 12u);
  EXPECT_TRUE(gp::validationSeeds(1, 0).empty());
  for (std::uint64_t master = 1; master <= 10; ++master) {
    const auto validation = gp::validationSeeds(master, 20);
    for (int g = 0; g < 1000; ++g)
      ASSERT_FALSE(gp::overlaps(gp::evaluationSeeds(master, g, 4), validation)) << master << " " << g;
  }
  EXPECT_TRUE(gp::overlaps(std::vector<std::uint64_t>{5, v[3]}, v));
  EXPECT_FALSE(gp::overlaps(std::vector<std::uint64_t>{1000, 1001}, v));  // the quality benchmark's test seeds
}

std::vector<gp::Individual> evaluated(const std::vector<double>& fitness, const std::vector<std::string>& trees) {
  std::vector<gp::Individual> pop;
  for (std::size_t i = 0; i < fitness.size(); ++i) {
    std::string error;
    gp::Individual ind;
    ind.genome = *gp::Genome::parse(trees[i], &error);
    ind.fitness = fitness[i];
    pop.push_back(std::move(ind));
  }
  return pop;
}

TEST(ValidationCandidates, TheTopDistinctGenomesThenTheAlwaysList) {
  const auto pop = evaluated({0.5, 0.9, 0.9, 0.7, 0.1},
                             {"<Home/>", "<Position/>", "<Position/>", "<Stop/>", "<Exploration/>"});
  // 0.9 twice (the same genome: once, the lower index), then 0.7, then 0.5.
  EXPECT_EQ(gp::validationCandidates(pop, 3, {}, library()), (std::vector<std::size_t>{1, 3, 0}));
  EXPECT_EQ(gp::validationCandidates(pop, 1, std::vector<std::size_t>{4}, library()),
            (std::vector<std::size_t>{4, 1}));
  EXPECT_EQ(gp::validationCandidates(pop, 2, std::vector<std::size_t>{2}, library()),
            (std::vector<std::size_t>{2, 3, 0}));  // 1 has the text of 2
  EXPECT_EQ(gp::validationCandidates(pop, 10, {}, library()).size(), 4u);
}

TEST(Validate, SimulatesEachGenomeOnceOnTheValidationSeeds) {
  const auto pop = evaluated({0.5, 0.9, 0.9}, {"<Home/>", "<Position/>", "<Position/>"});
  const auto seeds = gp::validationSeeds(3, 5);
  std::atomic<int> calls{0};
  std::set<std::uint64_t> seen;
  std::mutex m;
  const gp::FitnessFunction f = [&](const tinyxml2::XMLElement& e, std::uint64_t seed) {
    ++calls;
    std::lock_guard lock(m);
    seen.insert(seed);
    return test_support::stubFitness(e, seed);
  };
  gp::ValidationRecord record;
  EXPECT_EQ(gp::validate(pop, std::vector<std::size_t>{1, 2, 0}, record, f, seeds, 2, library()), 10u);
  EXPECT_EQ(calls.load(), 10);
  EXPECT_EQ(seen, std::set<std::uint64_t>(seeds.begin(), seeds.end()));
  ASSERT_EQ(record.size(), 2u);
  // What the record holds is the mean over the seeds of the framed genome.
  auto one = evaluated({0}, {"<Home/>"});
  gp::evaluatePopulation(one, test_support::stubFitness, seeds, 1, library());
  const gp::Validated& home = record.at(one[0].genome.text(library()));
  EXPECT_EQ(home.fitness, one[0].fitness);
  EXPECT_EQ(home.normalised, one[0].normalised);
  EXPECT_EQ(home.delivered, 1.0);
  // Already validated: nothing is simulated again.
  EXPECT_EQ(gp::validate(pop, std::vector<std::size_t>{0, 1}, record, f, seeds, 2, library()), 0u);
  EXPECT_EQ(calls.load(), 10);
}

TEST(ClearlyBetter, NeedsThePairedDifferenceToExceedZStandardErrors) {
  const gp::Validated base{0.5, 0.5, 2, {0.4, 0.5, 0.6, 0.5}};
  // Differences 0.1, 0.1, 0.1, 0.1: no noise, better at any z.
  EXPECT_TRUE(gp::clearlyBetter({0.6, 0.6, 2, {0.5, 0.6, 0.7, 0.6}}, base, 3.0));
  // Differences 0.3, -0.1, 0.1, -0.1: mean 0.05, sd 0.1915, se 0.0957 (z = 0.52).
  EXPECT_FALSE(gp::clearlyBetter({0.55, 0.55, 2, {0.7, 0.4, 0.7, 0.4}}, base, 0.6));
  EXPECT_TRUE(gp::clearlyBetter({0.55, 0.55, 2, {0.7, 0.4, 0.7, 0.4}}, base, 0.5 * 0.05 / 0.0957));
  // Differences 0.2, 0.1, 0.15, 0.05: mean 0.125, se 0.0323 (z = 3.87).
  const gp::Validated better{0.625, 0.625, 2, {0.6, 0.6, 0.75, 0.55}};
  EXPECT_TRUE(gp::clearlyBetter(better, base, gp::kSeedReplacementZ));
  EXPECT_FALSE(gp::clearlyBetter(better, base, 4.0));
  // Equal, or worse: never.
  EXPECT_FALSE(gp::clearlyBetter(base, base, 0.0));
  EXPECT_FALSE(gp::clearlyBetter({0.4, 0.4, 2, {0.3, 0.4, 0.5, 0.4}}, base, 0.0));
  // Without per-seed values: the means.
  EXPECT_TRUE(gp::clearlyBetter({0.51, 0.51, 2, {}}, {0.5, 0.5, 2, {}}, 3.0));
  EXPECT_FALSE(gp::clearlyBetter({0.5, 0.5, 2, {}}, {0.5, 0.5, 2, {}}, 3.0));
}

gp::GpConfig validatingConfig(int generations, int threads, bool simplify = false) {
  gp::GpConfig c = test_support::smallValidatedConfig(generations, threads);
  c.simplify = simplify;
  return c;
}

gp::RunOutcome run(const fs::path& dir, const gp::GpConfig& config, bool resume,
                   std::function<bool(const gp::GenerationSummary&)> on_generation = {}) {
  return test_support::runWithStub(dir, config, resume, std::move(on_generation));
}

std::vector<std::string> csvLines(const fs::path& dir) {
  const std::string csv = readFile(dir / "generations.csv");
  std::vector<std::string> lines;
  for (std::size_t p = 0, q; (q = csv.find('\n', p)) != std::string::npos; p = q + 1) lines.push_back(csv.substr(p, q - p));
  return lines;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else out.back().push_back(c);
  }
  return out;
}

TEST(ValidatedRun, BestIsTheBestOnTheValidationSeedsAndTheTableSaysSo) {
  const fs::path dir = freshDir("validated");
  const gp::GpConfig c = validatingConfig(5, 2);
  std::vector<gp::GenerationSummary> seen;
  ASSERT_TRUE(run(dir, c, false, [&](const gp::GenerationSummary& s) {
                seen.push_back(s);
                return true;
              }).ok);
  ASSERT_EQ(seen.size(), 5u);

  // Every genome that was ever a candidate, validated by hand on the run's validation seeds.
  const auto seeds = gp::validationSeeds(c.seed, c.validation_seeds);
  double bestValidation = -1e300;
  std::string bestText;
  std::uint64_t validationRuns = 0;
  gp::ValidationRecord record;
  for (int g = 0; g < 5; ++g) {
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile((dir / gp::populationFileName(g)).c_str()), tinyxml2::XML_SUCCESS);
    std::vector<gp::Individual> pop;
    for (const auto* i = doc.RootElement()->FirstChildElement("individual"); i; i = i->NextSiblingElement()) {
      gp::Individual ind;
      ind.genome = gp::Genome(*i->FirstChildElement());
      pop.push_back(std::move(ind));
    }
    // The population file's fitness values (rounded) are not exact enough to rank: evaluate again.
    gp::evaluatePopulation(pop, test_support::stubFitness, gp::evaluationSeeds(c.seed, g, c.evals), 1, library());
    const auto candidates = gp::validationCandidates(pop, c.validation_top, {}, library());
    validationRuns += gp::validate(pop, candidates, record, test_support::stubFitness, seeds, 1, library());
    for (std::size_t i : candidates) {
      const double v = record.at(pop[i].genome.text(library())).fitness;
      if (v > bestValidation) bestValidation = v, bestText = pop[i].genome.text(library());
    }
    EXPECT_NEAR(seen[g].validation_fitness, bestValidation, 1e-12) << g;
    EXPECT_EQ(seen[g].validation_evaluations, validationRuns) << g;
    EXPECT_TRUE(seen[g].validation);
    EXPECT_NE(doc.RootElement()->Attribute("validation_seeds"), nullptr);
  }
  EXPECT_EQ(record.at(bestText).delivered, seen[4].validation_delivered);

  // best.xml holds that genome, and its comment gives the validation figures.
  bt::Diagnostics out;
  const auto best = xml::readTreeFile((dir / "best.xml").string(), library(), out);
  ASSERT_TRUE(best) << bt::formatAll(out);
  const gp::Genome inBest(*gp::evolvedPart(*best->mainBody()));
  EXPECT_EQ(inBest.text(library()), bestText);
  char note[128];
  std::snprintf(note, sizeof note, "on the 4 validation runs: fitness %.6f", bestValidation);
  EXPECT_NE(readFile(dir / "best.xml").find(note), std::string::npos) << readFile(dir / "best.xml");

  // generations.csv: the new columns after the old ones.
  const auto lines = csvLines(dir);
  ASSERT_EQ(lines.size(), 6u);
  const auto header = fields(lines[0]);
  ASSERT_EQ(header.size(), 21u);
  EXPECT_EQ(header[9], "seconds");
  EXPECT_EQ(header[11], "validation_fitness");
  EXPECT_EQ(header[15], "fitness_sd");
  EXPECT_EQ(header[20], "normalised_max");
  const auto last = fields(lines[5]);
  char v[32];
  std::snprintf(v, sizeof v, "%.6f", bestValidation);
  EXPECT_EQ(last[11], v);
  EXPECT_EQ(last[14], std::to_string(validationRuns));
}

TEST(ValidatedRun, ARunWithoutValidationLeavesTheValidationColumnsEmpty) {
  const fs::path dir = freshDir("unvalidated");
  gp::GpConfig c = validatingConfig(2, 2);
  c.validation_top = c.validation_seeds = 0;
  ASSERT_TRUE(run(dir, c, false).ok);
  const auto last = fields(csvLines(dir)[2]);
  ASSERT_EQ(last.size(), 21u);
  EXPECT_EQ(last[11], "");
  EXPECT_EQ(last[12], "");
  EXPECT_EQ(last[13], "");
  EXPECT_EQ(last[14], "0");
  EXPECT_EQ(readFile(dir / "best.xml").find("validation"), std::string::npos);
}

TEST(ValidatedRun, ASeedTreeIsAlwaysValidatedSoBestIsNeverWorseThanIt) {
  const fs::path dir = freshDir("validated_seed");
  gp::GpConfig c = validatingConfig(3, 2);
  bt::Diagnostics out;
  c.seed_tree = gp::readSeedTree(std::string(SWARMBT_SOURCE_DIR) + "/examples/gp/seed.xml", library(), out);
  ASSERT_TRUE(c.seed_tree) << bt::formatAll(out);
  c.max_depth = 10;
  std::vector<gp::GenerationSummary> seen;
  ASSERT_TRUE(run(dir, c, false, [&](const gp::GenerationSummary& s) {
                seen.push_back(s);
                return true;
              }).ok);
  auto seed = evaluated({0}, {c.seed_tree->text(library())});
  gp::evaluatePopulation(seed, test_support::stubFitness, gp::validationSeeds(c.seed, c.validation_seeds), 1,
                         library());
  for (const auto& s : seen) EXPECT_GE(s.validation_fitness, seed[0].fitness);
  // best.xml changed only for a genome clearly better than the one before (the seed first):
  // the state's record says which genomes were validated, with their per-seed values.
  const std::string state = readFile(dir / "state.xml");
  EXPECT_NE(state.find(" validation_runs=\""), std::string::npos);
  EXPECT_NE(state.find("<validated fitness="), std::string::npos);
}

TEST(ValidatedRun, TheBudgetStopsTheRunBeforeAGenerationCouldExceedIt) {
  const fs::path dir = freshDir("budget");
  gp::GpConfig c = validatingConfig(50, 2);
  c.budget = 150;  // a generation needs at most 12 * 3 + 2 * 4 = 44 simulations
  std::vector<gp::GenerationSummary> seen;
  const auto outcome = run(dir, c, false, [&](const gp::GenerationSummary& s) {
    seen.push_back(s);
    return true;
  });
  ASSERT_TRUE(outcome.ok) << outcome.error;
  EXPECT_TRUE(outcome.budget_reached);
  ASSERT_FALSE(seen.empty());
  const auto used = [](const gp::GenerationSummary& s) { return s.evaluations + s.validation_evaluations; };
  EXPECT_LE(used(seen.back()), 150u);
  EXPECT_GT(used(seen.back()) + 44, 150u);  // one more generation could have gone past it
  if (seen.size() > 1) {
    EXPECT_LE(used(seen[seen.size() - 2]) + 44, 150u);
  }
  EXPECT_EQ(outcome.last_generation, static_cast<int>(seen.size()) - 1);
  // Resuming the finished run adds nothing.
  const auto again = run(dir, c, true);
  ASSERT_TRUE(again.ok) << again.error;
  EXPECT_TRUE(again.budget_reached);
  EXPECT_EQ(again.last_generation, outcome.last_generation);
  EXPECT_EQ(csvLines(dir).size(), seen.size() + 1);
}

TEST(ValidatedRun, ARunMadeBeforeTheNewColumnsResumesWithThemEmpty) {
  // The two earlier formats: ten columns (up to seconds), and fifteen (up to validation_evaluations).
  for (const bool ten : {true, false}) {
    SCOPED_TRACE(ten ? "ten columns" : "fifteen columns");
    const fs::path dir = freshDir(ten ? "old_columns10" : "old_columns15");
    gp::GpConfig c = validatingConfig(2, 1);
    c.validation_top = c.validation_seeds = 0;
    ASSERT_TRUE(run(dir, c, false).ok);
    // Make it look like a run of the earlier format in the table and the state.
    const std::string spread = "(,[-0-9.]+){6}";
    auto cut = [&](std::string text) {
      return ten ? std::regex_replace(text, std::regex("(\\.[0-9]{3}),[0-9.]*,,,,[0-9]+" + spread), "$1")
                 : std::regex_replace(text, std::regex("(,,,[0-9]+)" + spread), "$1");
    };
    test_support::writeFile(dir / "state.xml", cut(readFile(dir / "state.xml")));
    ASSERT_EQ(readFile(dir / "state.xml").find(ten ? ",,," : "_max"), std::string::npos);
    c.generations = 3;
    ASSERT_TRUE(run(dir, c, true).ok);
    const auto lines = csvLines(dir);
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(fields(lines[1]).size(), 21u);
    EXPECT_EQ(lines[1].substr(lines[1].size() - 6), ",,,,,,");
    if (ten) EXPECT_EQ(lines[1].substr(lines[1].size() - 11), ",,,,,,,,,,,");
    else EXPECT_EQ(fields(lines[1])[14], "0");
    const auto last = fields(lines[3]);
    ASSERT_EQ(last.size(), 21u);
    EXPECT_EQ(last[14], "0");
    EXPECT_FALSE(last[20].empty());
  }
}

std::map<std::string, std::string> contents(const fs::path& dir) { return test_support::runFolderContents(dir); }

// With and without simplification of the offspring.
TEST(ValidatedRun, OneAndTwoThreadsAndAResumeGiveTheSameRun) {
  std::map<std::string, std::string> plain;
  for (const bool simplify : {false, true}) {
    SCOPED_TRACE(simplify ? "simplify" : "no simplify");
    const std::string tag = simplify ? "s" : "";
    const fs::path one = freshDir("vthreads1" + tag), two = freshDir("vthreads2" + tag),
                   resumed = freshDir("vresumed" + tag);
    ASSERT_TRUE(run(one, validatingConfig(6, 1, simplify), false).ok);
    ASSERT_TRUE(run(two, validatingConfig(6, 2, simplify), false).ok);
    ASSERT_TRUE(run(resumed, validatingConfig(6, 2, simplify), false,
                    [](const gp::GenerationSummary& s) { return s.generation < 2; })
                    .ok);
    ASSERT_TRUE(run(resumed, validatingConfig(6, 1, simplify), true).ok);
    const auto a = contents(one);
    EXPECT_EQ(a.size(), 6u + 3u);
    EXPECT_EQ(a, contents(two));
    EXPECT_EQ(a, contents(resumed));
    // The record survives the resume (the validation_evaluations column above is the same).
    EXPECT_NE(a.at("state.xml").find("<validated "), std::string::npos);
    const std::string config = test_support::readFile(one / "config.xml");
    EXPECT_EQ(config.find("simplify=\"true\"") != std::string::npos, simplify) << config;
    if (simplify) EXPECT_NE(a, plain);  // simplification changed the run
    else plain = a;
  }
}

}  // namespace
}  // namespace swarmbt
