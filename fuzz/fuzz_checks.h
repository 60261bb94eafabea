#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace swarmbt::fuzz {

/// One fuzz input through one reader, with the properties that must hold for every input.
/// Each returns nullopt when they hold and a description of the broken property otherwise;
/// a crash, a leak or undefined behaviour is found by the sanitizers around it. The libFuzzer
/// targets (fuzz/*_fuzzer.cpp) abort on a broken property; the normal test suite
/// (tests/fuzz/) runs every seed and every regression input through the same functions.
using Failure = std::optional<std::string>;

/// The tree reader, checker, builder and writer: a tree that reads without a diagnostic
/// builds without one ("what checks also builds") and ticks; fmt of fmt is fmt; its
/// expansion reads back.
Failure checkTreeInput(std::string_view text);
/// The behaviour-library reader: a library that loads can be used by a tree.
Failure checkLibraryInput(std::string_view text);
/// The scenario reader: a scenario that reads writes back to text that reads as the same.
Failure checkScenarioInput(std::string_view text);
/// The GP configuration reader: readConfigText(writeConfigText(c)) gives c back.
Failure checkConfigInput(std::string_view text);
/// The trace reader (swarmbt simulate --trace files).
Failure checkTraceInput(std::string_view text);
/// The scenario generators (<LoadGrid>, <LoadScatter>): the bytes choose an arena, porter counts
/// 2..8 (one or a list), counts, regions, gaps, angles and seeds; the scenario they make goes
/// through checkScenarioInput, and one that reads holds as many loads as it asked for.
Failure checkGeneratorInput(std::string_view bytes);
/// The scenario text checkGeneratorInput makes of `bytes` (the corpus and the tests show it).
std::string generatorScenario(std::string_view bytes);

/// The longest a diagnostic line may be besides its file name, with the default
/// --max-quoted-bytes (80): a property of every reader above.
inline constexpr std::size_t kLongestDiagnostic = 2000;

/// Limits the fuzz targets run under: the defaults, with fewer nodes, so that one input
/// stays within libFuzzer's time budget (the properties hold under any limits).
void setFuzzLimits();

}  // namespace swarmbt::fuzz
