#pragma once
#include <span>
#include <string>
#include <vector>

#include "bt/node_state.h"
#include "bt/tree_outline.h"

namespace swarmbt::bt {

/// The transitions of one tree from tick to tick: each outline node's state after a tick is the
/// state of the executable node it shows (StatusProbe::states()); a transition is a node whose
/// state differs from the one after the previous tick (all Idle before the first).
class StatusTracker {
 public:
  explicit StatusTracker(const TreeOutline& outline);

  /// The transitions of this tick, in UID order; the span is valid until the next call.
  std::span<const Transition> update(std::span<const NodeState> states);

 private:
  const TreeOutline& outline_;
  std::vector<NodeState> last_;  // per UID - 1
  std::vector<Transition> changed_;
};

/// "Porter: RUNNING -> SUCCESS": a transition as the terminal view prints it (the node's
/// instance name).
std::string describe(const TreeOutline& outline, const Transition& transition);

}  // namespace swarmbt::bt
