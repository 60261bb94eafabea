#include "app/reading_option.h"

namespace swarmbt::app {

void addReadingOptions(CLI::App& app, xml::ReadingOptions& options) {
  app.add_option("--main-tree", options.main_tree,
                 "The ID of the tree that runs, for every tree file read: over the file's main_tree_to_execute "
                 "and the rule for files without it (a file without such a tree is an error)")
      ->check([](const std::string& id) { return id.empty() ? std::string("the tree ID is empty") : std::string(); })
      ->group("Reading trees");
}

}  // namespace swarmbt::app
