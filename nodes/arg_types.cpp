#include "nodes/arg_types.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

namespace swarmbt::nodes {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const std::array<ArgTypeInfo, 10> kInfos{{
    {ArgType::I8, "i8", "int", false, false, false, true, -128, 127, 1, -128, 127,
     "signed 8-bit integer"},
    {ArgType::Angle8, "angle8", "int", false, false, false, true, -128, 127, 1, -128, 127,
     "angle pi*i/128 as a signed 8-bit integer"},
    {ArgType::Fx53, "fx53", "double", false, false, false, false, -16.0, 15.875, 0.125, -16.0,
     15.875, "signed 5.3 fixed point"},
    {ArgType::F32, "f32", "double", false, false, false, false, -kInf, kInf, 0, -32, 32,
     "real number"},
    {ArgType::F5, "f5", "double", false, false, false, false, -5, 5, 0, -5, 5,
     "real number in [-5, 5]"},
    {ArgType::N100, "n100", "int", false, false, false, true, 1, 100, 1, 1, 100,
     "integer 1..100"},
    {ArgType::ScalarRead, "S", "double", true, false, false, false, 0, 0, 0, 0, 0,
     "scalar blackboard entry (read)"},
    {ArgType::VectorRead, "V", "Vector", true, true, false, false, 0, 0, 0, 0, 0,
     "vector blackboard entry (read)"},
    {ArgType::ScalarWrite, "S!", "double", true, false, true, false, 0, 0, 0, 0, 0,
     "scalar blackboard entry (written)"},
    {ArgType::VectorWrite, "V!", "Vector", true, true, true, false, 0, 0, 0, 0, 0,
     "vector blackboard entry (written)"},
}};

std::string fixed3(double v) {
  if (v == 0.0) v = 0.0;  // ceil(-0.5) is -0: no "-0.000"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

}  // namespace

const ArgTypeInfo& info(ArgType type) { return kInfos[static_cast<std::size_t>(type)]; }

std::optional<ArgType> argTypeFromCode(std::string_view code) {
  for (const auto& i : kInfos)
    if (i.code == code) return i.type;
  return std::nullopt;
}

double angle8ToRadians(double i) { return std::numbers::pi * i / 128.0; }

std::optional<LiteralProblem> checkLiteral(ArgType type, double value) {
  const ArgTypeInfo& t = info(type);
  if (t.entry) return std::nullopt;
  if (!std::isfinite(value)) return LiteralProblem{"a finite number", ""};
  if (type == ArgType::Fx53) {
    const double scaled = value * 8.0;
    if (value < t.min || value > t.max) {
      const double nearest = value < t.min ? t.min : t.max;
      return LiteralProblem{"in -16.000..15.875 (5.3 fixed point)", "the nearest legal value is " + fixed3(nearest)};
    }
    if (scaled != std::floor(scaled)) {
      const double lo = std::floor(scaled) / 8.0, hi = std::ceil(scaled) / 8.0;
      return LiteralProblem{"a multiple of 0.125 (5.3 fixed point)",
                            "the nearest legal values are " + fixed3(lo) + " and " + fixed3(hi)};
    }
    return std::nullopt;
  }
  // Only integer types have finite bounds to print: f32's are ±infinity, which no int holds.
  if (t.integer && (value != std::floor(value) || value < t.min || value > t.max))
    return LiteralProblem{"an integer in " + std::to_string(static_cast<int>(t.min)) + ".." +
                              std::to_string(static_cast<int>(t.max)),
                          ""};
  if (value < t.min || value > t.max)
    return LiteralProblem{"a real number in [" + fixed3(t.min) + ", " + fixed3(t.max) + "]", ""};
  return std::nullopt;
}

}  // namespace swarmbt::nodes
