#include "bt/xml_prescan.h"

#include <utility>

#include "bt/limits.h"

namespace swarmbt::bt {
namespace {

constexpr const char* kNul = "a NUL byte (a file of text holds none; nothing after it can be read)";

/// Where a comment, CDATA section, declaration or processing instruction that starts at `i`
/// ends (one past it); npos when none starts there. They hold no attributes.
std::size_t specialEnd(std::string_view text, std::size_t i) {
  static constexpr std::pair<std::string_view, std::string_view> kKinds[] = {
      {"<!--", "-->"}, {"<![CDATA[", "]]>"}, {"<?", "?>"}, {"<!", ">"}};
  for (const auto& [open, close] : kKinds)
    if (text.substr(i, open.size()) == open) {
      const std::size_t at = text.find(close, i + open.size());
      return at == std::string_view::npos ? text.size() : at + close.size();
    }
  return std::string_view::npos;
}

}  // namespace

std::string prescanXml(std::string_view text, int& line) {
  const std::size_t most = limits().max_attributes;
  enum class In { Text, Tag, Quote } in = In::Text;
  char quote = 0;
  std::size_t attributes = 0;
  int tagLine = 1;
  line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\0') return kNul;
    if (c == '\n') ++line;
    if (in == In::Text && c == '<') {
      if (const std::size_t end = specialEnd(text, i); end != std::string_view::npos) {
        for (std::size_t k = i + 1; k < end; ++k) {
          if (text[k] == '\0') return kNul;
          if (text[k] == '\n') ++line;
        }
        i = end - 1;
        continue;
      }
      in = In::Tag;
      attributes = 0;
      tagLine = line;
    } else if (in == In::Tag) {
      if (c == '"' || c == '\'') {
        in = In::Quote;
        quote = c;
      } else if (c == '=' && ++attributes > most) {
        line = tagLine;
        return "an element with more than " + std::to_string(most) + " attributes (--max-attributes raises the limit)";
      } else if (c == '>') {
        in = In::Text;
      }
    } else if (in == In::Quote && c == quote) {
      in = In::Tag;
    }
  }
  return {};
}

}  // namespace swarmbt::bt
