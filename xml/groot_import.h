#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "bt/diagnostic.h"
#include "xml/behaviour_library.h"
#include "xml/tree_document.h"

namespace swarmbt::xml {

/// Reads a tree file in any accepted form (compact, explicit, written by `swarmbt groot`, or
/// saved back from Groot) into a compact document, undoing what the Groot forms add:
/// - everything readTreeText normalises (explicit syntax, Repeati, <TreeNodesModel>,
///   __shared_blackboard/_autoremap, name equal to the ID, _uid, ...);
/// - on <SubTree>, a name equal to its ID (as Groot 1 adds), in a file without the header;
/// - Groot 1's separator comments (<!-- ////////// -->);
/// - the header comment of `swarmbt groot`, and the BTCPP_format it changed (restored as the
///   header records it);
/// - in subtree view (or when the file has no header, e.g. saved from Groot), every tree but
///   the main one whose ID has the form of behaviourTreeId and whose body is that behaviour's
///   expansion: its <SubTree> references become the behaviour element again (keeping their
///   name) and the tree is removed.
/// So writeCanonical(readGrootText(writeGroot(x))) == writeCanonical(x) in leaf and subtree
/// view, and == writeCanonical(expandDocument(x)) in inline view. Problems of the input are
/// reported as readTreeText reports them; `mainTree` as there.
std::optional<TreeDocument> readGrootText(std::string_view text, const std::string& file,
                                          const BehaviourLibrary& library, bt::Diagnostics& out,
                                          const std::string& mainTree = {});
/// The same for a file on disk, its main tree chosen as readTreeFile chooses it (--main-tree).
std::optional<TreeDocument> readGrootFile(const std::string& path, const BehaviourLibrary& library,
                                          bt::Diagnostics& out);

}  // namespace swarmbt::xml
