#include "xml/tree_outline.h"

#include <cstdlib>
#include <cstring>
#include <unordered_map>

#include "nodes/manifest.h"
#include "xml/builder.h"
#include "xml/groot2_log_xml.h"
#include "xml/groot_export.h"
#include "xml/inlined_size.h"

namespace swarmbt::xml {
namespace {

using tinyxml2::XMLElement;

constexpr std::size_t kMaxUids = 65535;

bool isExplicitTag(std::string_view tag) {
  return tag == "Action" || tag == "Condition" || tag == "Control" || tag == "Decorator";
}

/// Attributes of an exported element that are no port of the node.
bool isPort(std::string_view attribute) {
  return attribute != "ID" && attribute != "name" && attribute != "__shared_blackboard" &&
         attribute != "__autoremap" && attribute != "_autoremap";
}

std::optional<bt::OutlineKind> kindOf(std::string_view tag) {
  if (tag == "Action") return bt::OutlineKind::Action;
  if (tag == "Condition") return bt::OutlineKind::Condition;
  if (tag == "Control") return bt::OutlineKind::Control;
  if (tag == "Decorator") return bt::OutlineKind::Decorator;
  if (tag == "SubTree") return bt::OutlineKind::SubTree;
  return std::nullopt;
}

bt::OutlineKind kindOf(nodes::NodeKind kind) {
  switch (kind) {
    case nodes::NodeKind::Action: return bt::OutlineKind::Action;
    case nodes::NodeKind::Condition: return bt::OutlineKind::Condition;
    case nodes::NodeKind::Control: return bt::OutlineKind::Control;
    case nodes::NodeKind::Decorator: return bt::OutlineKind::Decorator;
  }
  return bt::OutlineKind::Action;
}

/// Walks the exported file as BehaviorTree.CPP builds it, counting the executable nodes that
/// xml::buildTree makes for each element on the way (the same pre-order).
class Walker {
 public:
  Walker(const tinyxml2::XMLDocument& exported, const BehaviourLibrary& library, OutlineNames names)
      : library_(library), names_(names), sizes_(library) {
    const XMLElement* root = exported.RootElement();
    for (const XMLElement* t = root->FirstChildElement("BehaviorTree"); t; t = t->NextSiblingElement("BehaviorTree"))
      if (const char* id = t->Attribute("ID")) trees_.emplace(id, t);  // the first of an ID, as BehaviorTree.CPP
  }

  std::optional<bt::TreeOutline> run(const std::string& main, const std::string& file, bt::Diagnostics& out) {
    outline_.main_tree = main;
    const auto it = trees_.find(main);
    if (it == trees_.end() || !it->second->FirstChildElement()) {
      out.push_back({file, 0, "", "the main tree has no node"});
      return std::nullopt;
    }
    visit(*it->second->FirstChildElement());
    if (tooMany_) {
      out.push_back({file, 0, "",
                     "the tree has more than 65,535 nodes in this view: a status log numbers them with 16 bits, as "
                     "BehaviorTree.CPP does"});
      return std::nullopt;
    }
    outline_.executable_nodes = executable_;
    return std::move(outline_);
  }

 private:
  /// Adds an element and its subtree; returns its UID (0 once the outline is full).
  std::uint16_t visit(const XMLElement& e) {
    if (outline_.nodes.size() >= kMaxUids) {
      tooMany_ = true;
      return 0;
    }
    const std::string tag = e.Name();
    const char* label = e.Attribute("name");
    bt::OutlineNode node;
    node.uid = static_cast<std::uint16_t>(outline_.nodes.size() + 1);
    node.source = executable_;  // the top node of this element's expansion
    node.id = isExplicitTag(tag) && e.Attribute("ID") ? e.Attribute("ID") : tag;
    const nodes::NodeSpec* spec = nullptr;
    const XMLElement* subtree = nullptr;
    if (tag == "SubTree" || tag == "SubTreePlus") {
      node.kind = bt::OutlineKind::SubTree;
      node.subtree = e.Attribute("ID") ? e.Attribute("ID") : "";
      node.name = names_ != OutlineNames::Groot1 && label ? label : node.subtree;
      const auto it = trees_.find(node.subtree);
      if (it != trees_.end()) subtree = it->second->FirstChildElement();
    } else if ((spec = nodes::findNode(node.id))) {
      node.kind = kindOf(spec->kind);
      // BehaviorTree.CPP's own leaves (AlwaysSuccess, AlwaysFailure) are actions there.
      if (names_ != OutlineNames::Swarmbt && spec->builtin && spec->leaf()) node.kind = bt::OutlineKind::Action;
      if (names_ == OutlineNames::Swarmbt) node.id = spec->name;
      ++executable_;
    } else if (const Behaviour* b = library_.find(node.id)) {
      node.kind = kindOf(b->kind);
      executable_ += sizes_.ofBehaviour(*b).nodes;
    }
    if (node.kind != bt::OutlineKind::SubTree) node.name = label ? label : node.id;
    if (node.kind != bt::OutlineKind::SubTree || names_ != OutlineNames::Groot1) {
      for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
        if (!isPort(a->Name())) continue;
        bt::OutlinePort port{a->Name(), a->Value(), false};
        if (spec && std::strncmp(a->Name(), "arg", 3) == 0) {
          const std::size_t k = std::strtoul(a->Name() + 3, nullptr, 10);
          port.output = k < spec->args.size() && nodes::info(spec->args[k].type).write;
        }
        node.ports.push_back(std::move(port));
      }
    }
    const std::size_t index = outline_.nodes.size();
    outline_.nodes.push_back(std::move(node));
    std::vector<std::uint16_t> children;
    if (subtree) {
      children.push_back(visit(*subtree));
    } else if (outline_.nodes[index].kind != bt::OutlineKind::SubTree) {
      for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) children.push_back(visit(*c));
    }
    outline_.nodes[index].children = std::move(children);
    return outline_.nodes[index].uid;
  }

