// swarmbt: behaviour-tree controllers for robot swarms. Each subcommand lives in its own
// app/cmd_*.cpp; this file only dispatches. Library code never prints or exits: commands turn
// errors into messages on stderr and an exit status.
#include <algorithm>
#include <iostream>
#include <map>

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

int main(int argc, char** argv) {
  using namespace swarmbt::app;
  CLI::App app{"swarmbt: behaviour-tree controllers for robot swarms (collective transport)", "swarmbt"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "swarmbt 0.1.0");
  auto& all = commands();
  std::sort(all.begin(), all.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  std::map<CLI::App*, std::function<int()>> runners;
  for (const Command& c : all) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    runners[sub] = c.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);  // prints help or "error: ..." and gives the exit status
  }
  for (auto& [sub, run] : runners)
    if (sub->parsed()) {
      try {
        return run();
      } catch (const std::exception& e) {
        std::cerr << "swarmbt " << sub->get_name() << ": error: " << e.what() << "\n";
        return 1;
      }
    }
  return 1;
}
