#pragma once
#include <CLI/CLI.hpp>

#include "xml/reading_options.h"

namespace swarmbt::app {

/// Adds --main-tree ID to the program, before or after the subcommand: the tree that runs, for
/// every tree file the command reads (xml/reading_options.h). `options` receives the value; the
/// caller passes it to xml::setReadingOptions after parsing.
void addReadingOptions(CLI::App& app, xml::ReadingOptions& options);

}  // namespace swarmbt::app
