#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace swarmbt::bt {

/// What a node is to BehaviorTree.CPP and Groot; the values are the NodeType codes of Groot 1's
/// log (BT_logger.fbs).
enum class OutlineKind : std::uint8_t { Action = 1, Condition = 2, Control = 3, Decorator = 4, SubTree = 5 };
std::string_view toString(OutlineKind kind);  // "Action", "Condition", "Control", "Decorator", "SubTree"

/// An argument of a node as its file shows it ("{vvote}", "2.500"); `output` for one it writes.
struct OutlinePort {
  std::string name, value;
  bool output = false;
};

/// One node of a tree as a status log shows it (docs/tree-logs.md).
struct OutlineNode {
  std::uint16_t uid = 0;          ///< 1, 2, ... in pre-order, as BehaviorTree.CPP numbers them
  std::string id;                 ///< registration ID: Mulav, ReactiveSequence, Porter, SubTree, ...
  std::string name;               ///< instance name: the name label, else the ID (SubTree: see xml/tree_outline.h)
  OutlineKind kind = OutlineKind::Action;
  std::vector<OutlinePort> ports;
  std::vector<std::uint16_t> children;  ///< UIDs, in order
  std::string subtree;            ///< a SubTree: the ID of the tree it names
  std::size_t source = 0;         ///< the executable node whose state it shows (StatusProbe::states() index)
};

/// A port of a node model (a <TreeNodesModel> entry).
struct OutlinePortModel {
  std::string name, type, description;
  bool output = false;
};
struct OutlineModel {
  std::string id;
  OutlineKind kind = OutlineKind::Action;
  std::vector<OutlinePortModel> ports;
};

/// A tree as its status log shows it: the nodes that Groot draws, tied to the nodes of the
/// executable tree (xml::outlineTree makes it).
struct TreeOutline {
  std::string main_tree;            ///< the main tree's ID
  std::vector<OutlineNode> nodes;   ///< nodes[i].uid == i + 1; nodes[0] is the root
  std::vector<OutlineModel> models; ///< one per registration ID of `nodes`, in order of first use
  std::size_t executable_nodes = 0; ///< nodes of the executable tree (StatusProbe::states().size())
  std::string xml;                  ///< the tree as BehaviorTree.CPP 4 writes it for Groot 2 (only for that log)

  const OutlineNode& node(std::uint16_t uid) const { return nodes[uid - 1]; }
};

}  // namespace swarmbt::bt
