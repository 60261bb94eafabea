#pragma once
#include <cmath>
#include <cstddef>
#include <memory>
#include <memory_resource>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bt/vec2.h"

namespace swarmbt::bt {

enum class ValueType { Scalar, Vector };
enum class Access { Read, ReadWrite };

/// The declaration of one blackboard entry. The schema is fixed when the blackboard is made,
/// so slots handed out to nodes stay valid for the blackboard's lifetime.
struct EntrySpec {
  std::string name;          ///< without braces: "vvote"
  ValueType type = ValueType::Scalar;
  Access access = Access::Read;
  bool resetEachTick = false;  ///< set to `initial` at the start of every tick
  bool oncePerTick = false;    ///< belongs to the group of entries written at most once a tick
  double initialScalar = 0.0;
  Vec2 initialVector{};
  std::string description;
};

/// A resolved read of a scalar entry.
struct ScalarIn {
  const double* value = nullptr;
  double get() const { return *value; }
};
/// A resolved read of a vector entry.
struct VectorIn {
  const Vec2* value = nullptr;
  Vec2 get() const { return *value; }
};

/// A resolved write slot. `guard` points to the blackboard's once-per-tick flag when the entry
/// belongs to that group (SPEC §4), else it is null.
template <class T>
struct Out {
  T* value = nullptr;
  bool* guard = nullptr;

  /// Writes v (a non-finite value is written as 0); false, and nothing written, when the
  /// once-per-tick group has already been written in this tick.
  bool write(T v) const {
    if (guard != nullptr) {
      if (*guard) return false;
      *guard = true;
    }
    *value = finite(v);
    return true;
  }
  /// Whether a write now would be refused.
  bool refused() const { return guard != nullptr && *guard; }

 private:
  static double finite(double v) { return std::isfinite(v) ? v : 0.0; }
  static Vec2 finite(Vec2 v) {
    return (std::isfinite(v.x) && std::isfinite(v.y)) ? v : Vec2{};
  }
};
using ScalarOut = Out<double>;
using VectorOut = Out<Vec2>;

/// A schema and where each of its entries lives (slot in the scalars or the vectors), worked
/// out once and shared by every blackboard of that schema: a thousand robots' trees keep one
/// copy of the names and texts, not a thousand (issue 14).
class BlackboardLayout {
 public:
  explicit BlackboardLayout(std::vector<EntrySpec> schema);

  const std::vector<EntrySpec>& schema() const { return schema_; }
  std::size_t slot(std::size_t entry) const { return slot_[entry]; }
  std::size_t scalarCount() const { return scalarCount_; }
  std::size_t vectorCount() const { return vectorCount_; }
  /// The entries beginTick resets, as (slot, initial value).
  template <class T>
  struct Reset {
    std::size_t slot;
    T initial;
  };
  const std::vector<Reset<double>>& scalarResets() const { return scalarResets_; }
  const std::vector<Reset<Vec2>>& vectorResets() const { return vectorResets_; }

 private:
  std::vector<EntrySpec> schema_;
  std::vector<std::size_t> slot_;  // entry -> index into the scalars or the vectors
  std::size_t scalarCount_ = 0, vectorCount_ = 0;
  std::vector<Reset<double>> scalarResets_;
  std::vector<Reset<Vec2>> vectorResets_;
};

/// A typed blackboard: each entry lives in a fixed slot; names are looked up only when a tree
/// is built (find / in / out), never while it ticks.
class Blackboard {
 public:
  explicit Blackboard(std::vector<EntrySpec> schema);
  /// A blackboard of a shared layout, its values allocated from `memory` (a tree's arena).
  explicit Blackboard(std::shared_ptr<const BlackboardLayout> layout,
                      std::pmr::memory_resource* memory = std::pmr::get_default_resource());
  Blackboard(const Blackboard&) = delete;
  Blackboard& operator=(const Blackboard&) = delete;

  const std::vector<EntrySpec>& schema() const { return layout_->schema(); }
  /// Index of an entry in the schema, or nullopt.
  std::optional<std::size_t> find(std::string_view name) const;
  const EntrySpec& spec(std::size_t entry) const { return layout_->schema()[entry]; }

  ScalarIn scalarIn(std::size_t entry) const { return {&scalars_[layout_->slot(entry)]}; }
  VectorIn vectorIn(std::size_t entry) const { return {&vectors_[layout_->slot(entry)]}; }
  ScalarOut scalarOut(std::size_t entry) { return {&scalars_[layout_->slot(entry)], guardFor(entry)}; }
  VectorOut vectorOut(std::size_t entry) { return {&vectors_[layout_->slot(entry)], guardFor(entry)}; }

  /// Direct access for the owner (the simulator filling in sensor values, a test, `tick`).
  double& scalar(std::size_t entry) { return scalars_[layout_->slot(entry)]; }
  Vec2& vector(std::size_t entry) { return vectors_[layout_->slot(entry)]; }
  double scalar(std::size_t entry) const { return scalars_[layout_->slot(entry)]; }
  Vec2 vector(std::size_t entry) const { return vectors_[layout_->slot(entry)]; }

  /// Resets the entries marked resetEachTick and clears the once-per-tick flag.
  void beginTick() {
    for (const auto& r : layout_->scalarResets()) scalars_[r.slot] = r.initial;
    for (const auto& r : layout_->vectorResets()) vectors_[r.slot] = r.initial;
    onceWritten_ = false;
  }
  /// A hint (Tree::prefetch): starts fetching the values.
  void prefetch() const {
    __builtin_prefetch(scalars_.data());
    __builtin_prefetch(vectors_.data());
  }
  /// Whether an entry of the once-per-tick group was written in this tick.
  bool onceWritten() const { return onceWritten_; }

 private:
  bool* guardFor(std::size_t entry) { return spec(entry).oncePerTick ? &onceWritten_ : nullptr; }

  std::shared_ptr<const BlackboardLayout> layout_;
  std::pmr::vector<double> scalars_;
  std::pmr::vector<Vec2> vectors_;
  bool onceWritten_ = false;
};

}  // namespace swarmbt::bt
