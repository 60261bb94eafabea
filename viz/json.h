#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace swarmbt::viz {

/// A parsed JSON value: enough of RFC 8259 to read trace lines (objects keep their key order;
/// duplicate keys are kept, find() returns the first).
struct JsonValue {
  enum class Kind { Null, Bool, Number, String, Array, Object };
  Kind kind = Kind::Null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> array;
  std::vector<std::pair<std::string, JsonValue>> object;

  bool isNumber() const { return kind == Kind::Number; }
  bool isString() const { return kind == Kind::String; }
  bool isArray() const { return kind == Kind::Array; }
  bool isObject() const { return kind == Kind::Object; }
  /// The member named `key` of an object; nullptr when absent or not an object.
  const JsonValue* find(std::string_view key) const;
};

/// "null", "a boolean", "a number", "a string", "an array", "an object".
std::string_view describe(JsonValue::Kind kind);

/// Parses one JSON text (surrounding white space allowed). On failure returns nullopt and sets
/// `error` to "column N: what was expected" (1-based byte column). Nesting deeper than 64
/// levels is refused rather than risking the stack.
std::optional<JsonValue> parseJson(std::string_view text, std::string* error);

/// `text` as a JSON string literal, quotes included. `<`, `>` and `&` are written as \u00XX so
/// that the result can stand inside an HTML <script> element.
std::string jsonQuote(std::string_view text);

}  // namespace swarmbt::viz
