#pragma once
#include <string>
#include <string_view>

#include <tinyxml2.h>

namespace swarmbt::xml {

/// A one-line reason for a tinyxml2 parse failure ("empty file", "mismatched closing tag", ...).
std::string describeXmlError(const tinyxml2::XMLDocument& doc);

/// bt::prescanXml as a diagnostic message ("malformed XML: a NUL byte ..."), "" when the text
/// may be given to tinyxml2; `line` is set to where the problem is.
std::string prescanProblem(std::string_view text, int& line);

}  // namespace swarmbt::xml
