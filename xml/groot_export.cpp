#include "xml/groot_export.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <set>
#include <string_view>
#include <vector>

#include "nodes/manifest.h"
#include "xml/element_path.h"
#include "xml/expand.h"
#include "xml/groot_ports.h"
#include "bt/xml_escape.h"

namespace swarmbt::xml {
namespace {

using tinyxml2::XMLElement;

std::string pad(int indent) { return std::string(2 * static_cast<std::size_t>(indent), ' '); }

std::string argName(std::size_t i) { return "arg" + std::to_string(i); }

/// The one-line text of a port, naming the argument first, since Groot does not list the ports
/// in argument order (Groot 1 shows inputs before outputs): "arg0: d, vector entry written (V!)".
std::string portDescription(std::size_t index, std::string_view symbol, std::string_view description,
                            nodes::ArgType type) {
  const nodes::ArgTypeInfo& info = nodes::info(type);
  std::string text = argName(index) + ": ";
  if (!symbol.empty()) text += std::string(symbol) + ", ";
  text += description.empty() ? std::string(info.meaning) : std::string(description);
  text += " (" + std::string(info.code) + ")";
  return text;
}

struct PortModel {
  std::string symbol, description;
  nodes::ArgType type;
};

/// One entry of a <TreeNodesModel>, as BehaviorTree.CPP 4 writes it (ports, then the node's
/// description as <MetadataFields>, which Groot 1 ignores).
void writeNodeModel(std::string_view kind, std::string_view id, const std::vector<PortModel>& ports,
                    std::string_view description, int indent, std::string& out) {
  out += pad(indent) + "<" + std::string(kind) + bt::xmlAttribute("ID", id) + ">\n";
  for (std::size_t i = 0; i < ports.size(); ++i) {
    const PortModel& p = ports[i];
    const nodes::ArgTypeInfo& info = nodes::info(p.type);
    const char* tag = info.write ? "output_port" : "input_port";
    out += pad(indent + 1) + "<" + tag + bt::xmlAttribute("name", argName(i)) + bt::xmlAttribute("type", info.groot_type) + ">" +
           bt::escapeXml(portDescription(i, p.symbol, p.description, p.type)) + "</" + tag + ">\n";
  }
  if (!description.empty()) {
    out += pad(indent + 1) + "<MetadataFields>\n";
    out += pad(indent + 2) + "<Metadata" + bt::xmlAttribute("description", description) + "/>\n";
    out += pad(indent + 1) + "</MetadataFields>\n";
  }
  out += pad(indent) + "</" + std::string(kind) + ">\n";
}

/// What the model says of Repeati, the thesis' Repeat(n) (SPEC §2): Groot offers
/// BehaviorTree.CPP's own Repeat beside it, which is another node.
constexpr std::string_view kRepeatiNote =
    "The thesis' Repeat(n) decorator (BehaviorTree.CPP's built-in Repeat, with num_cycles, is another node): ";

void writeSpecModel(const nodes::NodeSpec& spec, int indent, std::string& out) {
  std::vector<PortModel> ports;
  for (const nodes::ArgSpec& a : spec.args) ports.push_back({std::string(a.symbol), std::string(a.description), a.type});
  const std::string description =
      spec.groot_name == std::string_view("Repeati") ? std::string(kRepeatiNote) + std::string(spec.description)
                                                     : std::string(spec.description);
  writeNodeModel(nodes::toString(spec.kind), spec.groot_name, ports, description, indent, out);
}

/// A behaviour as a node of its kind, or (`treeId`) as the tree of the subtree view whose ports
/// are its parameters.
void writeBehaviourModel(const Behaviour& b, int indent, std::string& out, const std::string* treeId = nullptr) {
  std::vector<PortModel> ports;
  for (std::size_t i = 0; i < b.params.size(); ++i)
    ports.push_back({"", i < b.param_descriptions.size() ? b.param_descriptions[i] : std::string(), b.params[i]});
  writeNodeModel(treeId ? "SubTree" : nodes::toString(b.kind), treeId ? *treeId : b.name, ports, b.description,
                 indent, out);
}

/// Index of a spec in the manifest.
std::size_t specIndex(const nodes::NodeSpec& spec) { return static_cast<std::size_t>(&spec - nodes::manifest().data()); }

class GrootWriter {
 public:
  GrootWriter(const TreeDocument& document, const BehaviourLibrary& library, GrootOptions options,
              BehaviourView recorded)
      : document_(document), library_(library), options_(options), recorded_(recorded),
        usedSpecs_(nodes::manifest().size(), false) {}

