#include "bt/decorators.h"

namespace swarmbt::bt {

Status StatusMapper::onTick() {
  const Status s = children_.front()->tick();
  if (s == Status::Running) return s;
  haltChildren(0);
  switch (mode_) {
    case Mode::Invert: return s == Status::Success ? Status::Failure : Status::Success;
    case Mode::ForceSuccess: return Status::Success;
    case Mode::ForceFailure: return Status::Failure;
  }
  return s;
}

Status Repeat::onTick() {
  const Status s = children_.front()->tick();
  if (s == Status::Success) {
    if (++count_ >= cycles_) {
      count_ = 0;
      haltChildren(0);
      return Status::Success;
    }
    return Status::Running;  // one more cycle done; the next tick starts the child afresh
  }
  if (s == Status::Failure) {
    count_ = 0;
    haltChildren(0);
    return Status::Failure;
  }
  return Status::Running;
}

}  // namespace swarmbt::bt
