#pragma once
#include <string>

namespace swarmbt::sim {

/// The shortest text that reads back as the same double ("0.1", "-2", "1e-07"); "0" for -0.
std::string formatShortest(double value);

}  // namespace swarmbt::sim
