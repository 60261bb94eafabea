#pragma once
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <tinyxml2.h>

#include "xml/behaviour_library.h"

namespace swarmbt::gp {

/// One GP individual's genetic material: the evolved subtree, a compact BehaviorTree-style
/// element tree held as its own tinyxml2 document (the document's root element is the top
/// node of the subtree). Operators act on its DOM elements. Copying a genome deep-copies it.
/// The fixed frame (frame.h) is not part of the genome.
class Genome {
 public:
  /// A genome that is a single <AlwaysFailure/> (a placeholder until it is overwritten).
  Genome();
  /// A deep copy of `top` and its subtree, from any document.
  explicit Genome(const tinyxml2::XMLElement& top);
  Genome(const Genome& other);
  Genome& operator=(const Genome& other);
  Genome(Genome&&) noexcept;
  Genome& operator=(Genome&&) noexcept;
  ~Genome();

  tinyxml2::XMLElement& top() { return *doc_->RootElement(); }
  const tinyxml2::XMLElement& top() const { return *doc_->RootElement(); }
  tinyxml2::XMLDocument& document() { return *doc_; }

  /// Node count as the GP counts it (SPEC §12: a behaviour is one node).
  int size() const;
  /// Edges from the top node to the deepest leaf (a single leaf has depth 0).
  int depth() const;

  /// Canonical compact XML of the subtree (SPEC §3), one element per line, `indent` levels
  /// of two spaces in front of each.
  std::string text(const xml::BehaviourLibrary& library, int indent = 0) const;

  /// Rewrites the genome as its canonical text reads back: attributes in canonical order,
  /// literals in canonical form, comments and text dropped. A genome written to a file and
  /// read again is then the same DOM as the one in memory.
  void canonicalise(const xml::BehaviourLibrary& library);

  /// Parses a genome from XML text holding exactly one element (its subtree); nullopt with
  /// `error` set otherwise. Nothing is checked against the node manifest.
  static std::optional<Genome> parse(std::string_view text, std::string* error);

 private:
  std::unique_ptr<tinyxml2::XMLDocument> doc_;
};

/// One node of a subtree, as the operators see it.
struct NodeRef {
  tinyxml2::XMLElement* element = nullptr;
  int depth = 0;     ///< edges from the subtree's top
  int height = 0;    ///< edges from this node to its deepest leaf (0 for a leaf)
  int children = 0;  ///< element children
};

/// Every element of the subtree under (and including) `top`, in pre-order (depth first,
/// left to right), with depth, height and children counts.
std::vector<NodeRef> listNodes(tinyxml2::XMLElement& top);

/// Replaces `target` (and its subtree) by a deep copy of `source` (from any document, which
/// is left unchanged): DeepClone into target's document, insert after target, delete
/// target. Works for the root element of a document too. Returns the new element.
tinyxml2::XMLElement* replaceWithCopy(tinyxml2::XMLElement& target, const tinyxml2::XMLElement& source);

/// Moves `source` and its subtree into another place, possibly of another document: a deep
/// copy is inserted into `parent` after `after` (at the end when `after` is null), and
/// `source` is deleted from its own document. Returns the new element.
tinyxml2::XMLElement* moveSubtree(tinyxml2::XMLElement& source, tinyxml2::XMLNode& parent,
                                  tinyxml2::XMLNode* after = nullptr);

}  // namespace swarmbt::gp
