#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "bt/blackboard.h"
#include "bt/node.h"
#include "bt/random.h"

namespace swarmbt::bt {

/// An executable tree: it owns its nodes, its blackboard and its random generator. Nodes hold
/// pointers into all three, so a Tree never moves (it is handed out as a unique_ptr).
class Tree {
 public:
  Tree(std::vector<EntrySpec> schema, std::uint64_t seed) : blackboard_(std::move(schema)), rng_(seed) {}
  Tree(const Tree&) = delete;
  Tree& operator=(const Tree&) = delete;

  /// Adds a node, owned by the tree; the first node added is not automatically the root.
  template <class T, class... Args>
  T& make(Args&&... args) {
    auto node = std::make_unique<T>(std::forward<Args>(args)...);
    T& ref = *node;
    nodes_.push_back(std::move(node));
    return ref;
  }
  Node& adopt(std::unique_ptr<Node> node) {
    nodes_.push_back(std::move(node));
    return *nodes_.back();
  }
  void setRoot(Node& root) { root_ = &root; }

  /// A hint, no effect on what the tree does: asks the processor to start fetching the tree's
  /// nodes and blackboard into its caches. A simulator of a thousand robots, whose trees do not
  /// all fit in the caches, calls it for the next robot's tree while it ticks this one, so that
  /// the tick does not wait for memory node by node (issue 14).
  void prefetch() const {
    for (const auto& node : nodes_) __builtin_prefetch(node.get());
    blackboard_.prefetch();
  }

  /// One control step: reset the per-tick entries (SPEC §4), then tick the root.
  Status tick() {
    blackboard_.beginTick();
    return root_->tick();
  }
  /// Halts the whole tree (e.g. when a simulation switches controllers).
  void halt() { root_->halt(); }

  Blackboard& blackboard() { return blackboard_; }
  const Blackboard& blackboard() const { return blackboard_; }
  Rng& rng() { return rng_; }
  std::size_t size() const { return nodes_.size(); }
  const Node& root() const { return *root_; }

 private:
  Blackboard blackboard_;
  Rng rng_;
  std::vector<std::unique_ptr<Node>> nodes_;
  Node* root_ = nullptr;
};

}  // namespace swarmbt::bt
