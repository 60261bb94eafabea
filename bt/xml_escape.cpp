#include "bt/xml_escape.h"

namespace swarmbt::bt {

std::string escapeXml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string xmlAttribute(std::string_view name, std::string_view value) {
  return " " + std::string(name) + "=\"" + escapeXml(value) + "\"";
}

}  // namespace swarmbt::bt