  std::optional<std::string> write(bt::Diagnostics& out) {
    const XMLElement* root = document_.rootElement();
    for (const std::string& id : document_.treeIds()) taken_.insert(id);
    if (options_.behaviours == BehaviourView::Subtree && !checkReservedIds(out)) return std::nullopt;

    std::string text;
    bool headerWritten = false;
    for (const tinyxml2::XMLNode* n = document_.dom().FirstChild(); n; n = n->NextSibling()) {
      if (const tinyxml2::XMLDeclaration* d = n->ToDeclaration()) {
        text += std::string("<?") + d->Value() + "?>\n";
        continue;
      }
      if (!headerWritten) {
        text += "<!--" + grootHeaderText(header(*root)) + "-->\n";
        headerWritten = true;
      }
      if (const tinyxml2::XMLComment* c = n->ToComment()) {
        text += "<!--" + escapeComment(c->Value()) + "-->\n";
      } else if (const XMLElement* e = n->ToElement()) {
        writeRoot(*e, text);
      }
    }
    return text;
  }

 private:
  GrootHeader header(const XMLElement& root) const {
    GrootHeader h;
    h.version = options_.version;
    h.behaviours = recorded_;
    if (const char* f = root.Attribute("BTCPP_format")) h.source_format = f;
    return h;
  }

  /// In subtree view, `swarmbt compact` folds every tree (but the main one) that shows a
  /// behaviour under its generated ID: such a tree of the input would not come back.
  bool checkReservedIds(bt::Diagnostics& out) const {
    bool good = true;
    const XMLElement* root = document_.rootElement();
    for (const XMLElement* t = root->FirstChildElement("BehaviorTree"); t; t = t->NextSiblingElement("BehaviorTree")) {
      const char* id = t->Attribute("ID");
      if (!id || document_.mainTreeId() == id) continue;
      for (const BehaviourCall& call : parseBehaviourTreeId(id, library_)) {
        if (!showsBehaviour(*t, call, library_)) continue;
        std::string element = "<" + call.behaviour->name;
        for (std::size_t i = 0; i < call.args.size(); ++i) element += bt::xmlAttribute(argName(i), call.args[i]);
        out.push_back({document_.file(), t->GetLineNum(), elementPath(*t),
                       std::string("tree ") + id + " has the ID and the body that --behaviours subtree gives behaviour " +
                           call.behaviour->name + ", so swarmbt compact would turn it back into " + element +
                           "/>: rename the tree, or use --behaviours leaf"});
        good = false;
        break;
      }
    }
    return good;
  }

  void writeRoot(const XMLElement& root, std::string& out) {
    out += "<root";
    if (options_.version == GrootVersion::Groot2) out += bt::xmlAttribute("BTCPP_format", "4");
    out += bt::xmlAttribute("main_tree_to_execute", document_.mainTreeId());
    for (const tinyxml2::XMLAttribute* a = root.FirstAttribute(); a; a = a->Next())
      if (std::strcmp(a->Name(), "BTCPP_format") != 0 && std::strcmp(a->Name(), "main_tree_to_execute") != 0)
        out += bt::xmlAttribute(a->Name(), a->Value());
    out += ">\n";
    for (const tinyxml2::XMLNode* n = root.FirstChild(); n; n = n->NextSibling()) {
      if (const tinyxml2::XMLComment* c = n->ToComment()) {
        out += pad(1) + "<!--" + escapeComment(c->Value()) + "-->\n";
      } else if (const XMLElement* t = n->ToElement(); t && std::strcmp(t->Name(), "BehaviorTree") == 0) {
        out += pad(1) + "<BehaviorTree" + bt::xmlAttribute("ID", t->Attribute("ID") ? t->Attribute("ID") : "") + ">\n";
        for (const tinyxml2::XMLNode* c = t->FirstChild(); c; c = c->NextSibling()) {
          if (const tinyxml2::XMLComment* comment = c->ToComment())
            out += pad(2) + "<!--" + escapeComment(comment->Value()) + "-->\n";
          else if (const XMLElement* body = c->ToElement())
            element(*body, nullptr, 2, out);
        }
        out += pad(1) + "</BehaviorTree>\n";
      }
    }
    // The behaviours' trees (subtree view); writing one may add the behaviours it uses.
    for (std::size_t i = 0; i < generated_.size(); ++i) {
      const std::string id = generated_[i].id;
      const BehaviourCall call = generated_[i].call;  // ported: the arguments are {arg0}, ...
      out += pad(1) + "<BehaviorTree" + bt::xmlAttribute("ID", id) + ">\n";
      element(*call.behaviour->body, &call.args, 2, out);
      out += pad(1) + "</BehaviorTree>\n";
    }
    out += pad(1) + "<TreeNodesModel>\n";
    for (std::size_t i = 0; i < usedSpecs_.size(); ++i)
      if (usedSpecs_[i]) writeSpecModel(nodes::manifest()[i], 2, out);
    for (const Behaviour& b : library_.all())
      if (usedBehaviours_.count(&b)) writeBehaviourModel(b, 2, out);
    // Every tree a <SubTree> references: a behaviour's ported tree with its parameters as ports,
    // any other without ports. Groot 1 makes the model of an undeclared SubTree from the
    // attributes it finds on it, and so would show __shared_blackboard as a port to edit
    // (XML_utilities.cpp, ReadTreeNodesModel); it shows the ports of a declared one only.
    for (const auto& [id, ported] : subtreeIds_) {
      if (ported)
        writeBehaviourModel(*ported, 2, out, &id);
      else
        out += pad(2) + "<SubTree" + bt::xmlAttribute("ID", id) + "/>\n";
    }
    out += pad(1) + "</TreeNodesModel>\n";
    out += "</root>\n";
  }

