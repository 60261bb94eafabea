#pragma once
#include <optional>

#include "bt/diagnostic.h"
#include "bt/tree_outline.h"
#include "xml/behaviour_library.h"
#include "xml/groot_names.h"
#include "xml/tree_document.h"

namespace swarmbt::xml {

/// Whose names a status log gives the nodes: swarmbt's own (the JSON log), or those of the
/// Groot 1 or Groot 2 file.
enum class OutlineNames { Swarmbt, Groot1, Groot2 };

/// The outline of a checked document's main tree for a status log (docs/tree-logs.md): the
/// nodes of the file `swarmbt groot --behaviours VIEW` writes (Groot 1's file for Groot1 names,
/// Groot 2's for the others), numbered 1, 2, ... in pre-order as BehaviorTree.CPP numbers them
/// when it loads that file: a SubTree node, then the nodes of the tree it names, at each use.
/// Each is tied to the node of xml::buildTree's tree whose status it shows: a behaviour shown
/// as one node the top node of its body, a SubTree the top node of its tree.
///
/// Names: registration IDs as the file has them ("Repeati", "SubTreePlus" in Groot 1's
/// subtree view); Swarmbt names are Groot 2's with swarmbt's node names (Repeat). Instance
/// names are the name label, else the ID; for a SubTree its label, else the tree it names
/// (Groot 1: always the tree, as BehaviorTree.CPP 3 does, which also gives a SubTree no
/// ports). Groot2 names also fill `xml`, the file Groot 2's log holds (xml/groot2_log_xml.h).
///
/// nullopt, with the diagnostics in `out`, when the view cannot be written (groot's subtree
/// view refuses some files) or the outline has more than 65,535 nodes (UIDs are 16 bits).
std::optional<bt::TreeOutline> outlineTree(const TreeDocument& document, const BehaviourLibrary& library,
                                           BehaviourView view, OutlineNames names, bt::Diagnostics& out);

}  // namespace swarmbt::xml
