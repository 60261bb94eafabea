#pragma once
#include <vector>

#include <tinyxml2.h>

#include "bt/random.h"
#include "gp/genome.h"
#include "gp/primitive_set.h"

namespace swarmbt::gp {

/// How a random tree is grown (Koza; DEAP's genFull / genGrow).
enum class GenMethod {
  Full,  ///< functions down to the depth, terminals there: every leaf at exactly that depth
  Grow,  ///< any primitive above the depth (uniform over functions and terminals), terminals there
};

/// Appends a random subtree of at most `depth` edges (exactly `depth` with Full) to `parent`,
/// in parent's document. Each function gets a number of children uniform over its allowed
/// range; every argument is drawn with PrimitiveSet::drawArgument. Returns the new element.
tinyxml2::XMLElement* appendRandomTree(const PrimitiveSet& set, int depth, GenMethod method, tinyxml2::XMLNode& parent,
                                       bt::Rng& rng);

/// A random genome (genFull / genGrow).
Genome randomGenome(const PrimitiveSet& set, int depth, GenMethod method, bt::Rng& rng);

/// Koza's ramped half-and-half over [depth_min, depth_max] (SPEC §12, thesis §5.2.1):
/// individual i gets the depth depth_min + i mod D (D depths), Full for the first D
/// individuals, Grow for the next D, and so on, so each depth gets an equal share, half of it
/// full and half grown. A genome equal to one made before is drawn again (up to 20 times) so
/// the population starts diverse.
std::vector<Genome> rampedHalfAndHalf(const PrimitiveSet& set, int count, int depth_min, int depth_max, bt::Rng& rng);

}  // namespace swarmbt::gp
