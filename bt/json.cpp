#include "bt/json.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "bt/limits.h"

namespace swarmbt::bt {

Json jsonNumber(double v) {
  if (!std::isfinite(v)) return 0;
  constexpr double kExactIntegers = 9007199254740992.0;  // 2^53
  if (v == std::trunc(v) && std::fabs(v) < kExactIntegers) return static_cast<std::int64_t>(v);
  return v;
}

Json jsonRounded(double v, int decimals) {
  if (!std::isfinite(v)) return 0;
  char buffer[400];  // "%.Nf" of the largest double: 309 digits, the point and N decimals
  const int n = std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  double rounded = 0.0;
  if (n <= 0 || n >= static_cast<int>(sizeof buffer) ||
      std::from_chars(buffer, buffer + n, rounded).ec != std::errc())
    return jsonNumber(v);
  return jsonNumber(rounded);
}

std::string jsonText(const Json& value) { return value.dump(-1, ' ', false, Json::error_handler_t::replace); }

std::string jsonTextForHtml(const Json& value) {
  const std::string text = jsonText(value);
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '<': out += "\\u003c"; break;
      case '>': out += "\\u003e"; break;
      case '&': out += "\\u0026"; break;
      default: out += c;
    }
  }
  return out;
}

Json parseJson(std::string_view text, std::string* error) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    if (error) {
      // e.what() is "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ...":
      // keep what follows the position, and give the byte column of the whole text.
      std::string what = e.what();
      const std::size_t column = what.find("column ");
      const std::size_t colon = column == std::string::npos ? std::string::npos : what.find(": ", column);
      if (colon != std::string::npos) what.erase(0, colon + 2);
      // "...; last read: '<the input read so far>'" repeats input: quoted like every input value.
      constexpr std::string_view kLastRead = "; last read: '";
      if (const std::size_t at = what.find(kLastRead); at != std::string::npos && what.back() == '\'') {
        const std::size_t from = at + kLastRead.size();
        what = what.substr(0, from) + quoted(std::string_view(what).substr(from, what.size() - from - 1)) + "'";
      }
      *error = "column " + std::to_string(e.byte == 0 ? 1 : e.byte) + ": " + what;
    }
    return Json(Json::value_t::discarded);
  } catch (const Json::exception& e) {  // out_of_range.406: a number too large for a double
    if (error) {
      std::string what = e.what();
      const std::size_t close = what.find("] ");
      if (what.rfind("[json.exception.", 0) == 0 && close != std::string::npos) what.erase(0, close + 2);
      *error = "column 1: " + what;
    }
    return Json(Json::value_t::discarded);
  }
}

}  // namespace swarmbt::bt
