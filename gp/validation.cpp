#include "gp/validation.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "bt/random.h"

namespace swarmbt::gp {
namespace {
constexpr std::uint64_t kValidationStream = 0x76616c69;  // "vali"
}  // namespace

std::vector<std::uint64_t> seedStream(std::uint64_t master_seed, std::uint64_t stream, int count) {
  const std::uint64_t base = bt::Rng::derive(master_seed, stream);
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < count; ++k) seeds.push_back(bt::Rng::derive(base, static_cast<std::uint64_t>(k)));
  return seeds;
}

std::vector<std::uint64_t> validationSeeds(std::uint64_t master_seed, int count) {
  return seedStream(master_seed, kValidationStream, count);
}

bool overlaps(std::span<const std::uint64_t> seeds, std::span<const std::uint64_t> validation) {
  const std::set<std::uint64_t> v(validation.begin(), validation.end());
  return std::any_of(seeds.begin(), seeds.end(), [&](std::uint64_t s) { return v.count(s) > 0; });
}

bool clearlyBetter(const Validated& a, const Validated& b, double z) {
  const std::size_t n = a.runs.size();
  if (n < 2 || b.runs.size() != n) return a.fitness > b.fitness;
  double mean = 0;
  for (std::size_t k = 0; k < n; ++k) mean += a.runs[k] - b.runs[k];
  mean /= static_cast<double>(n);
  double var = 0;
  for (std::size_t k = 0; k < n; ++k) var += (a.runs[k] - b.runs[k] - mean) * (a.runs[k] - b.runs[k] - mean);
  const double se = std::sqrt(var / static_cast<double>(n - 1) / static_cast<double>(n));
  return mean > z * se;
}

std::vector<std::size_t> validationCandidates(const std::vector<Individual>& evaluated, int top,
                                              std::span<const std::size_t> always,
                                              const xml::BehaviourLibrary& library) {
  std::vector<std::size_t> order(evaluated.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return evaluated[a].fitness > evaluated[b].fitness; });
  std::vector<std::size_t> chosen;
  std::set<std::string> texts;
  for (std::size_t i : always)
    if (i < evaluated.size() && texts.insert(evaluated[i].genome.text(library)).second) chosen.push_back(i);
  int added = 0;
  for (std::size_t i : order) {
    if (added >= top) break;
    if (texts.insert(evaluated[i].genome.text(library)).second) chosen.push_back(i), ++added;
  }
  return chosen;
}

std::uint64_t validate(const std::vector<Individual>& evaluated, std::span<const std::size_t> candidates,
                       ValidationRecord& record, const FitnessFunction& fitness,
                       std::span<const std::uint64_t> seeds, int threads, const xml::BehaviourLibrary& library,
                       SimulationFarm* farm) {
  std::vector<Individual> pending;
  std::set<std::string> queued;
  for (std::size_t i : candidates) {
    const std::string text = evaluated[i].genome.text(library);
    if (!record.count(text) && queued.insert(text).second) pending.push_back(evaluated[i]);
  }
  if (pending.empty()) return 0;
  std::vector<std::vector<double>> perSeed;
  const std::uint64_t runs = evaluatePopulation(pending, fitness, seeds, threads, library, &perSeed, farm);
  for (std::size_t i = 0; i < pending.size(); ++i)
    record.emplace(pending[i].genome.text(library),
                   Validated{pending[i].fitness, pending[i].normalised, pending[i].delivered, std::move(perSeed[i])});
  return runs;
}

}  // namespace swarmbt::gp
