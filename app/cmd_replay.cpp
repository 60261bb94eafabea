// `swarmbt replay TRACE -o run.html`: the replay page of a simulated run (viz/replay.h).
#include <iostream>
#include <memory>

#include "app/command.h"
#include "app/common.h"
#include "viz/replay.h"
#include "viz/scene_svg.h"

namespace swarmbt::app {
namespace {

struct ReplayOptions {
  std::string trace;
  std::string output;
};

std::function<int()> setupReplay(CLI::App& app) {
  auto opt = std::make_shared<ReplayOptions>();
  app.add_option("TRACE", opt->trace, "trace written by `swarmbt simulate --trace`")->required();
  app.add_option("-o,--output", opt->output, "the HTML file to write (self-contained, opens offline)")->required();
  return [opt] {
    if (outputIsAnInput(opt->output, {opt->trace}, "replay")) return 1;
    bt::Diagnostics diagnostics;
    const std::optional<viz::Trace> trace = viz::readTrace(opt->trace, diagnostics);
    if (!trace) {
      std::cerr << bt::formatAll(diagnostics);
      return 1;
    }
    std::string error;
    if (!viz::writeReplay(*trace, opt->output, &error)) {
      std::cerr << opt->output << ": cannot write: " << error << "\n";
      return 1;
    }
    std::cerr << "wrote " << opt->output << ": " << viz::statusLine(*trace) << "\n";
    return 0;
  };
}

const bool kRegistered =
    registerCommand({"replay", "Write a self-contained HTML page that animates a simulation trace", setupReplay});

}  // namespace
}  // namespace swarmbt::app
