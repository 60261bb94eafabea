#pragma once
// Simplification: a genome rewritten without the parts that can never run and the nodes that
// change nothing, so that it behaves exactly as before, tick for tick and random draw for
// random draw, in fewer nodes. Under a size limit, such introns (single-child sequences, a
// branch behind an action in a fallback) otherwise fill the room that a new rule needs.
// Off in the thesis setup (breeding simplify="false").

#include "gp/genome.h"
#include "xml/behaviour_library.h"

namespace swarmbt::gp {

/// What a node may return, as a set: SUCCESS, FAILURE, RUNNING.
enum Outcome : unsigned { kMaySucceed = 1, kMayFail = 2, kMayRun = 4 };

/// The statuses the subtree under `node` may return, by its structure alone (never more
/// precise than that: a condition may always succeed or fail). Execution nodes: actions
/// SUCCESS or RUNNING (a refused write), conditions SUCCESS or FAILURE; a behaviour as its
/// body; sequences, fallbacks, Inverter, ForceSuccess and ForceFailure as their children
/// allow; Repeat and anything unknown any status.
unsigned outcomes(const tinyxml2::XMLElement& node, const xml::BehaviourLibrary& library);

/// Rewrites `genome` bottom-up, keeping its behaviour exactly:
/// - the children of a sequence after one that can never succeed, and of a fallback after one
///   that can never fail, are removed (they are never ticked);
/// - a sequence or fallback with one child is replaced by the child;
/// - Inverter(Inverter(x)) is replaced by x.
/// Returns the number of nodes removed (as Genome::size counts them).
int simplify(Genome& genome, const xml::BehaviourLibrary& library);

}  // namespace swarmbt::gp
