#pragma once
#include <string>
#include <string_view>

namespace swarmbt::viz {

/// `v` rounded half up to `decimals` places (floor(v·10^d + 0.5) / 10^d, the rule of
/// JavaScript's Math.round), -0 made 0. The replay page rounds with the same formula so that
/// the page and a snapshot draw a frame with identical numbers.
double roundTo(double v, int decimals);

/// The shortest decimal text that reads back as roundTo(v, decimals), without exponent or
/// trailing zeros: the same text as JavaScript's String() of that number.
std::string formatNumber(double v, int decimals);

/// `text` with &, <, >, " and ' escaped for XML/HTML text and attribute values.
std::string xmlEscape(std::string_view text);

}  // namespace swarmbt::viz
