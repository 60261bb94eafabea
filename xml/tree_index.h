#pragma once
#include <string>
#include <string_view>
#include <unordered_map>

#include <tinyxml2.h>

namespace swarmbt::xml {

/// The <BehaviorTree ID=...> elements of documents by ID, hashed, so that following a SubTree
/// costs the same in a file of ten thousand trees as in one of two. Each document is indexed
/// the first time it is asked about; the index must not outlive a change to its trees.
class TreeIndex {
 public:
  /// The tree named `id` in the document of `anywhere` (a bare <BehaviorTree> document element
  /// too), or null. With two trees of one ID, the first (as a linear search finds it).
  const tinyxml2::XMLElement* find(const tinyxml2::XMLElement& anywhere, std::string_view id);

 private:
  using Ids = std::unordered_map<std::string, const tinyxml2::XMLElement*>;
  std::unordered_map<const tinyxml2::XMLDocument*, Ids> documents_;
};

}  // namespace swarmbt::xml
