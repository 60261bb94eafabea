#pragma once
#include <cstdint>
#include <string_view>

#include "bt/status.h"

namespace swarmbt::bt {

/// A node's state as the status loggers of BehaviorTree.CPP (and Groot) show it: what it
/// returned when it was last ticked, or Idle. The values are BehaviorTree.CPP's NodeStatus
/// codes (3.x and 4.x alike), which the Groot log formats store as one byte.
enum class NodeState : std::uint8_t { Idle = 0, Running = 1, Success = 2, Failure = 3 };

constexpr NodeState toState(Status status) {
  switch (status) {
    case Status::Success: return NodeState::Success;
    case Status::Failure: return NodeState::Failure;
    case Status::Running: return NodeState::Running;
  }
  return NodeState::Idle;
}

/// "IDLE", "RUNNING", "SUCCESS" or "FAILURE", as BehaviorTree.CPP prints them.
constexpr std::string_view toString(NodeState state) {
  switch (state) {
    case NodeState::Idle: return "IDLE";
    case NodeState::Running: return "RUNNING";
    case NodeState::Success: return "SUCCESS";
    case NodeState::Failure: return "FAILURE";
  }
  return "?";
}

/// One node's change of state in a tick: its UID in the tree's outline (bt/tree_outline.h).
struct Transition {
  std::uint16_t uid = 0;
  NodeState from = NodeState::Idle;
  NodeState to = NodeState::Idle;
  bool operator==(const Transition&) const = default;
};

}  // namespace swarmbt::bt
