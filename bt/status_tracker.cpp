#include "bt/status_tracker.h"

namespace swarmbt::bt {

StatusTracker::StatusTracker(const TreeOutline& outline)
    : outline_(outline), last_(outline.nodes.size(), NodeState::Idle) {
  changed_.reserve(outline.nodes.size());  // update() does not allocate
}

std::span<const Transition> StatusTracker::update(std::span<const NodeState> states) {
  changed_.clear();
  for (std::size_t i = 0; i < outline_.nodes.size(); ++i) {
    const NodeState now = states[outline_.nodes[i].source];
    if (now == last_[i]) continue;
    changed_.push_back({outline_.nodes[i].uid, last_[i], now});
    last_[i] = now;
  }
  return changed_;
}

std::string describe(const TreeOutline& outline, const Transition& t) {
  return outline.node(t.uid).name + ": " + std::string(toString(t.from)) + " -> " + std::string(toString(t.to));
}

}  // namespace swarmbt::bt
