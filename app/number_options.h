#pragma once
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace swarmbt::app {

/// Validators for numeric command-line options that read the value with the one number
/// reader of every input (bt/number_reader.h): "--seed -1", "--seed ''", a seed past 2^64,
/// "0x10" or "+-1" are errors, never read as something else. Each rewrites the value to its
/// plain decimal form for CLI11 to convert.

/// An integer in [min, max] (in place of CLI::Range on integer options).
CLI::Validator integerIn(std::int64_t min, std::int64_t max);
/// An integer in 0..2^64-1 (seeds).
CLI::Validator unsignedInteger();
/// A finite real number.
CLI::Validator realNumber();
/// A finite real number in [min, max]; `range` names the interval in messages ("-1e9..1e9").
CLI::Validator realNumberIn(double min, double max, const std::string& range);

}  // namespace swarmbt::app
