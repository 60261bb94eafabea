#pragma once
#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bt/diagnostic.h"
#include "xml/behaviour_library.h"
#include "xml/tree_document.h"

namespace swarmbt::app {

/// Prints diagnostics on stderr, one per line.
void printDiagnostics(const bt::Diagnostics& diagnostics);

/// The shipped behaviour library plus the user's --library files; nullopt (after printing
/// the problems) if one of them is bad.
std::optional<xml::BehaviourLibrary> loadLibrary(const std::vector<std::string>& extraFiles);

/// Reads a tree file; nullopt after printing its problems.
std::optional<xml::TreeDocument> loadTree(const std::string& path, const xml::BehaviourLibrary& library);

/// Writes text to a file atomically, or to stdout when path is "-"; false after printing why.
bool writeOutput(const std::string& path, const std::string& text, const std::string& command);
/// The seeds first, first + 1, ..., of `runs` runs; nullopt after printing "swarmbt COMMAND:
/// ..." when they would go past 2^64 - 1 (and wrap to 0).
std::optional<std::vector<std::uint64_t>> consecutiveSeeds(std::uint64_t first, int runs, const std::string& command);
/// `file` and the --library files: the inputs of a tree command.
std::vector<std::string> withLibraries(const std::string& file, const std::vector<std::string>& libraries);
/// Whether `output` names the same file as one of `inputs` (through links and relative
/// paths); then prints "swarmbt COMMAND: the output OUT is the input IN; ..." and nothing may
/// be written. A command never overwrites what it reads: `fmt -i` is the one in-place rewrite.
bool outputIsAnInput(const std::string& output, const std::vector<std::string>& inputs, const std::string& command);
/// Flushes standard output; false when a write to it failed, now or before (main.cpp then says
/// so with standardOutputError's reason).
bool flushStandardOutput();
/// The errno of the first failed write to standard output, or 0.
int standardOutputError();

/// With --png: converts the written SVG to a PNG beside it (FILE.svg -> FILE.png); false after
/// printing why it could not.
bool writePngBeside(const std::string& svgPath);

/// Adds the common --library option.
void addLibraryOption(CLI::App& app, std::vector<std::string>& files);

}  // namespace swarmbt::app
