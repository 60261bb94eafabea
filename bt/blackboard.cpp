#include "bt/blackboard.h"

namespace swarmbt::bt {

BlackboardLayout::BlackboardLayout(std::vector<EntrySpec> schema) : schema_(std::move(schema)) {
  slot_.reserve(schema_.size());
  for (const EntrySpec& e : schema_) {
    if (e.type == ValueType::Scalar) {
      if (e.resetEachTick) scalarResets_.push_back({scalarCount_, e.initialScalar});
      slot_.push_back(scalarCount_++);
    } else {
      if (e.resetEachTick) vectorResets_.push_back({vectorCount_, e.initialVector});
      slot_.push_back(vectorCount_++);
    }
  }
}

Blackboard::Blackboard(std::vector<EntrySpec> schema)
    : Blackboard(std::make_shared<const BlackboardLayout>(std::move(schema))) {}

Blackboard::Blackboard(std::shared_ptr<const BlackboardLayout> layout, std::pmr::memory_resource* memory)
    : layout_(std::move(layout)), scalars_(memory), vectors_(memory) {
  scalars_.reserve(layout_->scalarCount());
  vectors_.reserve(layout_->vectorCount());
  for (const EntrySpec& e : layout_->schema()) {
    if (e.type == ValueType::Scalar)
      scalars_.push_back(e.initialScalar);
    else
      vectors_.push_back(e.initialVector);
  }
}

std::optional<std::size_t> Blackboard::find(std::string_view name) const {
  for (std::size_t i = 0; i < schema().size(); ++i)
    if (schema()[i].name == name) return i;
  return std::nullopt;
}

}  // namespace swarmbt::bt
