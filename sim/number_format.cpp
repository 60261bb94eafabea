#include "sim/number_format.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace swarmbt::sim {

std::string formatShortest(double value) {
  if (value == 0.0) return "0";
  if (!std::isfinite(value)) return "0";  // never produced by the simulator; keeps JSON valid
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

namespace {
// Writes the rounded value into buffer; returns its length.
int rounded(char* buffer, std::size_t size, double value, int decimals) {
  if (!std::isfinite(value)) value = 0.0;
  int n = std::snprintf(buffer, size, "%.*f", decimals, value);
  if (n <= 0) return 0;
  // Trim trailing zeros and a trailing point.
  bool hasPoint = false;
  for (int i = 0; i < n; ++i) hasPoint = hasPoint || buffer[i] == '.';
  if (hasPoint) {
    while (n > 0 && buffer[n - 1] == '0') --n;
    if (n > 0 && buffer[n - 1] == '.') --n;
  }
  if (n == 2 && buffer[0] == '-' && buffer[1] == '0') {  // "-0" after rounding
    buffer[0] = '0';
    n = 1;
  }
  return n;
}
}  // namespace

std::string formatRounded(double value, int decimals) {
  char buffer[64];
  const int n = rounded(buffer, sizeof buffer, value, decimals);
  return std::string(buffer, static_cast<std::size_t>(n));
}

void appendRounded4(std::string& out, double value) {
  char buffer[64];
  const int n = rounded(buffer, sizeof buffer, value, 4);
  out.append(buffer, static_cast<std::size_t>(n));
}

}  // namespace swarmbt::sim
