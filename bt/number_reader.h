#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

namespace swarmbt::bt {

/// The one reader of numbers in swarmbt's inputs: tree arguments, scenario files, the GP
/// configuration, evolution state files, generation tables and command-line values. The
/// rules (docs/reliability.md):
/// - spaces, tabs and line breaks around the number are ignored; nothing else may follow it;
/// - one optional sign, '-' or '+', directly followed by a digit or '.' ("+-1" is refused);
/// - decimal digits only: no hexadecimal ("0x1p3"), no "inf" or "nan";
/// - a real may have a fraction and an exponent ("-3.5e-2") and must be finite
///   (1e999 is refused, not read as infinity);
/// - an integer has digits only and must lie in the range the field asks for (never narrowed).

/// A finite real number.
std::optional<double> readReal(std::string_view text);

/// An integer in [min, max].
std::optional<std::int64_t> readInteger(std::string_view text, std::int64_t min, std::int64_t max);

/// An integer in 0..2^64-1 (seeds); "-1" is refused, not wrapped.
std::optional<std::uint64_t> readUnsigned(std::string_view text);

/// Whether the text is an integer literal by these rules (digits, an optional sign); its
/// range is not checked.
bool isIntegerText(std::string_view text);

}  // namespace swarmbt::bt
