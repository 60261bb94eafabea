#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace swarmbt::bt {

/// Checks the text of an XML file for what tinyxml2 would handle silently or slowly, before it
/// is parsed (one pass, no allocation):
/// - a NUL byte: tinyxml2 stops reading there, so whatever follows would be dropped;
/// - an element with more than limits().max_attributes attributes: tinyxml2 compares every
///   attribute with every earlier one, so 10^5 of them would take minutes.
/// Returns "" when neither is found, else the message, and sets `line` (1-based).
std::string prescanXml(std::string_view text, int& line);

}  // namespace swarmbt::bt
