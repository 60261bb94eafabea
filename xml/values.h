#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "bt/vec2.h"
#include "nodes/arg_types.h"

namespace swarmbt::xml {

/// A polar vector literal `[r;θ]` as written (θ in radians, not wrapped).
struct PolarLiteral {
  double r = 0.0;
  double theta = 0.0;
  bt::Vec2 cartesian() const { return bt::Vec2::polar(r, theta); }
};

/// A blackboard reference `{name}`.
struct EntryRef {
  std::string name;
};

/// What an attribute value says, before it is checked against an argument type.
using ArgText = std::variant<double, PolarLiteral, EntryRef>;

/// Parses an argument value: a number (integer or real), `[r;θ]` or `{name}`. Leading and
/// trailing spaces are ignored. nullopt with `error` set when it is none of these.
std::optional<ArgText> parseArgText(std::string_view text, std::string* error);

/// Whether the text is an integer literal (no '.', no exponent): "5", "-128".
bool isIntegerText(std::string_view text);

/// Canonical text of a real: at least three decimals ("2.500", "-5.000"), more only when the
/// value needs them to be exact ("0.0995"), so formatting never changes a tree's behaviour.
std::string formatReal(double value);
/// Canonical text of an integer-valued literal: "5".
std::string formatInteger(double value);
/// Canonical `[r;θ]`: each part as formatReal.
std::string formatPolar(PolarLiteral v);
/// Canonical text of a literal of the given argument type.
std::string formatLiteral(nodes::ArgType type, double value);

}  // namespace swarmbt::xml
