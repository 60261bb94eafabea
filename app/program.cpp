// The program: one CLI::App per call with every registered subcommand, then the one that was
// asked for. Library code never prints or exits: commands turn errors into messages on stderr
// and an exit status.
//
// Exit status, one rule for the whole program (README, docs/reliability.md): 0 when the
// command did its work (and for --help and --version), 1 for every error: bad input files,
// bad command-line options or values (CLI11's own codes, 105, 106, ..., become 1), files that
// cannot be written.
#include "app/program.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <map>

#include "app/cli_messages.h"
#include "app/command.h"
#include "app/common.h"
#include "app/limit_options.h"
#include "app/mpi_farm.h"
#include "app/reading_option.h"

namespace swarmbt::app {

int runProgram(int argc, char** argv) {
  CLI::App app{"swarmbt: behaviour-tree controllers for robot swarms (collective transport)", "swarmbt"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "swarmbt 0.1.0");
  app.fallthrough();  // the limit options and --main-tree may follow the subcommand too
  app.failure_message(usageErrorMessage);
  bt::Limits limits;
  bt::setLimits(limits);  // the defaults while parsing, as in a fresh process, whatever a call before set
  addLimitOptions(app, limits);
  xml::ReadingOptions reading;
  xml::setReadingOptions(reading);  // as the limits: a call starts from the defaults
  addReadingOptions(app, reading);
  // The registry holds each command once (they register at static initialisation); sorting it
  // again on a later call changes nothing.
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
    // Under an MPI launcher every rank parses the same command line: rank 0 alone says what is
    // wrong (or prints the help) and fails the job; the others leave quietly with status 0, for
    // a failing rank would have the launcher kill rank 0 before it has printed anything.
    if (launcherRank() > 0) return 0;
    return app.exit(e) == 0 ? 0 : 1;  // prints help or "error: ..."; every usage error is status 1
  }
  bt::setLimits(limits);
  xml::setReadingOptions(reading);
  for (auto& [sub, run] : runners)
    if (sub->parsed()) {
      int status = 1;
      try {
        status = run();
      } catch (const std::exception& e) {
        std::cerr << "swarmbt " << sub->get_name() << ": error: " << e.what() << "\n";
        return 1;
      }
      // Every command's standard output ends here: a write that failed (a full disk, a closed
      // pipe, /dev/full) is one line and status 1, whichever command wrote it.
      if (!flushStandardOutput()) {
        const int why = standardOutputError();
        std::cerr << "swarmbt " << sub->get_name() << ": cannot write standard output"
                  << (why != 0 ? std::string(": ") + std::strerror(why) : std::string()) << "\n";
        return 1;
      }
      return status;
    }
  return 1;
}

}  // namespace swarmbt::app
