#pragma once
// The command-line fuzz target's check: the whole program on the command lines of the bytes.
#include <string_view>

#include "fuzz/fuzz_checks.h"

namespace swarmbt::fuzz {

/// Runs app::runProgram on each command line of cliCommands(bytes) (fuzz/cli_arguments.h), one
/// after the other, in the scratch folder of the process (fuzz/cli_sandbox.h, made at the first
/// call), with std::cout and std::cerr captured; then puts the folder back as it was. The
/// properties: every exit status is 0 or 1 and no exception escapes; a status of 1 comes with a
/// message; standard error is whole lines, each at most kLongestDiagnostic bytes besides the file
/// names in it (with the default --max-quoted-bytes); nothing is written beside the scratch folder.
Failure checkCliInput(std::string_view bytes);

/// Makes the scratch folder now (the libFuzzer target does so before the first input).
void prepareCliSandbox();

}  // namespace swarmbt::fuzz
