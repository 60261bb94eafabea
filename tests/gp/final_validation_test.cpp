// Final validation (gp/final_validation.h): the final seeds, the leaders, the choice, and a run
// that ends by choosing best.xml among its leaders on fresh seeds: what best.xml, the table
// and the progress say, the budget's room for it, and the same run on 1 and 2 threads, across
// a resume and across an extension of the finished run.
#include "gp/final_validation.h"

#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "gp/frame.h"
#include "gp/run.h"
#include "gp_fixture.h"
#include "xml/builder.h"

namespace swarmbt {
namespace {

namespace fs = std::filesystem;
using test_support::freshDir;
using test_support::library;
using test_support::readFile;

TEST(FinalSeeds, AreFixedDistinctAndDisjointFromValidationAndTrainingSeeds) {
  const auto f = gp::finalSeeds(1, 32);
  ASSERT_EQ(f.size(), 32u);
  EXPECT_EQ(f, gp::finalSeeds(1, 32));
  EXPECT_NE(f, gp::finalSeeds(2, 32));
  EXPECT_EQ(std::set<std::uint64_t>(f.begin(), f.end()).size(), 32u);
  for (std::uint64_t master = 1; master <= 10; ++master) {
    const auto fin = gp::finalSeeds(master, 32);
    ASSERT_FALSE(gp::overlaps(fin, gp::validationSeeds(master, 16))) << master;
    for (int g = 0; g < 1000; ++g) ASSERT_FALSE(gp::overlaps(gp::evaluationSeeds(master, g, 2), fin)) << master << " " << g;
  }
}

gp::Leader leader(const std::string& tree, double validation, bool pinned = false) {
  std::string error;
  gp::Leader l;
  l.individual.genome = *gp::Genome::parse(tree, &error);
  l.validation.fitness = validation;
  l.pinned = pinned;
  return l;
}

std::vector<std::string> names(const std::vector<gp::Leader>& leaders) {
  std::vector<std::string> out;
  for (const auto& l : leaders) out.push_back(l.individual.genome.top().Name());
  return out;
}

TEST(AdmitLeader, KeepsTheTopDistinctGenomesBestFirstAndThePinnedSeed) {
  std::vector<gp::Leader> leaders;
  gp::admitLeader(leaders, leader("<Home/>", 0.5, true), 2, library());
  gp::admitLeader(leaders, leader("<Position/>", 0.6), 2, library());
  gp::admitLeader(leaders, leader("<Stop/>", 0.7), 2, library());
  EXPECT_EQ(names(leaders), (std::vector<std::string>{"Home", "Stop", "Position"}));
  // Not better than the last of the top two: stays out; a tie keeps the earlier leader.
  gp::admitLeader(leaders, leader("<Exploration/>", 0.55), 2, library());
  gp::admitLeader(leaders, leader("<Attraction arg0=\"1.000\"/>", 0.6), 2, library());
  EXPECT_EQ(names(leaders), (std::vector<std::string>{"Home", "Stop", "Position"}));
  // Better: in, and the last unpinned one out; the pinned seed stays even though it is worse.
  gp::admitLeader(leaders, leader("<Exploration/>", 0.8), 2, library());
  EXPECT_EQ(names(leaders), (std::vector<std::string>{"Home", "Exploration", "Stop"}));
  // A genome already there is not admitted twice.
  gp::admitLeader(leaders, leader("<Exploration/>", 0.9), 2, library());
  gp::admitLeader(leaders, leader("<Home/>", 0.95), 2, library());
  EXPECT_EQ(names(leaders), (std::vector<std::string>{"Home", "Exploration", "Stop"}));
  EXPECT_DOUBLE_EQ(leaders[1].validation.fitness, 0.8);
}

TEST(FinalChoice, TheHighestMeanOverValidationAndFinalRunsTogether) {
  std::vector<gp::Leader> leaders{leader("<Home/>", 0.9), leader("<Stop/>", 0.6), leader("<Position/>", 0.7)};
  leaders[0].validation.runs = {0.9, 0.9};
  leaders[1].validation.runs = {0.6, 0.6};
  leaders[2].validation.runs = {0.7, 0.7};
  gp::ValidationRecord record;
  auto key = [&](std::size_t i) { return leaders[i].individual.genome.text(library()); };
  // Pooled over 2 + 4 runs: Home (0.9·2 + 0.5·4)/6 = 0.633, Stop (0.6·2 + 0.7·4)/6 = 0.667,
  // Position (0.7·2 + 0.65·4)/6 = 0.667 (a tie: the earlier leader).
  record[key(0)] = {0.5, 0.5, 1, {0.5, 0.5, 0.5, 0.5}};
  record[key(1)] = {0.7, 0.7, 1, {0.7, 0.7, 0.7, 0.7}};
  record[key(2)] = {0.65, 0.65, 1, {0.65, 0.65, 0.65, 0.65}};
  EXPECT_NEAR(gp::pooledFitness(leaders[0].validation, record[key(0)]), 3.8 / 6, 1e-12);
  EXPECT_EQ(gp::finalChoice(leaders, record, library()), std::optional<std::size_t>(1));
  record[key(2)] = {0.66, 0.66, 1, {0.66, 0.66, 0.66, 0.66}};
  EXPECT_EQ(gp::finalChoice(leaders, record, library()), std::optional<std::size_t>(2));
  EXPECT_EQ(gp::finalChoice({}, record, library()), std::nullopt);
}

gp::GpConfig finalConfig(int generations, int threads) {
  gp::GpConfig c = test_support::smallValidatedConfig(generations, threads);
  c.final_top = 3;
  c.final_seeds = 6;
  return c;
}

gp::RunOutcome run(const fs::path& dir, const gp::GpConfig& config, bool resume,
                   std::function<bool(const gp::GenerationSummary&)> on_generation = {}) {
  return test_support::runWithStub(dir, config, resume, std::move(on_generation));
}

std::string evolvedText(const fs::path& best) {
  bt::Diagnostics out;
  const auto doc = xml::readTreeFile(best.string(), library(), out);
  EXPECT_TRUE(doc) << bt::formatAll(out);
  return doc ? gp::Genome(*gp::evolvedPart(*doc->mainBody())).text(library()) : "";
}

TEST(FinalValidatedRun, TheLastGenerationChoosesBestAmongTheLeadersOnTheFinalSeeds) {
  const fs::path dir = freshDir("final");
  const gp::GpConfig c = finalConfig(5, 2);
  std::vector<gp::GenerationSummary> seen;
  std::string provisional;
  ASSERT_TRUE(run(dir, c, false, [&](const gp::GenerationSummary& s) {
                seen.push_back(s);
                if (s.generation == 3) provisional = readFile(dir / "best.xml");
                return true;
              }).ok);
  ASSERT_EQ(seen.size(), 5u);
  for (int g = 0; g < 4; ++g) EXPECT_FALSE(seen[g].finalised) << g;
  ASSERT_TRUE(seen[4].finalised);
  EXPECT_NE(provisional.find("the best controller so far"), std::string::npos);

  // The state's leaders, simulated by hand on the final seeds, and the best pooled mean.
  std::string why;
  const auto st = gp::readRunState(dir.string(), library(), &why);
  ASSERT_TRUE(st) << why;
  ASSERT_EQ(st->leaders.size(), 3u);
  for (std::size_t i = 1; i < st->leaders.size(); ++i)
    EXPECT_GE(st->leaders[i - 1].validation.fitness, st->leaders[i].validation.fitness);
  std::vector<gp::Individual> finalists;
  for (const auto& l : st->leaders) finalists.push_back(l.individual);
  std::vector<std::vector<double>> runs;
  gp::evaluatePopulation(finalists, test_support::stubFitness, gp::finalSeeds(c.seed, c.final_seeds), 1, library(),
                         &runs);
  std::size_t best = 0;
  double bestPooled = -1e300;
  for (std::size_t i = 0; i < finalists.size(); ++i) {
    const gp::Validated f{finalists[i].fitness, finalists[i].normalised, finalists[i].delivered, runs[i]};
    const double pooled = gp::pooledFitness(st->leaders[i].validation, f);
    if (pooled > bestPooled) best = i, bestPooled = pooled;
  }
  EXPECT_EQ(st->final_choice, static_cast<int>(best));
  EXPECT_EQ(evolvedText(dir / "best.xml"), finalists[best].genome.text(library()));
  EXPECT_NEAR(seen[4].final_runs.fitness, finalists[best].fitness, 1e-12);
  EXPECT_EQ(seen[4].finalists, 3);
  // The table's validation figures are best.xml's, and its simulations include the final ones.
  EXPECT_DOUBLE_EQ(seen[4].validation_fitness, st->leaders[best].validation.fitness);
  // (the last generation's validation, at most 2 * 4, and the final, 3 * 6)
  const auto lastValidations = seen[4].validation_evaluations - seen[3].validation_evaluations;
  EXPECT_GE(lastValidations, 3u * 6u);
  EXPECT_LE(lastValidations, 3u * 6u + 2u * 4u);
  const std::string text = readFile(dir / "best.xml");
  char note[160];
  std::snprintf(note, sizeof note, "on the 6 final runs (seeds nothing was chosen on): fitness %.6f",
                finalists[best].fitness);
  EXPECT_NE(text.find(note), std::string::npos) << text;
  EXPECT_NE(text.find("the final choice: generation " + std::to_string(st->leaders[best].generation) +
                      ", individual " + std::to_string(st->leaders[best].index)),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("chosen among 3 leaders by the mean over both"), std::string::npos);
  // Resuming the complete run changes nothing.
  const auto before = test_support::runFolderContents(dir);
  ASSERT_TRUE(run(dir, c, true).ok);
  EXPECT_EQ(test_support::runFolderContents(dir), before);
}

TEST(FinalValidatedRun, ASeededRunPinsTheSeedAndReportsItsFigures) {
  const fs::path dir = freshDir("final_seed");
  gp::GpConfig c = finalConfig(3, 1);
  bt::Diagnostics out;
  c.seed_tree = gp::readSeedTree(std::string(SWARMBT_SOURCE_DIR) + "/examples/gp/seed.xml", library(), out);
  ASSERT_TRUE(c.seed_tree) << bt::formatAll(out);
  c.max_depth = 10;
  std::vector<gp::GenerationSummary> seen;
  ASSERT_TRUE(run(dir, c, false, [&](const gp::GenerationSummary& s) {
                seen.push_back(s);
                return true;
              }).ok);
  std::string why;
  const auto st = gp::readRunState(dir.string(), library(), &why);
  ASSERT_TRUE(st) << why;
  ASSERT_EQ(st->leaders.size(), 4u);  // the top 3 and the seed
  const std::string seedText = c.seed_tree->text(library());
  EXPECT_TRUE(st->leaders[0].pinned);
  EXPECT_EQ(st->leaders[0].individual.genome.text(library()), seedText);
  const gp::Validated& seedValidation = st->validated.at(seedText);
  for (const auto& s : seen) {
    EXPECT_TRUE(s.seeded);
    EXPECT_DOUBLE_EQ(s.seed_validation.fitness, seedValidation.fitness);
  }
  ASSERT_TRUE(seen.back().seed_final);
  EXPECT_DOUBLE_EQ(seen.back().seed_final->fitness, st->final_validated.at(seedText).fitness);
  char note[200];
  std::snprintf(note, sizeof note, "; the seed tree: fitness %.6f", seedValidation.fitness);
  EXPECT_NE(readFile(dir / "best.xml").find(note), std::string::npos) << readFile(dir / "best.xml");
}

TEST(FinalValidatedRun, TheBudgetKeepsRoomForTheFinalSimulations) {
  const fs::path dir = freshDir("final_budget");
  gp::GpConfig c = finalConfig(50, 2);
  c.budget = 200;  // a generation needs at most 12 * 3 + 2 * 4 = 44 simulations, the final 3 * 6 = 18
  std::vector<gp::GenerationSummary> seen;
  const auto outcome = run(dir, c, false, [&](const gp::GenerationSummary& s) {
    seen.push_back(s);
    return true;
  });
  ASSERT_TRUE(outcome.ok) << outcome.error;
  EXPECT_TRUE(outcome.budget_reached);
  ASSERT_GE(seen.size(), 2u);
  const auto used = [](const gp::GenerationSummary& s) { return s.evaluations + s.validation_evaluations; };
  EXPECT_LE(used(seen.back()), 200u);
  EXPECT_LE(used(seen[seen.size() - 2]) + 44 + 18, 200u);  // the last generation had room for itself and the final
  EXPECT_TRUE(seen.back().finalised);
  for (std::size_t i = 0; i + 1 < seen.size(); ++i) EXPECT_FALSE(seen[i].finalised) << i;
}

TEST(FinalValidatedRun, OneAndTwoThreadsAResumeAndAnExtensionGiveTheSameRun) {
  const fs::path one = freshDir("fthreads1"), two = freshDir("fthreads2"), resumed = freshDir("fresumed"),
                 extended = freshDir("fextended");
  ASSERT_TRUE(run(one, finalConfig(6, 1), false).ok);
  ASSERT_TRUE(run(two, finalConfig(6, 2), false).ok);
  ASSERT_TRUE(run(resumed, finalConfig(6, 2), false, [](const gp::GenerationSummary& s) { return s.generation < 2; }).ok);
  ASSERT_TRUE(run(resumed, finalConfig(6, 1), true).ok);
  // A run complete at 4 generations, given 6: the same final choice as a run of 6 from the start.
  ASSERT_TRUE(run(extended, finalConfig(4, 1), false).ok);
  EXPECT_NE(readFile(extended / "best.xml").find("the final choice"), std::string::npos);
  ASSERT_TRUE(run(extended, finalConfig(6, 1), true).ok);
  const auto a = test_support::runFolderContents(one);
  EXPECT_EQ(a, test_support::runFolderContents(two));
  EXPECT_EQ(a, test_support::runFolderContents(resumed));
  EXPECT_EQ(evolvedText(extended / "best.xml"), evolvedText(one / "best.xml"));
  EXPECT_NE(a.at("state.xml").find("<leader "), std::string::npos);
  EXPECT_NE(a.at("state.xml").find("<final_validated "), std::string::npos);
}

/// A complete final-validated run (with lifetime fitness) whose state.xml had `from` replaced
/// by `to` once, resumed for one more generation.
gp::RunOutcome resumeTampered(const std::string& name, const std::string& from, const std::string& to) {
  const fs::path dir = freshDir(name);
  gp::GpConfig c = finalConfig(2, 1);
  c.lifetime_fitness = true;
  EXPECT_TRUE(run(dir, c, false).ok);
  const std::string state = readFile(dir / "state.xml");
  const std::string tampered = std::regex_replace(state, std::regex(from), to, std::regex_constants::format_first_only);
  EXPECT_NE(tampered, state) << "the pattern matched nothing";
  test_support::writeFile(dir / "state.xml", tampered);
  c.generations = 3;
  return run(dir, c, true);
}

TEST(FinalValidatedRun, AHostileStateIsAnErrorNamingWhat) {
  auto out = resumeTampered("final_choice", "final_choice=\"[0-9]+\"", "final_choice=\"7\"");
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find("state.xml: final_choice does not name one of its leaders"), std::string::npos) << out.error;
  out = resumeTampered("final_leader", "<leader ([^>]*)validation_fitness=\"[^\"]*\"", "<leader $1validation_fitness=\"nan\"");
  EXPECT_FALSE(out.ok);
  EXPECT_TRUE(std::regex_search(out.error, std::regex("state\\.xml: line [0-9]+: a malformed <leader>"))) << out.error;
  out = resumeTampered("final_record", "<final_validated fitness=\"[^\"]*\"", "<final_validated fitness=\"x\"");
  EXPECT_FALSE(out.ok);
  EXPECT_TRUE(std::regex_search(out.error, std::regex("line [0-9]+: a malformed <final_validated>"))) << out.error;
  out = resumeTampered("final_lifetime", "<lifetime runs=\"[0-9]+\"", "<lifetime runs=\"0\"");
  EXPECT_FALSE(out.ok);
  EXPECT_TRUE(std::regex_search(out.error, std::regex("line [0-9]+: a malformed <lifetime>"))) << out.error;
  out = resumeTampered("final_missing", "  <final_validated [^>]*>[\\s\\S]*?</final_validated>\n", "");
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find("a leader of the final choice has no final figures"), std::string::npos) << out.error;
}