  const BehaviourLibrary& library_;
  OutlineNames names_;
  InlinedSizes sizes_;
  std::unordered_map<std::string, const XMLElement*> trees_;
  bt::TreeOutline outline_;
  std::size_t executable_ = 0;
  bool tooMany_ = false;
};

/// The models of every registration ID the outline uses, in order of first use: a custom node's
/// as the file's <TreeNodesModel> declares it, a built-in's (and SubTree's) without ports.
std::vector<bt::OutlineModel> modelsOf(const bt::TreeOutline& outline, const XMLElement* declared) {
  std::unordered_map<std::string, const XMLElement*> byId;
  for (const XMLElement* m = declared ? declared->FirstChildElement() : nullptr; m; m = m->NextSiblingElement())
    if (m->Attribute("ID") && std::strcmp(m->Name(), "SubTree") != 0) byId.emplace(m->Attribute("ID"), m);
  std::vector<bt::OutlineModel> models;
  std::unordered_map<std::string, bool> seen;
  for (const bt::OutlineNode& n : outline.nodes) {
    if (!seen.emplace(n.id, true).second) continue;
    bt::OutlineModel model{n.id, n.kind, {}};
    if (const auto it = byId.find(n.id); it != byId.end()) {
      if (const auto kind = kindOf(it->second->Name())) model.kind = *kind;
      for (const XMLElement* p = it->second->FirstChildElement(); p; p = p->NextSiblingElement()) {
        const bool output = std::strcmp(p->Name(), "output_port") == 0;
        if (!output && std::strcmp(p->Name(), "input_port") != 0) continue;
        model.ports.push_back({p->Attribute("name") ? p->Attribute("name") : "", p->Attribute("type") ? p->Attribute("type") : "",
                               p->GetText() ? p->GetText() : "", output});
      }
    }
    models.push_back(std::move(model));
  }
  return models;
}

}  // namespace

std::optional<bt::TreeOutline> outlineTree(const TreeDocument& document, const BehaviourLibrary& library,
                                           BehaviourView view, OutlineNames names, bt::Diagnostics& out) {
  const GrootVersion version = names == OutlineNames::Groot1 ? GrootVersion::Groot1 : GrootVersion::Groot2;
  const auto text = writeGroot(document, library, {version, view}, out);
  if (!text) return std::nullopt;
  tinyxml2::XMLDocument exported;
  if (exported.Parse(text->c_str()) != tinyxml2::XML_SUCCESS || !exported.RootElement()) {
    out.push_back({document.file(), 0, "", "internal error: the Groot file of the tree does not parse"});
    return std::nullopt;
  }
  const char* main = exported.RootElement()->Attribute("main_tree_to_execute");
  auto outline = Walker(exported, library, names).run(main ? main : "", document.file(), out);
  if (!outline) return std::nullopt;
  // The walk and xml::buildTree must agree on the executable tree, node for node.
  bt::Diagnostics ignored;
  const auto tree = buildTree(document, library, 1, ignored);
  if (!tree || tree->size() != outline->executable_nodes) {
    out.push_back({document.file(), 0, "", "internal error: the outline does not match the executable tree"});
    return std::nullopt;
  }
  const XMLElement* declared = exported.RootElement()->FirstChildElement("TreeNodesModel");
  outline->models = modelsOf(*outline, declared);
  if (names == OutlineNames::Groot2) outline->xml = groot2LogXml(*outline, declared);
  return outline;
}

}  // namespace swarmbt::xml
