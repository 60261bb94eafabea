#pragma once
#include <CLI/CLI.hpp>

#include "bt/limits.h"

namespace swarmbt::app {

/// Adds the options that raise (or lower) the work and size limits of bt/limits.h to the
/// program, before or after the subcommand: --max-nodes, --max-depth, --max-nesting,
/// --max-trees, --max-diagnostics, --max-attributes, --max-quoted-bytes, --max-gp-nodes. `limits` holds the
/// defaults and receives the values; the caller passes it to bt::setLimits after parsing.
void addLimitOptions(CLI::App& app, bt::Limits& limits);

}  // namespace swarmbt::app
