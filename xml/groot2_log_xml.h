#pragma once
#include <string>

#include <tinyxml2.h>

#include "bt/tree_outline.h"

namespace swarmbt::xml {

/// The tree as BehaviorTree.CPP 4 writes it into Groot 2's log (WriteTreeToXML with metadata,
/// src/xml_parsing.cpp): <root BTCPP_format="4">, then one <BehaviorTree ID=... _fullpath=...>
/// per tree instance, the main tree first and then one per SubTree node in pre-order, each node
/// with its name, its "_uid" and its ports, a SubTree node with its ID and "_fullpath" in place
/// of the name (its tree is the instance of that path), and the <TreeNodesModel> of the Groot 2
/// file (`declared`, copied; may be null). Paths are BehaviorTree.CPP's: a SubTree's label,
/// else "ID::uid", below its parent's path with "/".
std::string groot2LogXml(const bt::TreeOutline& outline, const tinyxml2::XMLElement* declared);

}  // namespace swarmbt::xml
