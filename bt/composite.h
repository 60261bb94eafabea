#pragma once
#include <cstddef>

#include "bt/node.h"

namespace swarmbt::bt {

/// Sequences and fallbacks, Algorithms 1–4 of the thesis. They are duals: a sequence stops at
/// the first FAILURE, a fallback at the first SUCCESS (the "decisive" status); both stop at
/// RUNNING. A reactive node starts from its first child on every tick and halts the children
/// after a RUNNING one; a memory node (Sequence*/Selector*) resumes at the child that last
/// returned RUNNING. Any SUCCESS or FAILURE of the node itself halts all its children.
class Composite final : public Node {
 public:
  enum class Memory { Reactive, Resume };

  Composite(Status decisive, Memory memory) : decisive_(decisive), memory_(memory) {}

 protected:
  Status onTick() override;
  void onHalt() override {
    runIndex_ = 0;
    haltChildren(0);
  }

 private:
  Status decisive_;
  Memory memory_;
  std::size_t runIndex_ = 0;
};

}  // namespace swarmbt::bt
