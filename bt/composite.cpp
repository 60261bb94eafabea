#include "bt/composite.h"

namespace swarmbt::bt {

Status Composite::onTick() {
  const std::size_t start = (memory_ == Memory::Resume) ? runIndex_ : 0;
  for (std::size_t i = start; i < children_.size(); ++i) {
    const Status s = children_[i]->tick();
    if (s == Status::Running) {
      if (memory_ == Memory::Resume)
        runIndex_ = i;
      else
        haltChildren(i + 1);
      return Status::Running;
    }
    if (s == decisive_) {
      runIndex_ = 0;
      haltChildren(0);
      return s;
    }
  }
  runIndex_ = 0;
  haltChildren(0);
  return decisive_ == Status::Failure ? Status::Success : Status::Failure;
}

}  // namespace swarmbt::bt
