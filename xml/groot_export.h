#pragma once
#include <optional>
#include <string>

#include "bt/diagnostic.h"
#include "xml/behaviour_library.h"
#include "xml/groot_names.h"
#include "xml/tree_document.h"

namespace swarmbt::xml {

struct GrootOptions {
  GrootVersion version = GrootVersion::Groot1;
  BehaviourView behaviours = BehaviourView::Leaf;
};

/// A checked document written for Groot (SPEC §14), indented two spaces per level:
/// - Groot 1: <root main_tree_to_execute=...>, custom nodes in explicit syntax
///   (<Action ID="Mulav"/>, <Condition ID="Ifsect"/>, <Decorator ID="Repeati">), built-in nodes
///   by their tags, <SubTree ... __shared_blackboard="true"/>;
/// - Groot 2: <root BTCPP_format="4" main_tree_to_execute=...>, compact syntax, Repeat as
///   Repeati, <SubTree ... _autoremap="true"/>;
/// both ending in a <TreeNodesModel> that declares each custom node the file uses once, every
/// argument as an input_port or output_port with its type and a one-line description that
/// starts with the argument ("arg0: d, vector entry written (V!)"), and each tree a SubTree uses.
/// Behaviours are one node each (Leaf); one generated <BehaviorTree ID="Porter"> per behaviour
/// with its parameters as SubTree ports (Subtree; nested behaviours too; see groot_ports.h), or
/// one per call, <BehaviorTree ID=behaviourTreeId(...)>, for a behaviour no port can feed; or
/// expanded (Inline: the output shows expandDocument(document)). name attributes, comments and
/// the XML declaration are kept, and
/// the first comment records what `swarmbt compact` needs to give back the source exactly.
/// nullopt, with diagnostics appended to `out`, when the subtree view cannot be written
/// without ambiguity (a tree of the input already shows a behaviour under its generated ID).
std::optional<std::string> writeGroot(const TreeDocument& document, const BehaviourLibrary& library,
                                      const GrootOptions& options, bt::Diagnostics& out);

/// The palette file a user loads into Groot: a <TreeNodesModel> declaring every custom node of
/// the node manifest and every behaviour of `library`, in manifest then library order.
std::string writeGrootPalette(const BehaviourLibrary& library, GrootVersion version);

}  // namespace swarmbt::xml
