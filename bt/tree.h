#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <memory_resource>
#include <new>
#include <utility>
#include <vector>

#include "bt/blackboard.h"
#include "bt/node.h"
#include "bt/random.h"

namespace swarmbt::bt {

/// An executable tree: it owns its nodes, its blackboard and its random generator. Nodes hold
/// pointers into all three, so a Tree never moves (it is handed out as a unique_ptr).
///
/// The nodes it makes, their child lists and the blackboard's values live in the tree's own
/// arena, one block after another in the order they were made: a tick walks a few kilobytes
/// of contiguous memory, not a hundred scattered heap blocks. For a simulator of thousands of
/// robots, whose trees do not all fit in the caches, that is most of a tick's cost (issue 14).
class Tree {
 public:
  /// A tree with a blackboard of its own schema.
  Tree(std::vector<EntrySpec> schema, std::uint64_t seed)
      : Tree(std::make_shared<const BlackboardLayout>(std::move(schema)), seed) {}
  /// A tree with a blackboard of a shared layout; `arenaBytes` is the size of the arena's
  /// first block (it grows when more is needed).
  Tree(std::shared_ptr<const BlackboardLayout> layout, std::uint64_t seed, std::size_t arenaBytes = kArenaBytes)
      : arena_(arenaBytes), blackboard_(std::move(layout), &arena_), rng_(seed) {}
  ~Tree() {
    for (auto it = made_.rbegin(); it != made_.rend(); ++it) (*it)->~Node();  // the arena frees the memory
  }
  Tree(const Tree&) = delete;
  Tree& operator=(const Tree&) = delete;

  /// The arena's first block by default: a tree of about 40 nodes fits in it.
  static constexpr std::size_t kArenaBytes = 4096;

  /// Makes a node in the tree's arena; the first node made is not automatically the root.
  template <class T, class... Args>
  T& make(Args&&... args) {
    T* node = new (arena_.allocate(sizeof(T), alignof(T))) T(std::forward<Args>(args)...);
    node->allocateChildrenFrom(&arena_);
    made_.push_back(node);
    return *node;
  }
  /// Takes a node made elsewhere (tests).
  Node& adopt(std::unique_ptr<Node> node) {
    adopted_.push_back(std::move(node));
    return *adopted_.back();
  }
  void setRoot(Node& root) { root_ = &root; }

  /// A hint, no effect on what the tree does: asks the processor to start fetching the tree's
  /// nodes and blackboard into its caches. A simulator of a thousand robots calls it for the
  /// next robot's tree while it ticks this one, so that the tick does not wait for memory node
  /// by node (issue 14).
  void prefetch() const {
    for (const Node* node : made_) __builtin_prefetch(node);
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
  std::size_t size() const { return made_.size() + adopted_.size(); }
  const Node& root() const { return *root_; }
  Node& root() { return *root_; }

 private:
  std::pmr::monotonic_buffer_resource arena_;  // first: the members after it allocate from it
  Blackboard blackboard_;
  Rng rng_;
  std::vector<Node*> made_;                     // in the arena, destroyed by ~Tree
  std::vector<std::unique_ptr<Node>> adopted_;  // on the heap
  Node* root_ = nullptr;
};

}  // namespace swarmbt::bt
