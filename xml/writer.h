#pragma once
#include <string>

#include <tinyxml2.h>

#include "xml/behaviour_library.h"
#include "xml/tree_document.h"

namespace swarmbt::xml {

/// Canonical compact XML of a whole document (SPEC §3): two-space indentation, one element
/// per line, attributes in the order name, arg0..argN, literals in canonical form (see
/// values.h), comments kept, the XML declaration kept if the input had one, and
/// <root main_tree_to_execute=...> always written. writeCanonical(read(writeCanonical(x)))
/// == writeCanonical(x).
std::string writeCanonical(const TreeDocument& document, const BehaviourLibrary& library);

/// Canonical text of one element subtree, each line indented by `indent` levels (two spaces each).
std::string writeCanonicalElement(const tinyxml2::XMLElement& element, const BehaviourLibrary& library,
                                  int indent = 0);

}  // namespace swarmbt::xml
