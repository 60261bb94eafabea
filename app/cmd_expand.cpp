// swarmbt expand FILE: the main tree with every behaviour and SubTree inlined.
#include <memory>

#include "app/command.h"
#include "app/common.h"
#include "xml/expand.h"
#include "xml/writer.h"

namespace swarmbt::app {
namespace {

struct ExpandOptions {
  std::string file;
  std::string output = "-";
  std::vector<std::string> libraries;
};

int runExpand(const ExpandOptions& o) {
  if (outputIsAnInput(o.output, withLibraries(o.file, o.libraries), "expand")) return 1;
  const auto library = loadLibrary(o.libraries);
  if (!library) return 1;
  const auto doc = loadTree(o.file, *library);
  if (!doc) return 1;
  const xml::TreeDocument expanded = xml::expandDocument(*doc, *library);
  return writeOutput(o.output, xml::writeCanonical(expanded, *library), "expand") ? 0 : 1;
}

const bool kRegistered = registerCommand(
    {"expand", "Inline every behaviour and SubTree: the same tree of primitive nodes only",
     [](CLI::App& sub) -> std::function<int()> {
       auto o = std::make_shared<ExpandOptions>();
       sub.add_option("FILE", o->file, "Tree file")->required();
       sub.add_option("-o,--output", o->output, "Output file (default: stdout)");
       addLibraryOption(sub, o->libraries);
       return [o] { return runExpand(*o); };
     }});

}  // namespace
}  // namespace swarmbt::app
