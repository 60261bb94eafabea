#pragma once
#include <string>

namespace swarmbt::xml {

/// How tree files are read beyond what their own text says. The program sets them once from
/// its options before any work starts, as it sets bt::setLimits; the defaults read every file
/// as it is.
struct ReadingOptions {
  /// --main-tree: the ID of the tree that runs, over the file's main_tree_to_execute and the
  /// rule for files without it (README "Trees with several BehaviorTrees"); a file without a
  /// tree of this ID is refused. Empty: the file decides.
  std::string main_tree;
};

const ReadingOptions& readingOptions();
/// Replaces the reading options; call it before any work starts.
void setReadingOptions(const ReadingOptions& options);

}  // namespace swarmbt::xml
