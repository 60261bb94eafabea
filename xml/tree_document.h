#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <tinyxml2.h>

#include "bt/diagnostic.h"
#include "xml/behaviour_library.h"

namespace swarmbt::xml {

/// A behaviour-tree file held as a tinyxml2 document in compact syntax (SPEC §3):
///   <root main_tree_to_execute="ID" ...> <BehaviorTree ID="ID"> ONE-CHILD </BehaviorTree> ... </root>
/// Reading normalises every accepted input form to this: explicit syntax
/// (<Action ID="Mulav"/>, <Control ID=...>, ...) becomes compact (<Mulav/>), Repeati and
/// BehaviorTree.CPP's num_cycles become Repeat/arg0, a bare <BehaviorTree> gets a <root>,
/// attributes Groot adds (name equal to the ID, _uid, ...) are dropped, and <TreeNodesModel>
/// is removed. Elements keep their line numbers for diagnostics.
class TreeDocument {
 public:
  TreeDocument();
  TreeDocument(TreeDocument&&) noexcept;
  TreeDocument& operator=(TreeDocument&&) noexcept;
  ~TreeDocument();

  /// The file name used in diagnostics ("" for text from memory).
  const std::string& file() const { return file_; }
  tinyxml2::XMLDocument& dom() { return *dom_; }
  const tinyxml2::XMLDocument& dom() const { return *dom_; }
  tinyxml2::XMLElement* rootElement();
  const tinyxml2::XMLElement* rootElement() const;

  /// The ID of the tree that runs.
  const std::string& mainTreeId() const { return main_; }
  /// IDs of all trees, in file order.
  std::vector<std::string> treeIds() const;
  /// The <BehaviorTree ID=id> element, or null.
  const tinyxml2::XMLElement* tree(std::string_view id) const;
  tinyxml2::XMLElement* tree(std::string_view id);
  /// The single child of the main tree: the top node of the behaviour tree.
  const tinyxml2::XMLElement* mainBody() const;
  tinyxml2::XMLElement* mainBody();

  /// A document with one tree "MainTree" holding a deep copy of `body` (from any document).
  static TreeDocument fromElement(const tinyxml2::XMLElement& body, std::string file = {});

 private:
  friend std::optional<TreeDocument> readTreeText(std::string_view, const std::string&, const BehaviourLibrary&,
                                                  bt::Diagnostics&, const std::function<void(TreeDocument&)>&,
                                                  const std::string&);
  std::string file_;
  std::unique_ptr<tinyxml2::XMLDocument> dom_;
  std::string main_;
};

/// Reads, normalises and checks a tree file's text. Every problem of the file is appended to
/// `out` (all of them, not just the first); nullopt when there was any.
std::optional<TreeDocument> readTreeText(std::string_view text, const std::string& file,
                                         const BehaviourLibrary& library, bt::Diagnostics& out);
/// The same, calling `beforeChecking` on the document once it is normalised to compact syntax
/// and before it is checked; it may change the trees (readGrootText turns the SubTree ports of
/// Groot's view of behaviours back into arguments there). A non-empty `mainTree` is the tree
/// that runs, over main_tree_to_execute and the rule for files without it (a file without a
/// tree of that ID is refused).
std::optional<TreeDocument> readTreeText(std::string_view text, const std::string& file,
                                         const BehaviourLibrary& library, bt::Diagnostics& out,
                                         const std::function<void(TreeDocument&)>& beforeChecking,
                                         const std::string& mainTree = {});
/// The same for a file on disk (a missing or unreadable file is one diagnostic), its main tree
/// chosen by readingOptions().main_tree when that is set (--main-tree; text in memory, such as
/// the program's own trees, is never affected).
std::optional<TreeDocument> readTreeFile(const std::string& path, const BehaviourLibrary& library,
                                         bt::Diagnostics& out);

}  // namespace swarmbt::xml
