// swarmbt groot FILE [-o OUT] [--groot 1|2] [--behaviours leaf|subtree|inline]: a tree for Groot.
// swarmbt groot --palette [--groot 1|2] [-o OUT]: the palette of every custom node and behaviour.
#include <iostream>
#include <memory>

#include "app/command.h"
#include "app/cli_messages.h"
#include "app/common.h"
#include "xml/groot_export.h"

namespace swarmbt::app {
namespace {

struct GrootCommandOptions {
  std::string file;
  std::string output = "-";
  int groot = 1;
  std::string behaviours = "leaf";
  bool palette = false;
  std::vector<std::string> libraries;
};

int runGroot(const GrootCommandOptions& o) {
  if (outputIsAnInput(o.output, withLibraries(o.file, o.libraries), "groot")) return 1;
  const auto library = loadLibrary(o.libraries);
  if (!library) return 1;
  const xml::GrootVersion version = o.groot == 2 ? xml::GrootVersion::Groot2 : xml::GrootVersion::Groot1;
  if (o.palette) return writeOutput(o.output, xml::writeGrootPalette(*library, version), "groot") ? 0 : 1;
  if (o.file.empty()) {
    std::cerr << "swarmbt groot: give a tree FILE, or --palette\n";
    return 1;
  }
  const auto doc = loadTree(o.file, *library);
  if (!doc) return 1;
  bt::Diagnostics problems;
  const auto text = xml::writeGroot(*doc, *library, {version, *xml::behaviourViewFromString(o.behaviours)}, problems);
  printDiagnostics(problems);
  if (!text) return 1;
  return writeOutput(o.output, *text, "groot") ? 0 : 1;
}

const bool kRegistered = registerCommand(
    {"groot", "Write a tree for the Groot editor (Groot 1 or 2), or the Groot palette",
     [](CLI::App& sub) -> std::function<int()> {
       auto o = std::make_shared<GrootCommandOptions>();
       auto* file = sub.add_option("FILE", o->file, "Tree file (any form swarmbt reads)");
       sub.add_option("-o,--output", o->output, "Output file (default: stdout)");
       sub.add_option("--groot", o->groot, "Groot version: 1 (BehaviorTree.CPP 3, explicit syntax) or 2 "
                                           "(BehaviorTree.CPP 4, compact syntax)")
           ->check(quotingValue(CLI::IsMember({1, 2})))
           ->default_val(1);
       auto* behaviours = sub.add_option("--behaviours", o->behaviours,
                                         "Behaviours as one node each (leaf), as one collapsible subtree "
                                         "each with its arguments as SubTree ports (subtree), or "
                                         "expanded into primitive nodes (inline)")
                              ->check(quotingValue(CLI::IsMember({"leaf", "subtree", "inline"})))
                              ->default_val("leaf");
       sub.add_flag("--palette", o->palette,
                    "Write the palette instead: every custom node and every behaviour, for Groot's "
                    "\"Load palette\"")
           ->excludes(file)
           ->excludes(behaviours);
       addLibraryOption(sub, o->libraries);
       sub.footer("swarmbt compact FILE converts the output (also after saving it from Groot) back to "
                  "canonical compact XML.");
       return [o] { return runGroot(*o); };
     }});

}  // namespace
}  // namespace swarmbt::app
