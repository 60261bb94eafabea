#include "bt/status_probe.h"

#include <algorithm>

namespace swarmbt::bt {
namespace {

/// Ticks its one child and notes the status. Its own running flag is always the child's (both
/// are set from the same status, and it halts the child exactly when the child is running), so
/// a parent that halts it halts the child, as before.
class Recorder final : public Node {
 public:
  explicit Recorder(NodeState* slot) : slot_(slot) {}

 protected:
  Status onTick() override {
    const Status s = children_.front()->tick();
    *slot_ = toState(s);
    return s;
  }

 private:
  NodeState* slot_;
};

std::size_t countNodes(const Node& node) {
  std::size_t n = 1;
  for (const Node* child : node.children()) n += countNodes(*child);
  return n;
}

/// Puts a recorder above `node` and each node below it; slots are given in pre-order from
/// `next`. Returns the recorder, which takes the node's place in its parent.
Node* instrument(Tree& tree, Node& node, NodeState* slots, std::size_t& next) {
  Recorder& recorder = tree.make<Recorder>(&slots[next++]);
  recorder.addChild(&node);
  const auto children = node.children();
  for (std::size_t c = 0; c < children.size(); ++c) node.setChild(c, instrument(tree, *children[c], slots, next));
  return &recorder;
}

}  // namespace

StatusProbe::StatusProbe(Tree& tree) : tree_(tree), states_(countNodes(tree.root()), NodeState::Idle) {
  std::size_t next = 0;
  tree.setRoot(*instrument(tree, tree.root(), states_.data(), next));
}

void StatusProbe::clear() { std::fill(states_.begin(), states_.end(), NodeState::Idle); }

}  // namespace swarmbt::bt
