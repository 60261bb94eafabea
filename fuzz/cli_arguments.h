#pragma once
// The command-line fuzz target's inputs: bytes to `swarmbt` command lines made mostly of the
// program's own words (subcommands, options, option values, numbers, paths of the shipped
// examples and of the scratch folder), bounded so that no input runs long.
#include <string>
#include <string_view>
#include <vector>

namespace swarmbt::fuzz {

/// The arguments of one run of the program, after its name.
using CommandLine = std::vector<std::string>;

/// The words the bytes choose from. Paths are relative to the scratch folder (fuzz/cli_sandbox.h),
/// which holds copies of the examples and fixtures they name, besides /dev/null and /dev/full.
const std::vector<std::string>& cliVocabulary();
/// The vocabulary's paths of examples and fixtures (files and folders of the source tree, and
/// values.txt, a list of axis values): what the scratch folder holds copies of.
const std::vector<std::string>& cliInputPaths();

/// The bytes as 1..3 command lines, run one after the other (a later one may read what an earlier
/// one wrote). Byte by byte: kEnd ends a command line; kRaw, then a length byte L (255: two more
/// bytes give it), then L bytes: a word of the input's own, with '/' made '_' and ".." made "._"
/// so that it names nothing outside the scratch folder; kJoin: the next two words as OPTION=VALUE;
/// kNumber, then a form byte and 8 bytes: a decimal integer or a real (NaN and infinities
/// included); any other byte b: cliVocabulary()[b % its size]. At most 24 words a command line.
/// Then the work is bounded: --runs and --evals at most 2, --generations 2, --population 4,
/// --threads 2, --ticks 100, --values 3 values; simulate and robustness get --scenario
/// examples/scenarios/thesis.xml, robustness --runs 2 and evolve --config tests/data/gp/tiny.xml
/// when they have none (the scratch folder's copies are cut to 0.6 s of simulated time, 4 individuals,
/// 1 generation); /dev/full becomes /dev/null except after an output option (it reads as an endless
/// stream); --png is dropped beside a /dev path (its PNG would go beside it).
std::vector<CommandLine> cliCommands(std::string_view bytes);

/// Bytes that cliCommands reads as `commands` (words of the vocabulary by their byte, others
/// raw): how the seed corpus fuzz/corpus/cli/ is made.
std::string cliBytes(const std::vector<CommandLine>& commands);

/// The arguments of `command` that may be file names: positional ones, and the values of the
/// options that take a path. A message may repeat a file name whole; any other value it quotes
/// (bt::quoted).
std::vector<std::string> cliFileNames(const CommandLine& command);

inline constexpr unsigned char kEnd = 0xFF, kRaw = 0xFE, kJoin = 0xFD, kNumber = 0xFC;

}  // namespace swarmbt::fuzz
