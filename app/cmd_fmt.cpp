// swarmbt fmt FILE [-i]: canonical compact XML.
#include <iostream>
#include <memory>

#include "app/command.h"
#include "app/common.h"
#include "xml/writer.h"

namespace swarmbt::app {
namespace {

struct FmtOptions {
  std::string file;
  bool inPlace = false;
  std::vector<std::string> libraries;
};

int runFmt(const FmtOptions& o) {
  const auto library = loadLibrary(o.libraries);
  if (!library) return 1;
  const auto doc = loadTree(o.file, *library);
  if (!doc) return 1;
  return writeOutput(o.inPlace ? o.file : "-", xml::writeCanonical(*doc, *library), "fmt") ? 0 : 1;
}

const bool kRegistered = registerCommand(
    {"fmt", "Write a tree file in canonical compact XML",
     [](CLI::App& sub) -> std::function<int()> {
       auto o = std::make_shared<FmtOptions>();
       sub.add_option("FILE", o->file, "Tree file (compact or explicit syntax)")->required();
       sub.add_flag("-i,--in-place", o->inPlace, "Rewrite FILE (atomically) instead of printing");
       addLibraryOption(sub, o->libraries);
       return [o] { return runFmt(*o); };
     }});

}  // namespace
}  // namespace swarmbt::app
