#pragma once
#include <memory>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "bt/blackboard.h"
#include "bt/node.h"
#include "bt/random.h"
#include "bt/tree.h"
#include "nodes/arg_types.h"

namespace swarmbt::nodes {

/// What a node is, in BehaviorTree.CPP / Groot terms.
enum class NodeKind { Action, Condition, Control, Decorator };
std::string_view toString(NodeKind kind);  // "Action", "Condition", "Control", "Decorator"

/// One argument of a node: arg0, arg1, ... in order.
struct ArgSpec {
  std::string_view symbol;  ///< the thesis' symbol: "d", "s1", "f", "i", ...
  ArgType type;
  std::string_view description;
};

/// An argument after the builder resolved it: a literal (integers as exact doubles), or a
/// typed blackboard slot.
using Arg = std::variant<double, bt::Vec2, bt::ScalarIn, bt::VectorIn, bt::ScalarOut, bt::VectorOut>;

/// What a factory gets: the resolved arguments in order, and the tree that makes the node (in
/// its arena) and owns it; nodes that draw use the tree's generator.
struct BuildContext {
  std::span<const Arg> args;
  bt::Tree& tree;
};
using Factory = bt::Node& (*)(const BuildContext&);

/// One entry of the node manifest: everything the parser, the GP and the Groot export need to
/// know about a primitive node. There is no other list of nodes.
struct NodeSpec {
  std::string_view name;        ///< compact XML tag
  NodeKind kind;
  std::vector<ArgSpec> args;
  int min_children = 0;         ///< 0 for leaves
  int max_children = 0;         ///< -1: unbounded
  bool builtin = false;         ///< a BehaviorTree.CPP built-in: not declared in a TreeNodesModel
  std::string_view groot_name;  ///< the ID in output for BehaviorTree.CPP/Groot ("Repeati")
  std::string_view description;
  Factory make;

  bool leaf() const { return max_children == 0; }
};

/// Every primitive node: the control nodes of SPEC §2 and the execution nodes of SPEC §5.
const std::vector<NodeSpec>& manifest();

/// Finds a node by its compact name or its BehaviorTree.CPP alias ("Repeati"); null if unknown.
const NodeSpec* findNode(std::string_view name);

}  // namespace swarmbt::nodes
