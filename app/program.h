#pragma once
// The whole `swarmbt` program as a function: main.cpp calls it, and so does the command-line
// fuzz target (fuzz/cli_fuzzer.cpp), many times in one process.

namespace swarmbt::app {

/// Parses the command line (argv[0] is the program's name), runs the subcommand and gives the
/// exit status: 0 when it did its work (and for --help and --version), 1 for every error
/// (docs/reliability.md). Writes to std::cout and std::cerr only. Each call starts from the
/// default limits (bt/limits.h), whatever an earlier call set.
int runProgram(int argc, char** argv);

}  // namespace swarmbt::app
