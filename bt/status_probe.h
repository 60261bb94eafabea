#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include "bt/node_state.h"
#include "bt/tree.h"

namespace swarmbt::bt {

/// Records what every node of one built tree returns, tick by tick, for the status loggers
/// (docs/tree-logs.md). It puts a transparent recorder above each node, which ticks and halts
/// the node as its parent would and keeps the status it returned: the tree does exactly what it
/// did before. Trees without a probe are not touched, so they tick as fast as ever.
class StatusProbe {
 public:
  /// Instruments `tree` (built, with a root, not yet ticked), which must outlive the probe; the
  /// probe must outlive every tick of the tree after this (its recorders write into it).
  explicit StatusProbe(Tree& tree);
  StatusProbe(const StatusProbe&) = delete;
  StatusProbe& operator=(const StatusProbe&) = delete;

  /// Per node of the tree, in pre-order (the root first, then each child's subtree in order):
  /// what it returned in the ticks since clear(), Idle if it was not ticked. A node is ticked
  /// at most once per tick (SPEC §2), so after one tick this is that tick's status.
  std::span<const NodeState> states() const { return states_; }
  /// Every state back to Idle: call it after reading the states of a tick.
  void clear();

  Tree& tree() { return tree_; }
  const Tree& tree() const { return tree_; }

 private:
  Tree& tree_;
  std::vector<NodeState> states_;
};

}  // namespace swarmbt::bt
