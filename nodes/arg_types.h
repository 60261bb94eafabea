#pragma once
#include <optional>
#include <string>
#include <string_view>

namespace swarmbt::nodes {

/// The typed arguments of SPEC §3.1.
enum class ArgType {
  I8,           ///< signed 8-bit integer, -128..127
  Angle8,       ///< i8 read as the angle π·i/128
  Fx53,         ///< signed 5.3 fixed point: an i8 divided by 8
  F32,          ///< any finite real
  F5,           ///< real in [-5, 5] (behaviour parameters)
  N100,         ///< integer 1..100 (Repeat's cycles)
  ScalarRead,   ///< S: a scalar entry, read
  VectorRead,   ///< V: a vector entry, read
  ScalarWrite,  ///< S!: a scalar entry with write access
  VectorWrite,  ///< V!: a vector entry with write access
};

/// Facts about one argument type: its code in behaviour files and docs, and for literals the
/// legal range, the step (0 for a continuous real) and the range the GP draws from.
struct ArgTypeInfo {
  ArgType type;
  std::string_view code;  ///< "i8", "angle8", "fx53", "f32", "f5", "n100", "S", "V", "S!", "V!"
  std::string_view groot_type;  ///< "int", "double" or "Vector" (SPEC §14)
  bool entry;             ///< a blackboard entry {name}, not a literal
  bool vector;            ///< entry of vector type
  bool write;             ///< entry written by the node
  bool integer;           ///< literal written as an integer
  double min, max;        ///< legal range of a literal (±inf for f32)
  double step;            ///< literal must be a multiple of this (0: any value)
  double gp_min, gp_max;  ///< range the GP draws from
  std::string_view meaning;
};

const ArgTypeInfo& info(ArgType type);
std::optional<ArgType> argTypeFromCode(std::string_view code);

/// π·i/128, the angle an angle8 argument encodes.
double angle8ToRadians(double i);

/// Why a literal is not legal for its type: `expected` completes "argN must be ...", e.g.
/// "a multiple of 0.125 (5.3 fixed point)"; `hint` names the nearest legal values, e.g.
/// "the nearest legal values are 0.250 and 0.375" (may be empty).
struct LiteralProblem {
  std::string expected;
  std::string hint;
};

/// Checks a literal against the type's range and step; nullopt when it is legal.
std::optional<LiteralProblem> checkLiteral(ArgType type, double value);

}  // namespace swarmbt::nodes
