#include "gp/generation.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "gp/crossover.h"
#include "gp/initialisation.h"
#include "gp/mutation.h"
#include "gp/selection.h"
#include "gp/simplification.h"
#include "gp/structure_mutation.h"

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

InsertShape insertShape(const GpConfig& config) {
  return config.insert == "rule" ? InsertShape::Rule : InsertShape::Subtree;
}

}  // namespace

std::uint64_t initialisationSeed(std::uint64_t master_seed) { return bt::Rng::derive(master_seed, kInitialisationStream); }

std::uint64_t breedingSeed(std::uint64_t master_seed, int generation) {
  return bt::Rng::derive(bt::Rng::derive(master_seed, kBreedingStream), static_cast<std::uint64_t>(generation));
}

Genome seedVariant(const Genome& seed, const GpConfig& config, const PrimitiveSet& set, bt::Rng& rng) {
  Genome v = seed;
  const std::string original = seed.text(set.library());
  // Insertion and deletion join the choice only when the configuration uses them.
  const bool structural = config.p_insert > 0 || config.p_delete > 0;
  for (int attempt = 0; attempt < 10; ++attempt) {
    switch (rng.uniformInt(0, structural ? 4 : 2)) {
      case 0: mutateParameters(v, set, rng); break;
      case 1: mutatePoint(v, set, rng); break;
      case 2: mutateSubtree(v, set, config.subtree_depth_max, config.max_depth, rng); break;
      case 3: mutateInsert(v, set, config.subtree_depth_max, config.max_depth, rng, insertShape(config)); break;
      default: mutateDelete(v, set, rng); break;
    }
    if (v.text(set.library()) != original) break;
  }
  return v;
}

std::vector<Individual> initialPopulation(const GpConfig& config, const PrimitiveSet& set, bt::Rng& rng) {
  std::vector<Individual> population;
  if (config.seed_tree) {
    population.push_back(fresh(*config.seed_tree, "seed", set));
    for (int i = 1; i < config.population; ++i) {
      Genome variant = seedVariant(population[0].genome, config, set, rng);
      if (config.simplify) simplify(variant, set.library());
      population.push_back(fresh(std::move(variant), "variant", set));
    }
    return population;
  }
  for (Genome& g : rampedHalfAndHalf(set, config.population, config.init_depth_min, config.init_depth_max, rng)) {
    if (config.simplify) simplify(g, set.library());
    population.push_back(fresh(std::move(g), "random", set));
  }
  return population;
}

double parsimonyOf(const std::vector<Individual>& evaluated, const GpConfig& config) {
  if (config.parsimony == "none") return 0.0;
  std::vector<double> sizes, fitness;
  for (const Individual& i : evaluated) sizes.push_back(i.size), fitness.push_back(i.fitness);
  return parsimonyCoefficient(sizes, fitness);
}

std::vector<Individual> nextGeneration(const std::vector<Individual>& evaluated, const GpConfig& config,
                                       const PrimitiveSet& set, bt::Rng& rng) {
  const std::size_t n = static_cast<std::size_t>(config.population);
  std::vector<double> sizes, fitness;
  for (const Individual& i : evaluated) sizes.push_back(i.size), fitness.push_back(i.fitness);
  const double c = parsimonyOf(evaluated, config);
  const std::vector<double> adjusted = adjustedFitness(sizes, fitness, c);
  const std::vector<double> p = rankProbabilities(adjusted);

  std::vector<Individual> next;
  std::set<std::string> texts;  // only kept with config.distinct
  // With config.distinct, an offspring that repeats one already made is mutated until it is
  // new (at most 10 times), so that copies cannot crowd a small population out.
  auto add = [&](Genome genome, const char* origin) {
    if (config.distinct) {
      std::string text = genome.text(set.library());
      for (int attempt = 0; attempt < 10 && texts.count(text); ++attempt) {
        Genome variant = seedVariant(genome, config, set, rng);
        if (config.simplify) simplify(variant, set.library());
        if (config.max_size > 0 && variant.size() > config.max_size) continue;  // too large: another try
        genome = std::move(variant);
        text = genome.text(set.library());
      }
      texts.insert(std::move(text));
    }
    next.push_back(fresh(std::move(genome), origin, set));
  };
  for (std::size_t i : bestIndices(adjusted, std::min<std::size_t>(static_cast<std::size_t>(config.elite), n)))
    add(evaluated[i].genome, "elite");
  const auto wanted = static_cast<std::size_t>(std::max(0L, std::lround(config.crossover_fraction * static_cast<double>(n))));
  const std::size_t crossovers = std::min(wanted, n - next.size());
  for (std::size_t k = 0; k < crossovers; ++k) {
    const Genome& a = evaluated[drawIndex(p, rng)].genome;
    const Genome& b = evaluated[drawIndex(p, rng)].genome;
    Genome child = crossover(a, b, config.p_inner, config.max_depth, rng);
    if (rng.bernoulli(config.p_param)) mutateParameters(child, set, rng);
    if (rng.bernoulli(config.p_point)) mutatePoint(child, set, rng);
    if (rng.bernoulli(config.p_subtree)) mutateSubtree(child, set, config.subtree_depth_max, config.max_depth, rng);
    // (guarded, so that a configuration without them draws exactly the numbers it always did)
    if (config.p_insert > 0 && rng.bernoulli(config.p_insert))
      mutateInsert(child, set, config.subtree_depth_max, config.max_depth, rng, insertShape(config));
    if (config.p_delete > 0 && rng.bernoulli(config.p_delete)) mutateDelete(child, set, rng);
    if (config.simplify) simplify(child, set.library());
    if (config.max_size > 0 && child.size() > config.max_size) child = a;  // too large: the first parent instead
    add(std::move(child), "crossover");
  }
  while (next.size() < n) add(evaluated[drawIndex(p, rng)].genome, "reproduction");
  return next;
}

}  // namespace swarmbt::gp
