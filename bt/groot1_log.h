#pragma once
#include <cstdint>
#include <string>

#include "bt/node_state.h"
#include "bt/tree_outline.h"

namespace swarmbt::bt {

/// Groot 1's log format: the file BehaviorTree.CPP 3's FileLogger writes (.fbl), which Groot 1
/// opens in its "Log Replay" mode (docs/tree-logs.md):
///   - a 4-byte little-endian size N, then N bytes: a flatbuffer of Groot's BT_logger.fbs schema,
///     root type BehaviorTree {root_uid, nodes: [TreeNode], node_models: [NodeModel]}, with
///     TreeNode {uid, children_uid, status, instance_name, registration_name, port_remaps} in
///     pre-order and one NodeModel per registration name (Groot refuses a node without one);
///   - then 12 bytes per transition: uint32 seconds, uint32 microseconds, uint16 uid, uint8 the
///     previous status, uint8 the new one (NodeStatus codes: 0 IDLE, 1 RUNNING, 2 SUCCESS,
///     3 FAILURE), little-endian.

/// The size and the flatbuffer of the tree, every node IDLE.
std::string groot1LogHeader(const TreeOutline& outline);

/// One transition at `time_us` microseconds.
void appendGroot1Transition(std::string& out, std::uint64_t time_us, const Transition& transition);

inline constexpr std::size_t kGroot1TransitionBytes = 12;

}  // namespace swarmbt::bt
