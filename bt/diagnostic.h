#pragma once
#include <string>
#include <vector>

namespace swarmbt::bt {

/// One problem found in an input file. Every module reports problems this way and the
/// command-line app prints them with format().
struct Diagnostic {
  std::string file;     ///< the file as the user named it; may be empty (text from memory)
  int line = 0;         ///< 1-based; 0 when unknown (e.g. a GP offspring made in memory)
  std::string path;     ///< element path, e.g. /BehaviorTree[MainTree]/ReactiveSequence/Mulav
  std::string message;  ///< what was expected and what was found

  /// `FILE:LINE: PATH: message`, leaving out the parts that are unknown.
  std::string format() const;
};

using Diagnostics = std::vector<Diagnostic>;

/// All diagnostics, one per line.
std::string formatAll(const Diagnostics& diagnostics);

}  // namespace swarmbt::bt
