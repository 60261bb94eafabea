#pragma once
#include <string>
#include <string_view>

#include <tinyxml2.h>

namespace swarmbt::xml {

/// A one-line reason for a tinyxml2 parse failure ("empty file", "mismatched closing tag", ...).
std::string describeXmlError(const tinyxml2::XMLDocument& doc);

/// The 1-based line of the first NUL byte in `text`, 0 if there is none. tinyxml2 stops
/// reading at a NUL, so whatever follows it would be dropped without a word.
int nulByteLine(std::string_view text);
/// The diagnostic for it.
std::string nulByteMessage();

}  // namespace swarmbt::xml
