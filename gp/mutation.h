#pragma once
#include "bt/random.h"
#include "gp/genome.h"
#include "gp/primitive_set.h"

namespace swarmbt::gp {

/// Point mutation (thesis §5.2.4; DEAP's mutNodeReplacement): a node drawn uniformly is
/// replaced by another primitive of the same arity, i.e. one that accepts the same number of
/// children: a control node by another control node or decorator that takes that many
/// children (its children are kept), a terminal by any other terminal. Arguments the new node
/// has at the same position and of the same type as the old one are kept; the others are
/// drawn anew; a display name is dropped. Size and depth do not change. Returns false (and
/// leaves the genome as it was) when the set has no other primitive of that arity.
bool mutatePoint(Genome& genome, const PrimitiveSet& set, bt::Rng& rng);

/// Subtree mutation (thesis §5.2.4; DEAP's mutUniform): a node drawn uniformly is replaced by
/// a new random subtree grown (GenMethod::Grow) to at most min(subtree_depth_max,
/// max_depth − depth of the node) edges, so the genome stays within max_depth.
void mutateSubtree(Genome& genome, const PrimitiveSet& set, int subtree_depth_max, int max_depth, bt::Rng& rng);

/// Parameter mutation (thesis §5.2.4): a node drawn uniformly among those that take
/// arguments gets all its arguments drawn anew (PrimitiveSet::drawArgument). Returns false
/// when no node of the genome takes arguments.
bool mutateParameters(Genome& genome, const PrimitiveSet& set, bt::Rng& rng);

}  // namespace swarmbt::gp
