// `swarmbt snapshot TRACE --time T -o frame.svg`: one frame of a run as SVG, drawn as the
// replay page draws it (viz/scene_svg.h).
#include <iostream>
#include <memory>

#include "app/command.h"
#include "app/number_options.h"
#include "app/common.h"
#include "bt/file_io.h"
#include "viz/scene_svg.h"
#include "viz/svg_text.h"
#include "viz/trace.h"

namespace swarmbt::app {
namespace {

struct SnapshotOptions {
  std::string trace;
  std::string output;
  std::optional<double> time_s;
  bool png = false;
};

/// frame.svg -> frame.png; other names get .png appended.
std::function<int()> setupSnapshot(CLI::App& app) {
  auto opt = std::make_shared<SnapshotOptions>();
  app.add_option("TRACE", opt->trace, "trace written by `swarmbt simulate --trace`")->required();
  app.add_option("-t,--time", opt->time_s, "seconds since the start of the run (default: the last step)")
      ->check(realNumber());
  app.add_option("-o,--output", opt->output, "the SVG file to write")->required();
  app.add_flag("--png", opt->png, "also write a PNG beside it (needs rsvg-convert, package librsvg2-bin)");
  return [opt] {
    if (outputIsAnInput(opt->output, {opt->trace}, "snapshot")) return 1;
    bt::Diagnostics diagnostics;
    const std::optional<viz::Trace> trace = viz::readTrace(opt->trace, diagnostics);
    if (!trace) {
      std::cerr << bt::formatAll(diagnostics);
      return 1;
    }
    const double t = opt->time_s.value_or(trace->duration_s());
    if (!(t >= 0.0 && t <= trace->duration_s() + 1e-9)) {
      std::cerr << opt->trace << ": --time " << viz::formatNumber(t, 4) << " is outside the run, 0 to "
                << viz::formatNumber(trace->duration_s(), 4) << " s\n";
      return 1;
    }
    const std::size_t step = viz::stepAt(*trace, t);
    std::string error;
    if (!bt::writeFileAtomic(opt->output, viz::sceneSvg(*trace, step, true), &error)) {
      std::cerr << opt->output << ": cannot write: " << error << "\n";
      return 1;
    }
    std::cerr << "wrote " << opt->output << ": " << viz::timeLabel(trace->steps[step], trace->header.continuous) << "\n";
    return (opt->png && !writePngBeside(opt->output)) ? 1 : 0;
  };
}

const bool kRegistered =
    registerCommand({"snapshot", "Draw one frame of a simulation trace as SVG (for reports)", setupSnapshot});

}  // namespace
}  // namespace swarmbt::app