TEST(FinalValidationConfig, IsReadWrittenAndChecked) {
  const fs::path dir = freshDir("final_config");
  test_support::writeFile(dir / "c.xml",
                          "<evolution>\n  <validation top=\"2\" seeds=\"16\"/>\n  <final_validation top=\"4\" "
                          "seeds=\"32\"/>\n</evolution>\n");
  bt::Diagnostics out;
  const auto c = gp::readConfigFile((dir / "c.xml").string(), out);
  ASSERT_TRUE(c) << bt::formatAll(out);
  EXPECT_EQ(c->final_top, 4);
  EXPECT_EQ(c->final_seeds, 32);
  EXPECT_NE(gp::writeConfigText(*c, library()).find("  <final_validation top=\"4\" seeds=\"32\"/>\n"),
            std::string::npos);
  // Off: not written at all (a configuration without it writes what it always did).
  EXPECT_EQ(gp::writeConfigText(gp::thesisConfig(), library()).find("final_validation"), std::string::npos);

  gp::GpConfig bad = gp::thesisConfig();
  bad.final_top = 4;
  bt::Diagnostics problems;
  EXPECT_FALSE(gp::checkConfig(bad, problems, "c.xml"));
  ASSERT_EQ(problems.size(), 2u) << bt::formatAll(problems);
  EXPECT_EQ(problems[0].format(),
            "c.xml: final_validation needs both top and seeds above 0 (or both 0: none), got top 4 and seeds 0");
  EXPECT_EQ(problems[1].format(),
            "c.xml: final_validation chooses among validated genomes: it needs <validation top=... seeds=...>");
}

}  // namespace
}  // namespace swarmbt
