#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "bt/node_state.h"

namespace swarmbt::bt {

/// Groot 2's log format: the file BehaviorTree.CPP 4's FileLogger2 writes (.btlog), which
/// Groot 2 opens (docs/tree-logs.md):
///   - the 18 characters "BTCPP4-FileLogger2", then one byte, the protocol: 1;
///   - a 4-byte little-endian size N, then N bytes: the tree as XML, every node with its
///     "_uid" (WriteTreeToXML with metadata: xml::outlineTree makes it);
///   - 8 bytes: the start time, microseconds since the epoch (swarmbt: 0, the run's start);
///   - then 9 bytes per transition: the time since the start in microseconds (6 bytes), the
///     uint16 uid, the new status (0 IDLE, 1 RUNNING, 2 SUCCESS, 3 FAILURE), little-endian.
inline constexpr std::string_view kGroot2Magic = "BTCPP4-FileLogger2";
inline constexpr std::size_t kGroot2TransitionBytes = 9;

/// Everything before the transitions.
std::string groot2LogHeader(std::string_view xml, std::uint64_t start_us = 0);

/// One transition at `time_us` microseconds after the start (at most 2^48 - 1: 8.9 years).
void appendGroot2Transition(std::string& out, std::uint64_t time_us, const Transition& transition);

}  // namespace swarmbt::bt
