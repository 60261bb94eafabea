#pragma once
// Helpers shared by the Groot tests: the conversions as text-to-text functions, and a checker
// for the <TreeNodesModel> of a written file.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cstring>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "nodes/manifest.h"
#include "xml/behaviour_library.h"
#include "xml/expand.h"
#include "xml/groot_export.h"
#include "xml/groot_import.h"
#include "xml/tree_document.h"
#include "xml/writer.h"

namespace swarmbt::testing {

inline const xml::BehaviourLibrary& shippedLibrary() {
  static const xml::BehaviourLibrary library = xml::BehaviourLibrary::shipped();
  return library;
}

/// All six (version, view) combinations.
inline std::vector<xml::GrootOptions> allGrootModes() {
  std::vector<xml::GrootOptions> modes;
  for (auto v : {xml::GrootVersion::Groot1, xml::GrootVersion::Groot2})
    for (auto b : {xml::BehaviourView::Leaf, xml::BehaviourView::Subtree, xml::BehaviourView::Inline})
      modes.push_back({v, b});
  return modes;
}

inline std::string modeName(const xml::GrootOptions& o) {
  return "--groot " + std::to_string(static_cast<int>(o.version)) + " --behaviours " +
         std::string(xml::toString(o.behaviours));
}

inline std::optional<xml::TreeDocument> readOrFail(const std::string& text, const std::string& file) {
  bt::Diagnostics d;
  auto doc = xml::readTreeText(text, file, shippedLibrary(), d);
  EXPECT_TRUE(doc.has_value()) << file << ":\n" << bt::formatAll(d) << text;
  return doc;
}

/// What `swarmbt fmt` writes.
inline std::string fmtText(const std::string& text, const std::string& file = "tree.xml") {
  auto doc = readOrFail(text, file);
  return doc ? xml::writeCanonical(*doc, shippedLibrary()) : std::string();
}

/// What `swarmbt expand` writes.
inline std::string expandText(const std::string& text, const std::string& file = "tree.xml") {
  auto doc = readOrFail(text, file);
  return doc ? xml::writeCanonical(xml::expandDocument(*doc, shippedLibrary()), shippedLibrary()) : std::string();
}

/// What `swarmbt groot` writes.
inline std::string grootText(const std::string& text, const xml::GrootOptions& options,
                             const std::string& file = "tree.xml") {
  auto doc = readOrFail(text, file);
  if (!doc) return {};
  bt::Diagnostics d;
  auto out = xml::writeGroot(*doc, shippedLibrary(), options, d);
  EXPECT_TRUE(out.has_value()) << modeName(options) << ":\n" << bt::formatAll(d);
  return out ? *out : std::string();
}

/// What `swarmbt compact` writes.
inline std::string compactText(const std::string& text, const std::string& file = "groot.xml") {
  bt::Diagnostics d;
  auto doc = xml::readGrootText(text, file, shippedLibrary(), d);
  EXPECT_TRUE(doc.has_value()) << bt::formatAll(d) << text;
  return doc ? xml::writeCanonical(*doc, shippedLibrary()) : std::string();
}

/// The ports a node must have in a model: (tag, type) per argument.
inline std::vector<std::pair<std::string, std::string>> expectedPorts(std::string_view id) {
  std::vector<std::pair<std::string, std::string>> ports;
  std::vector<nodes::ArgType> types;
  if (const nodes::NodeSpec* spec = nodes::findNode(id)) {
    for (const auto& a : spec->args) types.push_back(a.type);
  } else if (const xml::Behaviour* b = shippedLibrary().find(id)) {
    types = b->params;
  }
  for (nodes::ArgType t : types)
    ports.emplace_back(nodes::info(t).write ? "output_port" : "input_port", std::string(nodes::info(t).groot_type));
  return ports;
}

/// The model kind a custom node is declared as.
inline std::string expectedKind(std::string_view id) {
  if (const nodes::NodeSpec* spec = nodes::findNode(id)) return std::string(nodes::toString(spec->kind));
  if (const xml::Behaviour* b = shippedLibrary().find(id)) return std::string(nodes::toString(b->kind));
  return "?";
}

/// Checks one <TreeNodesModel> entry against the manifest / library.
inline void checkModelEntry(const tinyxml2::XMLElement& entry, const std::string& context) {
  const char* id = entry.Attribute("ID");
  ASSERT_NE(id, nullptr) << context;
  if (std::strcmp(entry.Name(), "SubTree") == 0) return;  // checked against its uses by checkGrootFile
  EXPECT_EQ(entry.Name(), expectedKind(id)) << context << ": " << id;
  const auto expected = expectedPorts(id);
  std::size_t i = 0;
  for (const tinyxml2::XMLElement* p = entry.FirstChildElement(); p; p = p->NextSiblingElement()) {
    if (std::strcmp(p->Name(), "MetadataFields") == 0) continue;
    ASSERT_LT(i, expected.size()) << context << ": " << id << " has too many ports";
    EXPECT_EQ(p->Name(), expected[i].first) << context << ": " << id << " port " << i;
    EXPECT_STREQ(p->Attribute("name"), ("arg" + std::to_string(i)).c_str()) << context << ": " << id;
    EXPECT_STREQ(p->Attribute("type"), expected[i].second.c_str()) << context << ": " << id;
    const char* text = p->GetText();
    EXPECT_TRUE(text && *text && !std::strchr(text, '\n')) << context << ": " << id << " port " << i
                                                           << " needs a one-line description";
    // Groot does not list ports in argument order: the description says which argument it is.
    EXPECT_EQ(std::string(text ? text : "").rfind("arg" + std::to_string(i) + ": ", 0), 0u)
        << context << ": " << id << " port " << i << ": " << (text ? text : "");
    ++i;
  }
  EXPECT_EQ(i, expected.size()) << context << ": " << id;
}

/// Parses a file written by writeGroot and checks: one <TreeNodesModel>, declaring each custom
/// node used in the trees exactly once and nothing else, with the manifest's ports; Groot 1
/// files use explicit syntax for every custom node and Groot 2 files compact syntax.
inline void checkGrootFile(const std::string& text, xml::GrootVersion version, const std::string& context) {
  tinyxml2::XMLDocument dom;
  ASSERT_EQ(dom.Parse(text.c_str(), text.size()), tinyxml2::XML_SUCCESS) << context << ": " << dom.ErrorStr();
  const tinyxml2::XMLElement* root = dom.RootElement();
  ASSERT_STREQ(root->Name(), "root") << context;
  EXPECT_TRUE(root->Attribute("main_tree_to_execute")) << context;
  if (version == xml::GrootVersion::Groot2)
    EXPECT_STREQ(root->Attribute("BTCPP_format"), "4") << context;
  else
    EXPECT_EQ(root->Attribute("BTCPP_format"), nullptr) << context;

  std::set<std::string> used, usedSubtrees, declaredSubtrees;
  std::map<std::string, std::set<std::string>> subtreePorts;  // the argN attributes of each use
  std::function<void(const tinyxml2::XMLElement&)> walk = [&](const tinyxml2::XMLElement& e) {
    const std::string name = e.Name();
    const bool explicitTag = name == "Action" || name == "Condition" || name == "Decorator" || name == "Control";
    if (name == "SubTree" || name == "SubTreePlus") {
      const char* id = e.Attribute("ID");
      ASSERT_TRUE(id) << context;
      std::set<std::string> ports;
      for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next())
        if (std::strncmp(a->Name(), "arg", 3) == 0) ports.insert(a->Name());
      if (usedSubtrees.insert(id).second)
        subtreePorts[id] = ports;
      else
        EXPECT_EQ(subtreePorts[id], ports) << context << ": uses of " << id << " with other ports";
      // Groot 1: SubTreePlus for a tree with ports (BehaviorTree.CPP 3.8 remapping), SubTree otherwise.
      const char* shared = version == xml::GrootVersion::Groot2 ? "_autoremap"
                           : name == "SubTreePlus"              ? "__autoremap"
                                                                : "__shared_blackboard";
      EXPECT_STREQ(e.Attribute(shared), "true") << context << ": <" << name << " ID=\"" << id << "\">";
      if (name == "SubTreePlus") {
        EXPECT_EQ(version, xml::GrootVersion::Groot1) << context;
      } else if (version == xml::GrootVersion::Groot1) {
        EXPECT_TRUE(ports.empty()) << context << ": ports on <SubTree ID=\"" << id << "\"> in a Groot 1 file";
      }
    } else if (version == xml::GrootVersion::Groot1) {
      if (explicitTag) {
        ASSERT_TRUE(e.Attribute("ID")) << context;
        EXPECT_EQ(name, expectedKind(e.Attribute("ID"))) << context;
        used.insert(e.Attribute("ID"));
      } else {
        const nodes::NodeSpec* spec = nodes::findNode(name);
        EXPECT_TRUE(spec && spec->builtin) << context << ": <" << name << "> must be in explicit syntax";
      }
    } else {
      EXPECT_FALSE(explicitTag) << context << ": <" << name << "> in a Groot 2 file";
      const nodes::NodeSpec* spec = nodes::findNode(name);
      if (spec) {
        EXPECT_EQ(name, spec->groot_name) << context;
        if (!spec->builtin) used.insert(name);
      } else {
        EXPECT_TRUE(shippedLibrary().find(name)) << context << ": unknown <" << name << ">";
        used.insert(name);
      }
    }
    if (const char* id = e.Attribute("ID"); id && name != "SubTree") {
      EXPECT_NE(std::string(id), "Repeat") << context << ": Repeat must be written Repeati";
    }
    if (name == "Repeat") ADD_FAILURE() << context << ": Repeat must be written Repeati";
    for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) walk(*c);
  };
  int models = 0;
  std::map<std::string, int> declared;
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::strcmp(e->Name(), "BehaviorTree") == 0) {
      if (const tinyxml2::XMLElement* body = e->FirstChildElement()) walk(*body);
    } else if (std::strcmp(e->Name(), "TreeNodesModel") == 0) {
      ++models;
      for (const tinyxml2::XMLElement* m = e->FirstChildElement(); m; m = m->NextSiblingElement()) {
        checkModelEntry(*m, context);
        if (std::strcmp(m->Name(), "SubTree") == 0) {
          const std::string id = m->Attribute("ID") ? m->Attribute("ID") : "";
          EXPECT_TRUE(declaredSubtrees.insert(id).second) << context << ": SubTree " << id << " declared twice";
          // Its ports are the ones its uses set, input ports that say which argument they are.
          std::set<std::string> ports;
          for (const tinyxml2::XMLElement* p = m->FirstChildElement(); p; p = p->NextSiblingElement()) {
            if (std::strcmp(p->Name(), "MetadataFields") == 0) continue;
            EXPECT_STREQ(p->Name(), "input_port") << context << ": SubTree " << id;
            const std::string port = p->Attribute("name") ? p->Attribute("name") : "";
            ports.insert(port);
            const char* text = p->GetText();
            EXPECT_EQ(std::string(text ? text : "").rfind(port + ": ", 0), 0u) << context << ": SubTree " << id;
          }
          EXPECT_EQ(ports, subtreePorts[id]) << context << ": SubTree " << id;
        } else if (m->Attribute("ID")) {
          ++declared[m->Attribute("ID")];
        }
      }
    } else {
      ADD_FAILURE() << context << ": unexpected <" << e->Name() << "> in <root>";
    }
  }
  EXPECT_EQ(models, 1) << context;
  for (const auto& [id, count] : declared) {
    EXPECT_EQ(count, 1) << context << ": " << id << " declared " << count << " times";
    EXPECT_TRUE(used.count(id)) << context << ": " << id << " declared but not used";
  }
  for (const std::string& id : used) EXPECT_TRUE(declared.count(id)) << context << ": " << id << " used but not declared";
  // Every referenced tree is declared, so that Groot 1 shows no __shared_blackboard port on it.
  EXPECT_EQ(declaredSubtrees, usedSubtrees) << context;
}

}  // namespace swarmbt::testing
