#pragma once
// Lifetime fitness: a genome that survives from one generation to the next (an elite, a copy, an
// offspring identical to its parent) is simulated again on the new generation's seeds, and its
// fitness becomes the mean over all its simulations since it appeared, not just this
// generation's two. Selection among good genomes is then less a matter of two lucky seeds: a
// genome that lives long is measured on many, at no extra simulation.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "gp/evaluation.h"
#include "xml/behaviour_library.h"

namespace swarmbt::gp {

/// The sums over a genome's simulations so far.
struct Lifetime {
  double fitness = 0, normalised = 0, delivered = 0;
  std::uint64_t runs = 0;
};

/// Lifetimes by canonical genome text: the genomes of the last evaluated generation.
using FitnessMemory = std::map<std::string, Lifetime>;

/// After a generation was evaluated on `evals` seeds: adds each distinct genome's simulations to
/// its lifetime in `memory` (a genome not in it starts a new one), sets every individual's
/// fitness, normalised and delivered to its lifetime means, and leaves in `memory` only the
/// genomes of this generation (a genome that disappears and comes back starts again).
void applyLifetimeFitness(std::vector<Individual>& population, FitnessMemory& memory, int evals,
                          const xml::BehaviourLibrary& library);

}  // namespace swarmbt::gp
