#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include <tinyxml2.h>

#include "xml/behaviour_library.h"
#include "xml/tree_index.h"

namespace swarmbt::xml {

/// What a tree becomes once every SubTree and behaviour is inlined (expandDocument, buildTree).
struct InlinedSize {
  static constexpr std::uint64_t kSaturated = std::uint64_t{1} << 62;  ///< nodes stop counting here
  std::uint64_t nodes = 0;  ///< primitive and unknown nodes, at most kSaturated
  int depth = 0;            ///< edges from the top node to the deepest leaf
  int nesting = 0;          ///< SubTrees and behaviours inside each other on the deepest such path
};

/// Inlined sizes, computed once per tree and behaviour body and remembered (a file whose trees
/// each use the next one twice costs as many steps as it has elements, not 2^depth), with an
/// explicit stack instead of recursion over the nesting. A use that recurses counts as one
/// node (the checker reports it). Bodies must not change while this object is in use.
class InlinedSizes {
 public:
  explicit InlinedSizes(const BehaviourLibrary& library) : library_(library) {}

  /// A tree's top node, SubTrees looked up in its document.
  InlinedSize ofTree(const tinyxml2::XMLElement& body) { return of(body, true); }
  /// A behaviour's body (a SubTree in it is not followed: the checker rejects it).
  InlinedSize ofBehaviour(const Behaviour& behaviour) { return of(*behaviour.body, false); }
  /// Elements looked at so far: the work done.
  std::uint64_t elementsVisited() const { return visited_; }

 private:
  struct Ref {
    const tinyxml2::XMLElement* body;
    bool tree;
    int depth;  ///< depth of the element the body replaces
  };
  struct Frame {
    const tinyxml2::XMLElement* body;
    std::vector<Ref> refs;
    std::size_t next = 0;
    InlinedSize size;
  };
  InlinedSize of(const tinyxml2::XMLElement& body, bool tree);
  Frame scan(const tinyxml2::XMLElement& body, bool tree);

  const BehaviourLibrary& library_;
  TreeIndex trees_;
  std::unordered_map<const tinyxml2::XMLElement*, InlinedSize> done_;
  std::unordered_set<const tinyxml2::XMLElement*> open_;
  std::uint64_t visited_ = 0;
};

/// The diagnostic for a size over bt::limits() (nodes, depth, nesting), naming `what`
/// ("the main tree MainTree", "behaviour Porter") and the option that raises the limit.
std::optional<std::string> inlinedSizeProblem(const InlinedSize& size, const std::string& what);

}  // namespace swarmbt::xml
