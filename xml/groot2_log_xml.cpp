#include "xml/groot2_log_xml.h"

#include <vector>

namespace swarmbt::xml {
namespace {

using tinyxml2::XMLElement;

class InstanceWriter {
 public:
  explicit InstanceWriter(const bt::TreeOutline& outline) : outline_(outline) {}

  /// Every instance, each as a <BehaviorTree> of `root`.
  void write(XMLElement& root) {
    // The instances are the main tree and each SubTree node, in pre-order (= UID order).
    paths_.assign(outline_.nodes.size() + 1, std::string());
    addInstance(root, outline_.main_tree, "", outline_.nodes.front().uid);
    for (const bt::OutlineNode& n : outline_.nodes)
      if (n.kind == bt::OutlineKind::SubTree && !n.children.empty())
        addInstance(root, n.subtree, paths_[n.uid], n.children.front());
  }

 private:
  void addInstance(XMLElement& root, const std::string& id, const std::string& path, std::uint16_t top) {
    XMLElement* tree = root.InsertNewChildElement("BehaviorTree");
    tree->SetAttribute("ID", id.c_str());
    tree->SetAttribute("_fullpath", path.c_str());
    addNode(*tree, top, path.empty() ? "" : path + "/");
  }

  void addNode(XMLElement& parent, std::uint16_t uid, const std::string& prefix) {
    const bt::OutlineNode& n = outline_.node(uid);
    XMLElement* e = parent.InsertNewChildElement(n.id.c_str());
    if (n.kind == bt::OutlineKind::SubTree) {
      // BehaviorTree.CPP 4: a SubTree's instance name is its label, else its tree's ID, and a
      // path that is the bare ID gets "::uid".
      std::string path = prefix + n.name;
      if (n.name == n.subtree) path += "::" + std::to_string(n.uid);
      paths_[n.uid] = path;
      e->SetAttribute("ID", n.subtree.c_str());
      e->SetAttribute("_fullpath", path.c_str());
    } else {
      e->SetAttribute("name", n.name.c_str());
    }
    e->SetAttribute("_uid", n.uid);
    for (const bt::OutlinePort& p : n.ports) e->SetAttribute(p.name.c_str(), p.value.c_str());
    if (n.kind == bt::OutlineKind::SubTree) return;  // its nodes are in its own instance
    for (std::uint16_t c : n.children) addNode(*e, c, prefix);
  }

  const bt::TreeOutline& outline_;
  std::vector<std::string> paths_;  // per UID: a SubTree node's path
};

}  // namespace

std::string groot2LogXml(const bt::TreeOutline& outline, const XMLElement* declared) {
  tinyxml2::XMLDocument doc;
  XMLElement* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", 4);
  doc.InsertFirstChild(root);
  if (!outline.nodes.empty()) InstanceWriter(outline).write(*root);
  if (declared) root->InsertEndChild(declared->DeepClone(&doc));
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return std::string(printer.CStr(), static_cast<std::size_t>(printer.CStrSize() - 1));
}

}  // namespace swarmbt::xml
