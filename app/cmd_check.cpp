// swarmbt check FILE...: checks tree files, prints "FILE: ok (N nodes, depth D)" for each good one.
#include <iostream>
#include <memory>

#include "app/command.h"
#include "app/common.h"
#include "xml/builder.h"

namespace swarmbt::app {
namespace {

struct CheckOptions {
  std::vector<std::string> files;
  std::vector<std::string> libraries;
};

int runCheck(const CheckOptions& o) {
  const auto library = loadLibrary(o.libraries);
  if (!library) return 1;
  int status = 0;
  for (const auto& file : o.files) {
    const auto doc = loadTree(file, *library);
    if (!doc) {
      status = 1;
      continue;
    }
    const xml::TreeStats s = xml::treeStats(*doc->mainBody());
    std::cout << file << ": ok (" << s.nodes << (s.nodes == 1 ? " node" : " nodes") << ", depth " << s.depth << ")\n";
  }
  return status;
}

const bool kRegistered = registerCommand(
    {"check", "Check behaviour-tree files: syntax, nodes, arguments, entries; all problems at once",
     [](CLI::App& sub) -> std::function<int()> {
       auto o = std::make_shared<CheckOptions>();
       sub.add_option("FILE", o->files, "Tree files (XML)")->required();
       addLibraryOption(sub, o->libraries);
       sub.footer("Prints FILE: ok (N nodes, depth D) per good file (nodes of the main tree as written, a "
                  "behaviour counting as one; depth in edges). Problems go to stderr as FILE:LINE: PATH: "
                  "message; the exit status is 1 if any file is bad.");
       return [o] { return runCheck(*o); };
     }});

}  // namespace
}  // namespace swarmbt::app
