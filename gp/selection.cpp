#include "gp/selection.h"

#include <algorithm>
#include <numeric>

namespace swarmbt::gp {

double parsimonyCoefficient(std::span<const double> sizes, std::span<const double> fitness) {
  const std::size_t n = std::min(sizes.size(), fitness.size());
  if (n == 0) return 0.0;
  double mean_l = 0, mean_f = 0;
  for (std::size_t i = 0; i < n; ++i) mean_l += sizes[i], mean_f += fitness[i];
  mean_l /= static_cast<double>(n);
  mean_f /= static_cast<double>(n);
  double cov = 0, var = 0;
  for (std::size_t i = 0; i < n; ++i) {
    cov += (sizes[i] - mean_l) * (fitness[i] - mean_f);
    var += (sizes[i] - mean_l) * (sizes[i] - mean_l);
  }
  if (var == 0.0) return 0.0;
  return cov / var;  // the 1/n of both moments cancels
}

std::vector<double> adjustedFitness(std::span<const double> sizes, std::span<const double> fitness, double c) {
  std::vector<double> out(fitness.size());
  for (std::size_t i = 0; i < fitness.size(); ++i) out[i] = fitness[i] - c * sizes[i];
  return out;
}

std::vector<double> rankProbabilities(std::span<const double> score) {
  const std::size_t n = score.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return score[a] < score[b]; });
  std::vector<double> p(n);
  const double total = static_cast<double>(n) * static_cast<double>(n + 1) / 2.0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && score[order[j + 1]] == score[order[i]]) ++j;
    const double rank = (static_cast<double>(i + 1) + static_cast<double>(j + 1)) / 2.0;  // ranks i+1..j+1
    for (std::size_t k = i; k <= j; ++k) p[order[k]] = rank / total;
    i = j + 1;
  }
  return p;
}

std::size_t drawIndex(std::span<const double> probabilities, bt::Rng& rng) {
  const double u = rng.uniform();
  double cumulative = 0;
  for (std::size_t i = 0; i < probabilities.size(); ++i) {
    cumulative += probabilities[i];
    if (u < cumulative) return i;
  }
  return probabilities.empty() ? 0 : probabilities.size() - 1;
}

std::vector<std::size_t> bestIndices(std::span<const double> score, std::size_t count) {
  std::vector<std::size_t> order(score.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return score[a] > score[b]; });
  order.resize(std::min(count, order.size()));
  return order;
}

}  // namespace swarmbt::gp
