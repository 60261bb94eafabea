#pragma once
#include <string>

#include <tinyxml2.h>

namespace swarmbt::xml {

/// The path of an element for diagnostics, from its <BehaviorTree> (or from the top of a
/// detached subtree): /BehaviorTree[MainTree]/ReactiveSequence/Mulav. Among siblings of the
/// same name a 1-based index is added: /BehaviorTree[MainTree]/Sequence/Mulav[2]. Names and
/// IDs are quoted with bt::quoted; past 12 steps the middle ones are counted, not listed:
/// /BehaviorTree[Main]/Sequence/Sequence/... (80 more)/Sequence/.../Mulav.
std::string elementPath(const tinyxml2::XMLElement& element);

}  // namespace swarmbt::xml
