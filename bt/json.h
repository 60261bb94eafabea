#pragma once
// JSON, read and written with nlohmann-json (Debian's nlohmann-json3-dev), for every JSON the
// project reads or writes: traces, `simulate --json`, `tick`, the replay page's data.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace swarmbt::bt {

/// A JSON value whose objects keep their members in the order they were added, so that every
/// output keeps the key order of its documented format.
using Json = nlohmann::ordered_json;

/// `v` as a JSON number that is written as the shortest text reading back as exactly `v`:
/// a whole number (|v| < 2^53) as an integer ("2", not "2.0"), -0 as 0, and NaN or ±inf
/// (never produced by the simulator) as 0 so that the output stays valid JSON.
Json jsonNumber(double v);

/// `v` rounded to `decimals` decimals (printf's "%.Nf": round half to even on the exact binary
/// value), as a number written without trailing zeros: 1.57079632 -> 1.5708, 10.0 -> 10,
/// -0.00001 -> 0. The trace format's numbers (docs/trace-format.md).
Json jsonRounded(double v, int decimals);

/// The value as one line of JSON text (no white space). Invalid UTF-8 in a string is written
/// as U+FFFD rather than failing.
std::string jsonText(const Json& value);

/// jsonText() made safe to stand inside an HTML <script> element: `<`, `>` and `&` (which can
/// only occur inside strings) are written as \u003c, \u003e and \u0026.
std::string jsonTextForHtml(const Json& value);

/// Parses one JSON text. On failure returns a discarded value and sets `error` to
/// "column N: what was wrong" (N the 1-based byte column of the problem).
Json parseJson(std::string_view text, std::string* error);

}  // namespace swarmbt::bt