  /// The ID of the tree that shows a behaviour call, generated on first use: the behaviour's
  /// ported tree (one for all its calls), or the call's own (behaviourTreeId).
  std::string generatedId(const BehaviourCall& call, bool ported) {
    const std::string base = ported ? call.behaviour->name : behaviourTreeId(call);
    const std::string key = (ported ? "ported " : "call ") + base;
    if (auto it = generatedByKey_.find(key); it != generatedByKey_.end()) return generated_[it->second].id;
    std::string id = base;
    for (int n = 2; taken_.count(id); ++n) id = base + "__" + std::to_string(n);
    taken_.insert(id);
    generatedByKey_[key] = generated_.size();
    generated_.push_back({id, ported ? BehaviourCall{call.behaviour, portReferences(*call.behaviour)} : call});
    return id;
  }

  /// A use of a tree: <SubTree ID=... __shared_blackboard="true"/> (Groot 1) or _autoremap
  /// (Groot 2); a behaviour's ported tree takes its arguments as ports, in Groot 1 through
  /// BehaviorTree.CPP 3.8's <SubTreePlus ... __autoremap="true"/> (SubTree cannot set a port to
  /// a literal there). `ported` is null for any other tree.
  void subtreeUse(const std::string& id, const char* label, const Behaviour* ported,
                  const std::vector<std::string>& args, int indent, std::string& out) {
    if (std::find_if(subtreeIds_.begin(), subtreeIds_.end(), [&](const auto& s) { return s.first == id; }) ==
        subtreeIds_.end())
      subtreeIds_.emplace_back(id, ported);
    const bool groot1 = options_.version == GrootVersion::Groot1;
    out += pad(indent) + (groot1 && ported ? "<SubTreePlus" : "<SubTree") + bt::xmlAttribute("ID", id);
    if (label) out += bt::xmlAttribute("name", label);
    for (std::size_t i = 0; ported && i < args.size(); ++i) out += bt::xmlAttribute(argName(i), args[i]);
    out += !groot1 ? bt::xmlAttribute("_autoremap", "true")
           : ported ? bt::xmlAttribute("__autoremap", "true")
                    : bt::xmlAttribute("__shared_blackboard", "true");
    out += "/>\n";
  }

