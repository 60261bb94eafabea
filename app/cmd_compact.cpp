// swarmbt compact FILE [-o OUT]: any tree file (also one for or from Groot) in canonical compact XML.
#include <memory>

#include "app/command.h"
#include "app/common.h"
#include "xml/groot_import.h"
#include "xml/writer.h"

namespace swarmbt::app {
namespace {

struct CompactOptions {
  std::string file;
  std::string output = "-";
  std::vector<std::string> libraries;
};

int runCompact(const CompactOptions& o) {
  if (outputIsAnInput(o.output, withLibraries(o.file, o.libraries), "compact")) return 1;
  const auto library = loadLibrary(o.libraries);
  if (!library) return 1;
  bt::Diagnostics problems;
  const auto doc = xml::readGrootFile(o.file, *library, problems);
  printDiagnostics(problems);
  if (!doc) return 1;
  return writeOutput(o.output, xml::writeCanonical(*doc, *library), "compact") ? 0 : 1;
}

const bool kRegistered = registerCommand(
    {"compact", "Convert a tree file for or from Groot back to canonical compact XML",
     [](CLI::App& sub) -> std::function<int()> {
       auto o = std::make_shared<CompactOptions>();
       sub.add_option("FILE", o->file, "Tree file: written by swarmbt groot, saved from Groot, or any other form")
           ->required();
       sub.add_option("-o,--output", o->output, "Output file (default: stdout)");
       addLibraryOption(sub, o->libraries);
       sub.footer("Drops what the Groot forms add (TreeNodesModel, explicit syntax, Repeati, SubTree "
                  "blackboard flags, Groot 1's name attributes and separator comments) and folds the "
                  "behaviour trees of swarmbt groot --behaviours subtree back into behaviour elements, "
                  "their SubTree ports into the arguments.");
       return [o] { return runCompact(*o); };
     }});

}  // namespace
}  // namespace swarmbt::app
