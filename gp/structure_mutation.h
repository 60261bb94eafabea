#pragma once
// Structural mutations for behaviour trees: a branch added to, or removed from, a sequence or
// fallback. They grow and shrink a tree one behaviour at a time (the natural edit of a
// behaviour tree: "try this first", "and then do that"), where subtree mutation can only
// replace and crossover can only recombine what the population already has. Off in the
// thesis setup (p_insert = p_delete = 0).

#include "bt/random.h"
#include "gp/genome.h"
#include "gp/primitive_set.h"

namespace swarmbt::gp {

/// Insertion: a control node drawn uniformly among those that may take another child (within
/// the set's limits, and not at max_depth) gets a new random subtree, grown (GenMethod::Grow)
/// to at most min(subtree_depth_max, max_depth − its depth − 1) edges, as a child at a
/// uniformly drawn position. When no node has room, the whole genome becomes the first or
/// second child (equal chances) of a new control node that takes two children, with such a
/// subtree as the other, if the depth allows. Returns false (genome unchanged) when nothing is
/// possible.
///
/// With InsertShape::Rule the new subtree is a rule instead: a sequence (a function of the set
/// whose name ends in "Sequence", else any that takes two children) of one condition and one
/// action terminal, each drawn uniformly: "if this holds, do that", the unit a behaviour tree
/// is made of. (A random subtree rarely has that shape.) Half of the time (and whenever no node
/// has room) a rule wraps a node instead: a node drawn uniformly among those that can go one
/// level deeper is replaced by a new fallback (a function ending in "Fallback", else any that
/// takes two children) of the rule and the node, the rule first or second with equal chances:
/// "try this before (after) that", wherever "that" is.
enum class InsertShape { Subtree, Rule };
bool mutateInsert(Genome& genome, const PrimitiveSet& set, int subtree_depth_max, int max_depth, bt::Rng& rng,
                  InsertShape shape = InsertShape::Subtree);

/// Deletion: a control node drawn uniformly among those with more children than they need
/// loses one child drawn uniformly (and its subtree). Returns false when no node has a child to
/// spare.
bool mutateDelete(Genome& genome, const PrimitiveSet& set, bt::Rng& rng);

}  // namespace swarmbt::gp
