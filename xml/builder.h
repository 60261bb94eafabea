#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "bt/diagnostic.h"
#include "bt/diagnostic_cap.h"
#include "bt/tree.h"
#include "xml/behaviour_library.h"
#include "xml/tree_document.h"

namespace swarmbt::xml {

/// Builds the executable tree of a document's main tree for one robot: a robot blackboard
/// (nodes::robotBlackboardSchema) and a generator seeded with `seed`. Behaviours are
/// expanded and SubTrees inlined; every {name} becomes a typed slot. Problems go to `out`
/// and give null.
std::unique_ptr<bt::Tree> buildTree(const TreeDocument& document, const BehaviourLibrary& library,
                                    std::uint64_t seed, bt::Diagnostics& out);

/// The same for one compact element subtree (e.g. a GP genome); <SubTree ID> references are
/// looked up in the element's own document. `file` names it in diagnostics.
std::unique_ptr<bt::Tree> buildTree(const tinyxml2::XMLElement& body, const BehaviourLibrary& library,
                                    std::uint64_t seed, bt::Diagnostics& out, const std::string& file = {});

/// Checks a compact element subtree with exactly the rules of buildTree, without keeping the
/// tree: unknown nodes, children counts, argument count, names, types, ranges and access,
/// SubTree references and recursion. Appends every problem to `out`; true if there was none.
bool checkElement(const tinyxml2::XMLElement& body, const BehaviourLibrary& library, bt::Diagnostics& out,
                  const std::string& file = {});

class TreeIndex;
/// The same, adding to the diagnostics of a whole file (at most bt::limits().max_diagnostics),
/// with the file's trees looked up in `trees` when given (one index for all its trees).
bool checkElement(const tinyxml2::XMLElement& body, const BehaviourLibrary& library, bt::DiagnosticCap& out,
                  const std::string& file = {}, TreeIndex* trees = nullptr);

/// Checks a behaviour's body on its own, its parameters given sample values (used when a
/// library file is loaded).
bool checkBehaviourBody(const Behaviour& behaviour, const BehaviourLibrary& library, bt::DiagnosticCap& out);

/// Size of a tree as the GP counts it (SPEC §12): every element is one node, a behaviour is
/// one node, a SubTree counts as the tree it names. depth: edges from the top node to the
/// deepest leaf (a single leaf has depth 0).
struct TreeStats {
  int nodes = 0;
  int depth = 0;
};
TreeStats treeStats(const tinyxml2::XMLElement& body);

}  // namespace swarmbt::xml
