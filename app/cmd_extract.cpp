// swarmbt extract FILE --index N [-o OUT]: one individual of an evolution run's population file
// (population/gen-NNNN.xml) or state.xml as a controller file, framed as best.xml is.
#include <iostream>
#include <memory>

#include "app/command.h"
#include "app/common.h"
#include "app/number_options.h"
#include "gp/stored_individual.h"

namespace swarmbt::app {
namespace {

struct ExtractOptions {
  std::string file;
  int index = 0;
  std::string output = "-";
  std::vector<std::string> libraries;
};

int runExtract(const ExtractOptions& o) {
  if (outputIsAnInput(o.output, withLibraries(o.file, o.libraries), "extract")) return 1;
  const auto library = loadLibrary(o.libraries);
  if (!library) return 1;
  bt::Diagnostics problems;
  const auto individual = gp::readStoredIndividual(o.file, o.index, *library, problems);
  if (!individual) {
    printDiagnostics(problems);
    return 1;
  }
  return writeOutput(o.output, gp::storedIndividualXml(*individual, *library), "extract") ? 0 : 1;
}

const bool kRegistered = registerCommand(
    {"extract", "Take one individual out of an evolution run's population file as a controller file",
     [](CLI::App& sub) -> std::function<int()> {
       auto o = std::make_shared<ExtractOptions>();
       sub.add_option("FILE", o->file, "population/gen-NNNN.xml of an evolution run, or its state.xml")->required();
       sub.add_option("--index", o->index, "the individual's index attribute")->required()->check(integerIn(0, 1000000));
       sub.add_option("-o,--output", o->output, "Output file (default: stdout)");
       addLibraryOption(sub, o->libraries);
       sub.footer("Writes the individual's genome in the frame ReactiveFallback(Avoidance, evolved), as best.xml "
                  "holds it, under a comment naming its generation, origin and fitness: a file that simulate, "
                  "check and groot read. Example: swarmbt extract runs/demo/population/gen-0010.xml --index 3 "
                  "-o ind3.xml");
       return [o] { return runExtract(*o); };
     }});

}  // namespace
}  // namespace swarmbt::app
