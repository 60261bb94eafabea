// Rank selection, elitism and covariant parsimony pressure, against hand computations.
#include "gp/selection.h"

#include <gtest/gtest.h>

#include <vector>

namespace swarmbt {
namespace {

TEST(ParsimonyTest, CoefficientIsCovarianceOverVarianceOfTheSizes) {
  // l = 2, 4, 6, 8; f = 1, 3, 2, 6. Means 5 and 3. Deviations l: -3 -1 1 3; f: -2 0 -1 3.
  // Cov = (6 + 0 - 1 + 9) / 4 = 3.5; Var = (9 + 1 + 1 + 9) / 4 = 5; c = 0.7.
  const std::vector<double> l{2, 4, 6, 8}, f{1, 3, 2, 6};
  EXPECT_NEAR(gp::parsimonyCoefficient(l, f), 0.7, 1e-12);
  // f' = f - 0.7 l = -0.4, 0.2, -2.2, 0.4
  const auto adjusted = gp::adjustedFitness(l, f, 0.7);
  const std::vector<double> expected{-0.4, 0.2, -2.2, 0.4};
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(adjusted[i], expected[i], 1e-12);
}

TEST(ParsimonyTest, NegativeWhenLargerTreesAreWorse) {
  // l = 1, 3; f = 2, 1: Cov = -0.5, Var = 1, c = -0.5.
  EXPECT_NEAR(gp::parsimonyCoefficient(std::vector<double>{1, 3}, std::vector<double>{2, 1}), -0.5, 1e-12);
}

TEST(ParsimonyTest, ZeroWhenAllSizesAreEqual) {
  EXPECT_EQ(gp::parsimonyCoefficient(std::vector<double>{5, 5, 5}, std::vector<double>{1, 2, 3}), 0.0);
  EXPECT_EQ(gp::parsimonyCoefficient(std::vector<double>{}, std::vector<double>{}), 0.0);
}

TEST(RankSelectionTest, ProbabilityIsRankOverTheSumOfRanks) {
  // Scores 0.5, -1, 3, 2: ranks 2, 1, 4, 3 out of a total 10.
  const auto p = gp::rankProbabilities(std::vector<double>{0.5, -1, 3, 2});
  ASSERT_EQ(p.size(), 4u);
  EXPECT_NEAR(p[0], 0.2, 1e-12);
  EXPECT_NEAR(p[1], 0.1, 1e-12);
  EXPECT_NEAR(p[2], 0.4, 1e-12);
  EXPECT_NEAR(p[3], 0.3, 1e-12);
}

TEST(RankSelectionTest, TiedScoresShareTheirMeanRank) {
  // Scores 1, 2, 2, 0: ranks 2, 3.5, 3.5, 1 of 10.
  const auto p = gp::rankProbabilities(std::vector<double>{1, 2, 2, 0});
  EXPECT_NEAR(p[0], 0.2, 1e-12);
  EXPECT_NEAR(p[1], 0.35, 1e-12);
  EXPECT_NEAR(p[2], 0.35, 1e-12);
  EXPECT_NEAR(p[3], 0.1, 1e-12);
}

TEST(RankSelectionTest, DrawsFollowTheProbabilities) {
  const std::vector<double> scores{10, 30, 20, 40, 0};  // ranks 2 4 3 5 1 of 15
  const auto p = gp::rankProbabilities(scores);
  bt::Rng rng(2024);
  std::vector<int> counts(5);
  const int draws = 150000;
  for (int i = 0; i < draws; ++i) ++counts[gp::drawIndex(p, rng)];
  const double expected[] = {2.0 / 15, 4.0 / 15, 3.0 / 15, 5.0 / 15, 1.0 / 15};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(counts[i] / static_cast<double>(draws), expected[i], 0.005) << i;
}

TEST(RankSelectionTest, DrawIndexMapsUniformDrawsOntoCumulativeProbabilities) {
  // A generator whose next uniform() is known: u = 0.7 falls in the third bin of 0.2/0.3/0.5.
  const std::vector<double> p{0.2, 0.3, 0.5};
  bt::Rng a(1), b(1);
  const double u = a.uniform();
  const std::size_t expected = u < 0.2 ? 0 : (u < 0.5 ? 1 : 2);
  EXPECT_EQ(gp::drawIndex(p, b), expected);
}

TEST(EliteTest, BestScoresFirstTiesToTheLowerIndex) {
  const std::vector<double> scores{1, 5, 3, 5, 2};
  EXPECT_EQ(gp::bestIndices(scores, 3), (std::vector<std::size_t>{1, 3, 2}));
  EXPECT_EQ(gp::bestIndices(scores, 0), (std::vector<std::size_t>{}));
  EXPECT_EQ(gp::bestIndices(scores, 9).size(), 5u);
}

}  // namespace
}  // namespace swarmbt
