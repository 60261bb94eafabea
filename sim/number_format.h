#pragma once
#include <string>

namespace swarmbt::sim {

/// The shortest text that reads back as the same double ("0.1", "-2", "1e-07"); "0" for -0.
std::string formatShortest(double value);

/// The value rounded to `decimals` decimals, without trailing zeros ("1.5708", "2.5", "0");
/// the trace format's numbers (docs/trace-format.md).
std::string formatRounded(double value, int decimals = 4);

/// Appends formatRounded(value, 4) to `out` without a temporary string.
void appendRounded4(std::string& out, double value);

}  // namespace swarmbt::sim
