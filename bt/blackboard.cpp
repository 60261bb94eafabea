#include "bt/blackboard.h"

namespace swarmbt::bt {

Blackboard::Blackboard(std::vector<EntrySpec> schema) : schema_(std::move(schema)) {
  slot_.reserve(schema_.size());
  for (std::size_t i = 0; i < schema_.size(); ++i) {
    const EntrySpec& e = schema_[i];
    if (e.type == ValueType::Scalar) {
      slot_.push_back(scalars_.size());
      scalars_.push_back(e.initialScalar);
    } else {
      slot_.push_back(vectors_.size());
      vectors_.push_back(e.initialVector);
    }
    if (e.resetEachTick) resetEntries_.push_back(i);
  }
}

std::optional<std::size_t> Blackboard::find(std::string_view name) const {
  for (std::size_t i = 0; i < schema_.size(); ++i)
    if (schema_[i].name == name) return i;
  return std::nullopt;
}

void Blackboard::beginTick() {
  for (std::size_t entry : resetEntries_) {
    const EntrySpec& e = schema_[entry];
    if (e.type == ValueType::Scalar)
      scalars_[slot_[entry]] = e.initialScalar;
    else
      vectors_[slot_[entry]] = e.initialVector;
  }
  onceWritten_ = false;
}

}  // namespace swarmbt::bt
