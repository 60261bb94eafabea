#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace swarmbt::app {

/// One `swarmbt` subcommand. `setup` binds the subcommand's options (kept alive by the
/// closure it returns) and returns the function that runs it and gives the exit status.
struct Command {
  std::string name;
  std::string description;
  std::function<std::function<int()>(CLI::App&)> setup;
};

/// Adds a subcommand; each app/cmd_*.cpp registers its own at static-initialisation time:
///   const bool kRegistered = registerCommand({"check", "...", setupCheck});
bool registerCommand(Command command);
/// All registered subcommands, sorted by name.
std::vector<Command>& commands();

}  // namespace swarmbt::app
