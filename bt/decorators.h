#pragma once
#include "bt/node.h"

namespace swarmbt::bt {

/// Inverter (Algorithm 7), ForceSuccess (Algorithm 5) and ForceFailure (Algorithm 6): map the
/// child's SUCCESS/FAILURE; RUNNING passes through. The child is halted when the decorator
/// returns SUCCESS or FAILURE.
class StatusMapper final : public Node {
 public:
  enum class Mode { Invert, ForceSuccess, ForceFailure };
  explicit StatusMapper(Mode mode) : mode_(mode) {}

 protected:
  Status onTick() override;

 private:
  Mode mode_;
};

/// Repeat(n), Algorithm 8: RUNNING until the child has returned SUCCESS n times, then SUCCESS;
/// FAILURE at once when the child fails. The counter resets on SUCCESS, FAILURE and halt.
class Repeat final : public Node {
 public:
  explicit Repeat(int cycles) : cycles_(cycles) {}
  int cycles() const { return cycles_; }

 protected:
  Status onTick() override;
  void onHalt() override {
    count_ = 0;
    haltChildren(0);
  }

 private:
  int cycles_;
  int count_ = 0;
};

}  // namespace swarmbt::bt
