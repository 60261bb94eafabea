#pragma once
#include <cstdint>
#include <vector>

#include "bt/random.h"
#include "gp/config.h"
#include "gp/evaluation.h"
#include "gp/primitive_set.h"

namespace swarmbt::gp {

/// The generator seed of generation 0's creation, and of the breeding of generation g from
/// generation g−1: each derived from the master seed alone, so a run can be resumed from any
/// evaluated generation.
std::uint64_t initialisationSeed(std::uint64_t master_seed);
std::uint64_t breedingSeed(std::uint64_t master_seed, int generation);

/// A variant of a seed tree: mutation operators (parameter, point or subtree, drawn with equal
/// chances) applied until the genome differs from the seed (at most 10 times).
Genome seedVariant(const Genome& seed, const GpConfig& config, const PrimitiveSet& set, bt::Rng& rng);

/// Generation 0 (not evaluated): ramped half-and-half over [init_min, init_max], or, when the
/// configuration has a seed tree, the seed followed by population − 1 variants of it.
std::vector<Individual> initialPopulation(const GpConfig& config, const PrimitiveSet& set, bt::Rng& rng);

/// The next generation (thesis §9) from an evaluated one: with f' = f − c·l (covariant
/// parsimony pressure, c from this generation), the n_elite best by f', then
/// round(f_crossover·N) crossover offspring of two rank-selected parents, each then mutated
/// with p_param, p_point and p_subtree (in that order, independently), and the rest copies
/// of rank-selected individuals (reproduction), all selected from the whole evaluated
/// generation. Offspring are canonicalised (Genome::canonicalise). With max_size, a crossover
/// offspring larger than that is replaced by its first parent; with distinct, an offspring
/// equal to an earlier one of the same generation is mutated until it differs (seedVariant).
/// With simplify, every crossover offspring and re-mutation is simplified (simplification.h)
/// before the size limit is checked, and so is generation 0 but a seed tree.
std::vector<Individual> nextGeneration(const std::vector<Individual>& evaluated, const GpConfig& config,
                                       const PrimitiveSet& set, bt::Rng& rng);

/// c of an evaluated generation (thesis eq 5.2); 0 with the parsimony method "none".
double parsimonyOf(const std::vector<Individual>& evaluated, const GpConfig& config);

}  // namespace swarmbt::gp
