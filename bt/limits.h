#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace swarmbt::bt {

/// Work and size limits on everything swarmbt reads (docs/reliability.md). An input over a
/// limit gets one diagnostic naming the limit and the option that raises it, never
/// unbounded work. The defaults are far above every shipped example and test.
/// The deepest tree (edges from the top node, once inlined) that a written file can hold and
/// tinyxml2 read back: its TINYXML2_MAX_ELEMENT_DEPTH is 100 elements (tinyxml2 9, Debian 12),
/// and <root> and <BehaviorTree> hold the top node. The largest --max-depth, and its default.
inline constexpr int kMaxReadableDepth = 96;

struct Limits {
  /// Nodes of a tree once SubTrees and behaviours are inlined (--max-nodes).
  std::uint64_t max_nodes = 100000;
  /// Depth of a tree once inlined, in edges from its top node (--max-depth, at most
  /// kMaxReadableDepth: a deeper expanded tree could not be read back).
  int max_depth = kMaxReadableDepth;
  /// SubTrees and behaviours inside each other, on any path (--max-nesting).
  int max_nesting = 100;
  /// <BehaviorTree> elements in one file (--max-trees).
  std::size_t max_trees = 1000;
  /// Diagnostics reported for one input file; the rest are counted in one line (--max-diagnostics).
  std::size_t max_diagnostics = 100;
  /// Attributes of one XML element (--max-attributes): tinyxml2's parser is quadratic in them.
  std::size_t max_attributes = 1000;
  /// Bytes of an input value quoted in a diagnostic (--max-quoted-bytes).
  std::size_t max_quoted_bytes = 80;
  /// Nodes of the largest tree a GP configuration allows: a full tree of fan-out
  /// max_children and depth max (--max-gp-nodes).
  std::uint64_t max_gp_nodes = 2000000;
};

/// Longest exploration or control phase, seconds, that a scenario (`<Times>`) or a GP
/// configuration (`<scenario t_sim= t_explore=>`) may ask for: one limit, so that a
/// configuration that reads is never refused later by the scenario it makes.
inline constexpr double kMaxPhaseSeconds = 1e5;

/// The limits in force (the defaults unless setLimits was called).
const Limits& limits();
/// Replaces the limits; call it before any work starts (the app does, from its options).
void setLimits(const Limits& limits);

/// The end of a too-deep diagnostic: " (--max-depth raises it)" while the limit is below
/// kMaxReadableDepth, else " (no file can hold a deeper tree)".
std::string depthHint();

/// `value` for a diagnostic: whole when at most limits().max_quoted_bytes long, else its start,
/// cut at a UTF-8 character boundary, then "..." and its length ("abc... (10485760 bytes)").
std::string quoted(std::string_view value);

}  // namespace swarmbt::bt
