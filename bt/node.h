#pragma once
#include <cstddef>
#include <memory_resource>
#include <span>
#include <vector>

#include "bt/arena_allocator.h"
#include "bt/status.h"

namespace swarmbt::bt {

/// A behaviour-tree node. Nodes are owned by their Tree; children are plain pointers into it.
///
/// Halting follows BehaviorTree.CPP 3.8 (SPEC §2): only a node whose last tick returned
/// RUNNING holds state (a memory index, a counter, a deferred write), so halt() resets such a
/// node and its children and does nothing to the others.
class Node {
 public:
  virtual ~Node() = default;
  Node() = default;
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  /// Ticks the node once.
  Status tick() {
    const Status s = onTick();
    running_ = (s == Status::Running);
    return s;
  }
  /// Resets the node (and, through onHalt, its children) if it is RUNNING.
  void halt() {
    if (!running_) return;
    onHalt();
    running_ = false;
  }
  bool running() const { return running_; }

  void addChild(Node* child) { children_.push_back(child); }
  /// Replaces child i (bt/status_probe.h puts a recorder between a node and each child).
  void setChild(std::size_t i, Node* child) { children_[i] = child; }
  /// Room for n children, so that adding them allocates once.
  void reserveChildren(std::size_t n) { children_.reserve(n); }
  std::span<Node* const> children() const { return children_; }
  /// Where the child list is allocated from: a Tree gives the nodes it makes its arena, before
  /// any child is added (the list must be empty).
  void allocateChildrenFrom(std::pmr::memory_resource* arena) { children_ = Children(ArenaAllocator<Node*>(arena)); }

 protected:
  virtual Status onTick() = 0;
  /// Resets this node's own state and halts its children. The default halts all children.
  virtual void onHalt() { haltChildren(0); }
  void haltChildren(std::size_t from) {
    for (std::size_t i = from; i < children_.size(); ++i) children_[i]->halt();
  }

  using Children = std::vector<Node*, ArenaAllocator<Node*>>;
  Children children_;

 private:
  bool running_ = false;
};

}  // namespace swarmbt::bt
