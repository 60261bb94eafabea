#include "bt/number_reader.h"

#include <charconv>
#include <cmath>

#include "bt/trim.h"

namespace swarmbt::bt {
namespace {

bool digit(char c) { return c >= '0' && c <= '9'; }

/// The text without its sign; `negative` says which sign it had. Empty when malformed.
std::string_view unsign(std::string_view s, bool& negative) {
  negative = false;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  if (s.empty() || !(digit(s[0]) || s[0] == '.')) return {};
  return s;
}

}  // namespace

std::optional<double> readReal(std::string_view text) {
  bool negative = false;
  const std::string_view s = unsign(trim(text), negative);
  if (s.empty()) return std::nullopt;
  for (char c : s)  // no "inf", "nan", hexadecimal or a second sign outside an exponent
    if (!(digit(c) || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+')) return std::nullopt;
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return negative ? -v : v;
}

bool isIntegerText(std::string_view text) {
  bool negative = false;
  const std::string_view s = unsign(trim(text), negative);
  if (s.empty()) return false;
  for (char c : s)
    if (!digit(c)) return false;
  return true;
}

std::optional<std::int64_t> readInteger(std::string_view text, std::int64_t min, std::int64_t max) {
  if (!isIntegerText(text)) return std::nullopt;
  std::string_view s = trim(text);
  if (s[0] == '+') s.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || v < min || v > max) return std::nullopt;
  return v;
}

std::optional<std::uint64_t> readUnsigned(std::string_view text) {
  if (!isIntegerText(text)) return std::nullopt;
  std::string_view s = trim(text);
  if (s[0] == '-') return std::nullopt;
  if (s[0] == '+') s.remove_prefix(1);
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace swarmbt::bt
