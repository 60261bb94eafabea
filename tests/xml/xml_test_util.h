#pragma once
// Shared helpers of the XML tests: read a tree text with the shipped behaviour library, format
// it, expand it, build it, and collect diagnostics as the formatted lines the user sees.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bt/diagnostic.h"
#include "bt/tree.h"
#include "bt/vec2.h"
#include "nodes/robot_blackboard.h"
#include "xml/behaviour_library.h"
#include "xml/builder.h"
#include "xml/expand.h"
#include "xml/tree_document.h"
#include "xml/writer.h"

namespace swarmbt::test_support {

/// The shipped behaviour library, loaded once.
inline const xml::BehaviourLibrary& shippedLibrary() {
  static const xml::BehaviourLibrary library = xml::BehaviourLibrary::shipped();
  return library;
}

/// Every diagnostic of reading `text` as the file `file`, formatted `FILE:LINE: PATH: message`.
inline std::vector<std::string> readProblems(const std::string& text, const std::string& file = "t.xml",
                                             const xml::BehaviourLibrary& library = shippedLibrary()) {
  bt::Diagnostics out;
  const auto doc = xml::readTreeText(text, file, library, out);
  std::vector<std::string> lines;
  for (const auto& d : out) lines.push_back(d.format());
  if (doc && !out.empty()) lines.push_back("(a document was returned despite the diagnostics)");
  if (!doc && out.empty()) lines.push_back("(no document and no diagnostic)");
  return lines;
}

/// Reads text that must be good; a failure is reported with its diagnostics.
inline std::optional<xml::TreeDocument> readGood(const std::string& text,
                                                 const xml::BehaviourLibrary& library = shippedLibrary(),
                                                 const std::string& file = "t.xml") {
  bt::Diagnostics out;
  auto doc = xml::readTreeText(text, file, library, out);
  EXPECT_TRUE(doc.has_value()) << bt::formatAll(out) << "in:\n" << text;
  EXPECT_TRUE(out.empty()) << bt::formatAll(out);
  return doc;
}

/// The canonical text of a good tree text ("" after a failed expectation).
inline std::string canonical(const std::string& text, const xml::BehaviourLibrary& library = shippedLibrary()) {
  const auto doc = readGood(text, library);
  return doc ? xml::writeCanonical(*doc, library) : std::string();
}

/// The canonical text of the expanded main tree of a good tree text.
inline std::string expanded(const std::string& text, const xml::BehaviourLibrary& library = shippedLibrary()) {
  const auto doc = readGood(text, library);
  return doc ? xml::writeCanonical(xml::expandDocument(*doc, library), library) : std::string();
}

/// Builds the main tree of a good tree text for one robot.
inline std::unique_ptr<bt::Tree> buildGood(const std::string& text, std::uint64_t seed = 1,
                                           const xml::BehaviourLibrary& library = shippedLibrary()) {
  const auto doc = readGood(text, library);
  if (!doc) return nullptr;
  bt::Diagnostics out;
  auto tree = xml::buildTree(*doc, library, seed, out);
  EXPECT_TRUE(tree != nullptr) << bt::formatAll(out);
  EXPECT_TRUE(out.empty()) << bt::formatAll(out);
  return tree;
}

/// Indents every line of `text` by `spaces`.
inline std::string indent(const std::string& text, int spaces) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) out += std::string(static_cast<std::size_t>(spaces), ' ') + line + "\n";
  return out;
}

/// The canonical one-tree document `swarmbt fmt`/`expand` write around a body given at
/// indentation 0 (one element per line, two spaces a level).
inline std::string mainTreeDocument(const std::string& body, const std::string& rootAttributes = "") {
  return "<root" + rootAttributes + " main_tree_to_execute=\"MainTree\">\n  <BehaviorTree ID=\"MainTree\">\n" +
         indent(body, 4) + "  </BehaviorTree>\n</root>\n";
}

/// A bare <BehaviorTree> holding one element, as a user writes a quick test tree.
inline std::string bareTree(const std::string& element) { return "<BehaviorTree>\n" + element + "\n</BehaviorTree>\n"; }

/// Compares two vectors to 1e-6 in each Cartesian component.
inline void expectVec(bt::Vec2 actual, bt::Vec2 expected, const char* what = "") {
  EXPECT_NEAR(actual.x, expected.x, 1e-6) << what;
  EXPECT_NEAR(actual.y, expected.y, 1e-6) << what;
}

}  // namespace swarmbt::test_support