  /// Writes one element and its children; `args` substitutes "$argN" inside behaviour bodies.
  void element(const XMLElement& e, const std::vector<std::string>* args, int indent, std::string& out) {
    auto value = [&](const char* text) { return substitutePlaceholder(text, args); };
    const std::string name = e.Name();
    const char* label = e.Attribute("name");
    if (name == "SubTree") {
      subtreeUse(e.Attribute("ID") ? e.Attribute("ID") : "", label, nullptr, {}, indent, out);
      return;
    }

    std::string tag = name;
    std::string id;  // explicit syntax: the ID attribute
    std::vector<nodes::ArgType> types;
    if (const nodes::NodeSpec* spec = nodes::findNode(name)) {
      for (const nodes::ArgSpec& a : spec->args) types.push_back(a.type);
      if (!spec->builtin) usedSpecs_[specIndex(*spec)] = true;
      if (options_.version == GrootVersion::Groot1 && !spec->builtin) {
        tag = nodes::toString(spec->kind);
        id = spec->groot_name;
      } else {
        tag = options_.version == GrootVersion::Groot2 ? std::string(spec->groot_name) : std::string(spec->name);
      }
    } else if (const Behaviour* b = library_.find(name)) {
      types = b->params;
      if (options_.behaviours == BehaviourView::Subtree) {
        BehaviourCall call{b, {}};
        for (std::size_t i = 0; i < b->params.size(); ++i) {
          const char* v = e.Attribute(argName(i).c_str());
          call.args.push_back(canonicalArgText(v ? value(v) : "", &b->params[i]));
        }
        const bool ported = hasPortedTree(*b, library_);
        subtreeUse(generatedId(call, ported), label, ported ? b : nullptr, call.args, indent, out);
        return;
      }
      usedBehaviours_.insert(b);
      if (options_.version == GrootVersion::Groot1) {
        tag = nodes::toString(b->kind);
        id = b->name;
      }
    }

    out += pad(indent) + "<" + tag;
    if (!id.empty()) out += bt::xmlAttribute("ID", id);
    if (label) out += bt::xmlAttribute("name", label);
    std::size_t count = 0;
    for (;; ++count) {
      const char* v = e.Attribute(argName(count).c_str());
      if (!v) break;
      out += bt::xmlAttribute(argName(count), canonicalArgText(value(v), count < types.size() ? &types[count] : nullptr));
    }
    std::set<std::string> written{"name"};
    for (std::size_t i = 0; i < count; ++i) written.insert(argName(i));
    for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next())
      if (!written.count(a->Name())) out += bt::xmlAttribute(a->Name(), value(a->Value()));

    bool hasChildren = false;
    for (const tinyxml2::XMLNode* n = e.FirstChild(); n; n = n->NextSibling())
      if (n->ToElement() || (!args && n->ToComment())) hasChildren = true;
    if (!hasChildren) {
      out += "/>\n";
      return;
    }
    out += ">\n";
    for (const tinyxml2::XMLNode* n = e.FirstChild(); n; n = n->NextSibling()) {
      if (const XMLElement* c = n->ToElement())
        element(*c, args, indent + 1, out);
      else if (const tinyxml2::XMLComment* comment = n->ToComment(); comment && !args)
        out += pad(indent + 1) + "<!--" + escapeComment(comment->Value()) + "-->\n";
    }
    out += pad(indent) + "</" + tag + ">\n";
  }

  struct Generated {
    std::string id;
    BehaviourCall call;
  };

  const TreeDocument& document_;
  const BehaviourLibrary& library_;
  GrootOptions options_;
  BehaviourView recorded_;
  std::vector<bool> usedSpecs_;
  std::set<const Behaviour*> usedBehaviours_;
  std::vector<Generated> generated_;
  std::map<std::string, std::size_t> generatedByKey_;
  std::set<std::string> taken_;
  /// Trees referenced by <SubTree>, in order of first use, with the behaviour of a ported one.
  std::vector<std::pair<std::string, const Behaviour*>> subtreeIds_;
};

}  // namespace

std::optional<std::string> writeGroot(const TreeDocument& document, const BehaviourLibrary& library,
                                      const GrootOptions& options, bt::Diagnostics& out) {
  if (options.behaviours == BehaviourView::Inline) {
    const TreeDocument expanded = expandDocument(document, library);
    return GrootWriter(expanded, library, {options.version, BehaviourView::Leaf}, BehaviourView::Inline).write(out);
  }
  return GrootWriter(document, library, options, options.behaviours).write(out);
}

std::string writeGrootPalette(const BehaviourLibrary& library, GrootVersion version) {
  const bool groot2 = version == GrootVersion::Groot2;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += std::string("<!-- swarmbt node palette for Groot ") + (groot2 ? "2" : "1") +
         ": every custom node of the node library and every behaviour of the behaviour library.\n"
         "     The thesis' Repeat(n) decorator is Repeati (arg0 = n). Groot also lists BehaviorTree.CPP's\n"
         "     built-in Repeat (port num_cycles), a different node in BehaviorTree.CPP: use Repeati.\n"
         "     Generated from the node manifest by the build target groot_templates: do not edit. -->\n";
  out += groot2 ? "<root BTCPP_format=\"4\">\n" : "<root>\n";
  out += pad(1) + "<TreeNodesModel>\n";
  for (const nodes::NodeSpec& spec : nodes::manifest())
    if (!spec.builtin) writeSpecModel(spec, 2, out);
  for (const Behaviour& b : library.all()) writeBehaviourModel(b, 2, out);
  out += pad(1) + "</TreeNodesModel>\n";
  out += "</root>\n";
  return out;
}

}  // namespace swarmbt::xml
