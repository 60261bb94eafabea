// The registry of subcommands: each app/cmd_*.cpp adds its own at static-initialisation time.
#include "app/command.h"

namespace swarmbt::app {

std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

bool registerCommand(Command command) {
  commands().push_back(std::move(command));
  return true;
}

}  // namespace swarmbt::app
