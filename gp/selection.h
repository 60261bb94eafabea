#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include "bt/random.h"

namespace swarmbt::gp {

/// Covariant parsimony pressure (thesis eq 5.2): c = Cov(l, f) / Var(l) over the population,
/// l the sizes and f the fitnesses (population moments); 0 when Var(l) = 0.
double parsimonyCoefficient(std::span<const double> sizes, std::span<const double> fitness);

/// Adjusted fitness f' = f − c·l (thesis eq 5.1), which guides selection only.
std::vector<double> adjustedFitness(std::span<const double> sizes, std::span<const double> fitness, double c);

/// Linear rank selection probabilities (thesis §5.2.3): ranked by score from the worst
/// (rank 1) to the best (rank N), individual i is chosen with probability rank_i / (N(N+1)/2).
/// Tied scores share the mean of their ranks.
std::vector<double> rankProbabilities(std::span<const double> score);

/// Draws one index with the given probabilities (one uniform draw; the last index takes any
/// rounding remainder).
std::size_t drawIndex(std::span<const double> probabilities, bt::Rng& rng);

/// Indices of the `count` best scores, best first; ties go to the lower index.
std::vector<std::size_t> bestIndices(std::span<const double> score, std::size_t count);

}  // namespace swarmbt::gp
