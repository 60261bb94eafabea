#include "xml/values.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "bt/number_reader.h"
#include "bt/trim.h"

namespace swarmbt::xml {
namespace {

using bt::trim;

/// Numbers follow the one rule of every input (bt/number_reader.h).
std::optional<double> parseNumber(std::string_view s) { return bt::readReal(s); }

bool isIdentifier(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

}  // namespace

std::optional<ArgText> parseArgText(std::string_view text, std::string* error) {
  const std::string_view s = trim(text);
  auto fail = [&](const char* why) -> std::optional<ArgText> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (s.empty()) return fail("an empty value");
  if (s.front() == '{') {
    if (s.back() != '}') return fail("a '{' without its '}'");
    const std::string_view name = trim(s.substr(1, s.size() - 2));
    if (!isIdentifier(name)) return fail("a blackboard name that is not a plain identifier");
    return ArgText{EntryRef{std::string(name)}};
  }
  if (s.front() == '[') {
    if (s.back() != ']') return fail("a '[' without its ']'");
    const std::string_view inner = s.substr(1, s.size() - 2);
    // [r,theta] as tick prints it (JSON), or [r;theta].
    const auto semi = inner.find_first_of(",;");
    if (semi == std::string_view::npos) return fail("a vector that is not [r,theta]");
    const auto r = parseNumber(inner.substr(0, semi));
    const auto theta = parseNumber(inner.substr(semi + 1));
    if (!r || !theta) return fail("a vector whose parts are not both numbers");
    if (*r < 0) return fail("a vector with a negative length");
    return ArgText{PolarLiteral{*r, *theta}};
  }
  if (const auto v = parseNumber(s)) return ArgText{*v};
  return fail("not a number, [r,theta] vector or {entry}");
}

bool isIntegerText(std::string_view text) { return bt::isIntegerText(text); }

std::string formatReal(double value) {
  if (value == 0.0) value = 0.0;  // no "-0.000"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", value);
  double back = 0;
  std::from_chars(buf, buf + std::char_traits<char>::length(buf), back);
  if (back == value) return buf;
  // More decimals are needed to be exact: the shortest fixed form that reads back the same.
  char exact[400];
  const auto res = std::to_chars(exact, exact + sizeof exact, value, std::chars_format::fixed);
  return std::string(exact, res.ptr);
}

std::string formatInteger(double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f", value == 0.0 ? 0.0 : value);
  return buf;
}

std::string formatPolar(PolarLiteral v) { return "[" + formatReal(v.r) + ";" + formatReal(v.theta) + "]"; }

std::string formatLiteral(nodes::ArgType type, double value) {
  return nodes::info(type).integer ? formatInteger(value) : formatReal(value);
}

}  // namespace swarmbt::xml
