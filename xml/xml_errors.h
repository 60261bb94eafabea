#pragma once
#include <string>

#include <tinyxml2.h>

namespace swarmbt::xml {

/// A one-line reason for a tinyxml2 parse failure ("empty file", "mismatched closing tag", ...).
std::string describeXmlError(const tinyxml2::XMLDocument& doc);

}  // namespace swarmbt::xml
