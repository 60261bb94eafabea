#include "gp/generation.h"

#include <algorithm>
#include <cmath>

#include "gp/crossover.h"
#include "gp/initialisation.h"
#include "gp/mutation.h"
#include "gp/selection.h"

namespace swarmbt::gp {
namespace {

constexpr std::uint64_t kInitialisationStream = 0x696e6974;  // "init"
constexpr std::uint64_t kBreedingStream = 0x62726564;        // "bred"

Individual fresh(Genome genome, const char* origin, const PrimitiveSet& set) {
  Individual ind;
  ind.genome = std::move(genome);
  ind.genome.canonicalise(set.library());
  ind.origin = origin;
  ind.size = ind.genome.size();
  ind.depth = ind.genome.depth();
  return ind;
}

}  // namespace

std::uint64_t initialisationSeed(std::uint64_t master_seed) { return bt::Rng::derive(master_seed, kInitialisationStream); }

std::uint64_t breedingSeed(std::uint64_t master_seed, int generation) {
  return bt::Rng::derive(bt::Rng::derive(master_seed, kBreedingStream), static_cast<std::uint64_t>(generation));
}

Genome seedVariant(const Genome& seed, const GpConfig& config, const PrimitiveSet& set, bt::Rng& rng) {
  Genome v = seed;
  const std::string original = seed.text(set.library());
  for (int attempt = 0; attempt < 10; ++attempt) {
    switch (rng.uniformInt(0, 2)) {
      case 0: mutateParameters(v, set, rng); break;
      case 1: mutatePoint(v, set, rng); break;
      default: mutateSubtree(v, set, config.subtree_depth_max, config.max_depth, rng); break;
    }
    if (v.text(set.library()) != original) break;
  }
  return v;
}

std::vector<Individual> initialPopulation(const GpConfig& config, const PrimitiveSet& set, bt::Rng& rng) {
  std::vector<Individual> population;
  if (config.seed_tree) {
    population.push_back(fresh(*config.seed_tree, "seed", set));
    for (int i = 1; i < config.population; ++i)
      population.push_back(fresh(seedVariant(population[0].genome, config, set, rng), "variant", set));
    return population;
  }
  for (Genome& g : rampedHalfAndHalf(set, config.population, config.init_depth_min, config.init_depth_max, rng))
    population.push_back(fresh(std::move(g), "random", set));
  return population;
}

double parsimonyOf(const std::vector<Individual>& evaluated) {
  std::vector<double> sizes, fitness;
  for (const Individual& i : evaluated) sizes.push_back(i.size), fitness.push_back(i.fitness);
  return parsimonyCoefficient(sizes, fitness);
}

std::vector<Individual> nextGeneration(const std::vector<Individual>& evaluated, const GpConfig& config,
                                       const PrimitiveSet& set, bt::Rng& rng) {
  const std::size_t n = static_cast<std::size_t>(config.population);
  std::vector<double> sizes, fitness;
  for (const Individual& i : evaluated) sizes.push_back(i.size), fitness.push_back(i.fitness);
  const double c = parsimonyCoefficient(sizes, fitness);
  const std::vector<double> adjusted = adjustedFitness(sizes, fitness, c);
  const std::vector<double> p = rankProbabilities(adjusted);

  std::vector<Individual> next;
  for (std::size_t i : bestIndices(adjusted, std::min<std::size_t>(static_cast<std::size_t>(config.elite), n)))
    next.push_back(fresh(evaluated[i].genome, "elite", set));
  const auto wanted = static_cast<std::size_t>(std::max(0L, std::lround(config.crossover_fraction * static_cast<double>(n))));
  const std::size_t crossovers = std::min(wanted, n - next.size());
  for (std::size_t k = 0; k < crossovers; ++k) {
    const Genome& a = evaluated[drawIndex(p, rng)].genome;
    const Genome& b = evaluated[drawIndex(p, rng)].genome;
    Genome child = crossover(a, b, config.p_inner, config.max_depth, rng);
    if (rng.bernoulli(config.p_param)) mutateParameters(child, set, rng);
    if (rng.bernoulli(config.p_point)) mutatePoint(child, set, rng);
    if (rng.bernoulli(config.p_subtree)) mutateSubtree(child, set, config.subtree_depth_max, config.max_depth, rng);
    next.push_back(fresh(std::move(child), "crossover", set));
  }
  while (next.size() < n) next.push_back(fresh(evaluated[drawIndex(p, rng)].genome, "reproduction", set));
  return next;
}

}  // namespace swarmbt::gp
