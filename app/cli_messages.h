#pragma once
// CLI11's messages with the input values in them quoted as every message of swarmbt quotes one
// (bt::quoted: a long value by its start and length). CLI11 repeats a value whole: `--groot`
// with a megabyte of digits, or a megabyte-long unknown option, made a megabyte-long line.
#include <CLI/CLI.hpp>

#include <string>

namespace swarmbt::app {

/// `check` with the value in its message quoted (in place of CLI::IsMember and the like).
CLI::Validator quotingValue(CLI::Validator check);

/// What the program prints for a command-line error `e`: CLI11's own message and its "Run with
/// --help" line, with each argument it lists as unexpected quoted.
std::string usageErrorMessage(const CLI::App* app, const CLI::Error& e);

}  // namespace swarmbt::app
