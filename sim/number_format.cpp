#include "sim/number_format.h"

#include <charconv>
#include <cmath>

namespace swarmbt::sim {

std::string formatShortest(double value) {
  if (value == 0.0) return "0";
  if (!std::isfinite(value)) return "0";  // never produced by the simulator
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace swarmbt::sim
