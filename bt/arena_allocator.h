#pragma once
#include <cstddef>
#include <memory_resource>
#include <type_traits>

namespace swarmbt::bt {

/// An allocator drawing from a std::pmr::memory_resource (the global heap unless told
/// otherwise). Unlike std::pmr::polymorphic_allocator it travels with its container on move
/// assignment, so that a Tree can hand a node it made the tree's arena for its child list.
template <class T>
class ArenaAllocator {
 public:
  using value_type = T;
  using propagate_on_container_move_assignment = std::true_type;
  using propagate_on_container_copy_assignment = std::true_type;
  using propagate_on_container_swap = std::true_type;

  ArenaAllocator() = default;
  explicit ArenaAllocator(std::pmr::memory_resource* resource) : resource_(resource) {}
  template <class U>
  ArenaAllocator(const ArenaAllocator<U>& other) : resource_(other.resource()) {}  // NOLINT: rebinding

  T* allocate(std::size_t n) { return static_cast<T*>(resource_->allocate(n * sizeof(T), alignof(T))); }
  void deallocate(T* p, std::size_t n) { resource_->deallocate(p, n * sizeof(T), alignof(T)); }
  std::pmr::memory_resource* resource() const { return resource_; }

  template <class U>
  bool operator==(const ArenaAllocator<U>& other) const { return resource_ == other.resource(); }

 private:
  std::pmr::memory_resource* resource_ = std::pmr::new_delete_resource();
};

}  // namespace swarmbt::bt
