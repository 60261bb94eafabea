#pragma once
#include <tinyxml2.h>

#include "xml/behaviour_library.h"
#include "xml/tree_document.h"

namespace swarmbt::xml {

/// The main tree with every behaviour replaced by its body (arguments substituted,
/// recursively) and every <SubTree> inlined: a one-tree document of primitive nodes only.
/// The document must have been read without errors.
TreeDocument expandDocument(const TreeDocument& document, const BehaviourLibrary& library);

/// Appends to `parent` an expanded deep copy of `element` (which may live in any document).
void appendExpanded(const tinyxml2::XMLElement& element, const BehaviourLibrary& library,
                    tinyxml2::XMLNode& parent);

}  // namespace swarmbt::xml
