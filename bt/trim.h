#pragma once
#include <string_view>

namespace swarmbt::bt {

/// `s` without the spaces, tabs and line breaks around it (the number rule of
/// bt/number_reader.h, and every line-based reader).
inline std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

}  // namespace swarmbt::bt
