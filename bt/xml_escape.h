#pragma once
#include <string>
#include <string_view>

namespace swarmbt::bt {

/// Text with & < > " replaced by their entities, for attribute values and text written by hand.
std::string escapeXml(std::string_view text);

/// ` name="escaped value"`, with the leading space.
std::string xmlAttribute(std::string_view name, std::string_view value);

}  // namespace swarmbt::bt
