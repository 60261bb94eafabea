#pragma once
#include "bt/random.h"
#include "gp/genome.h"

namespace swarmbt::gp {

/// Subtree crossover (thesis §5.2.4, Figure 5.2; DEAP's cxOnePointLeafBiased with one
/// offspring): a copy of `first` in which the subtree at a crossover point is replaced by a
/// copy of the subtree at a crossover point of `second`. As in DEAP's cxOnePoint, a tree's top
/// node is not a crossover point (unless the tree is a single node), so an offspring is never
/// just a piece of the second parent. Each point is an inner node (one with children) with
/// probability p_inner, else a leaf (a tree without inner nodes there offers its leaves). The second point is drawn among the subtrees that keep the offspring within
/// `max_depth` edges (if none of the wanted kind fits, among all that fit: a leaf always
/// does), so the offspring never exceeds the limit when `first` respects it. The parents are
/// not changed.
Genome crossover(const Genome& first, const Genome& second, double p_inner, int max_depth, bt::Rng& rng);

}  // namespace swarmbt::gp
