#include "viz/svg_text.h"

#include <charconv>
#include <cmath>

namespace swarmbt::viz {

double roundTo(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  const double r = std::floor(v * scale + 0.5) / scale;
  return r + 0.0;  // -0 -> 0
}

std::string formatNumber(double v, int decimals) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, roundTo(v, decimals), std::chars_format::fixed);
  if (result.ec != std::errc()) return "0";
  return std::string(buffer, result.ptr);
}

std::string xmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace swarmbt::viz
