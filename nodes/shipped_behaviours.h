#pragma once
#include <string_view>

namespace swarmbt::nodes {

/// The text of nodes/behaviours.xml, the behaviour library of SPEC §6, compiled in. It is read
/// by xml::BehaviourLibrary; its file name in diagnostics is kShippedBehavioursName.
std::string_view shippedBehavioursXml();
inline constexpr std::string_view kShippedBehavioursName = "nodes/behaviours.xml";

}  // namespace swarmbt::nodes
