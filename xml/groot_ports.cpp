#include "xml/groot_ports.h"

#include <cctype>
#include <cstring>
#include <map>
#include <set>

#include "nodes/manifest.h"
#include "xml/groot_names.h"

namespace swarmbt::xml {
namespace {

using tinyxml2::XMLElement;

bool isSubTree(const XMLElement& e) { return std::strcmp(e.Name(), "SubTree") == 0; }

/// "arg0", "arg12": the name of an argument.
bool isArgName(std::string_view name) {
  if (name.size() < 4 || name.substr(0, 3) != "arg") return false;
  for (char c : name.substr(3))
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

bool portableBody(const XMLElement& e, const BehaviourLibrary& library) {
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next())
    if (placeholderIndex(a->Value()) >= 0 && !isArgName(a->Name())) return false;
  if (!nodes::findNode(e.Name()))
    if (const Behaviour* b = library.find(e.Name()); b && !hasPortedTree(*b, library)) return false;
  for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
    if (!portableBody(*c, library)) return false;
  return true;
}

/// The behaviour a tree ID names in the ported view: "Porter", or "Porter__2" when the input
/// had a tree of that name.
const Behaviour* portedBehaviour(std::string_view id, const BehaviourLibrary& library) {
  if (const std::size_t at = id.rfind("__"); at != std::string_view::npos && at > 0 && at + 2 < id.size()) {
    bool digits = true;
    for (char c : id.substr(at + 2)) digits = digits && std::isdigit(static_cast<unsigned char>(c));
    if (digits) id = id.substr(0, at);
  }
  const Behaviour* b = library.find(id);
  return b && hasPortedTree(*b, library) ? b : nullptr;
}

using Folded = std::map<std::string, const Behaviour*>;  // tree ID -> the behaviour it shows

void collectUses(XMLElement& e, const std::string& id, std::vector<XMLElement*>& out) {
  if (isSubTree(e) && e.Attribute("ID") && id == e.Attribute("ID")) out.push_back(&e);
  for (XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) collectUses(*c, id, out);
}

/// Every <SubTree> under `e` that uses a tree of `folded` becomes the behaviour element, in
/// place (so that diagnostics keep its line).
void replaceUses(XMLElement& e, const Folded& folded) {
  for (XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    const auto it = isSubTree(*c) && c->Attribute("ID") ? folded.find(c->Attribute("ID")) : folded.end();
    if (it == folded.end()) {
      replaceUses(*c, folded);
      continue;
    }
    c->SetName(it->second->name.c_str());
    c->DeleteAttribute("ID");
    if (const char* label = c->Attribute("name"); label && it->second->name == label) c->DeleteAttribute("name");
  }
}

/// Whether a tree is the ported view of `b`, with the uses of `folded` trees in it folded.
bool showsPortedBehaviour(const XMLElement& tree, const Behaviour& b, const Folded& folded,
                          const BehaviourLibrary& library, tinyxml2::XMLDocument& dom) {
  const XMLElement* body = tree.FirstChildElement();
  if (!body || body->NextSiblingElement()) return false;
  // A copy in the same document, so that SubTrees to other trees still resolve.
  XMLElement* holder = dom.NewElement("BehaviorTree");
  holder->InsertEndChild(body->DeepClone(&dom));
  replaceUses(*holder, folded);
  const bool same = showsBehaviour(*holder, {&b, portReferences(b)}, library);
  dom.DeleteNode(holder);
  return same;
}

/// The argN attributes of a use.
std::map<std::string, std::string> portValues(const XMLElement& use) {
  std::map<std::string, std::string> values;
  for (const tinyxml2::XMLAttribute* a = use.FirstAttribute(); a; a = a->Next())
    if (isArgName(a->Name())) values[a->Name()] = a->Value();
  return values;
}

/// Writes the values into every "{argN}" of the subtree.
void substitutePorts(XMLElement& e, const std::map<std::string, std::string>& values) {
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
    const std::string_view v = a->Value();
    if (v.size() > 2 && v.front() == '{' && v.back() == '}')
      if (const auto it = values.find(std::string(v.substr(1, v.size() - 2))); it != values.end())
        e.SetAttribute(a->Name(), it->second.c_str());
  }
  for (XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) substitutePorts(*c, values);
}

}  // namespace

bool hasPortedTree(const Behaviour& behaviour, const BehaviourLibrary& library) {
  return behaviour.body && portableBody(*behaviour.body, library);
}

std::vector<std::string> portReferences(const Behaviour& behaviour) {
  std::vector<std::string> refs;
  for (std::size_t i = 0; i < behaviour.params.size(); ++i) refs.push_back("{arg" + std::to_string(i) + "}");
  return refs;
}

void foldPortedBehaviourTrees(TreeDocument& document, const BehaviourLibrary& library) {
  tinyxml2::XMLDocument& dom = document.dom();
  XMLElement* root = document.rootElement();
  std::vector<XMLElement*> trees;
  Folded candidates;
  for (XMLElement* t = root->FirstChildElement("BehaviorTree"); t; t = t->NextSiblingElement("BehaviorTree")) {
    trees.push_back(t);
    const char* id = t->Attribute("ID");
    if (!id || document.mainTreeId() == id) continue;
    if (const Behaviour* b = portedBehaviour(id, library)) candidates.emplace(id, b);
  }
  // The trees that show their behaviour, given the others that do: drop the ones that do not
  // until none is left to drop (a tree that uses a changed one is changed too).
  Folded folded = candidates;
  for (bool dropped = true; dropped;) {
    dropped = false;
    for (XMLElement* t : trees)
      if (const auto it = t->Attribute("ID") ? folded.find(t->Attribute("ID")) : folded.end();
          it != folded.end() && !showsPortedBehaviour(*t, *it->second, folded, library, dom)) {
        folded.erase(it);
        dropped = true;
      }
  }

  std::vector<XMLElement*> kept;
  for (XMLElement* t : trees) {
    if (folded.count(t->Attribute("ID") ? t->Attribute("ID") : "")) {
      root->DeleteChild(t);
    } else {
      replaceUses(*t, folded);
      kept.push_back(t);
    }
  }

  // Changed trees: their uses' arguments go into the body, callers first.
  std::set<std::string> changed;
  for (const auto& [id, b] : candidates)
    if (!folded.count(id) && !b->params.empty()) changed.insert(id);
  for (bool progress = true; progress;) {
    progress = false;
    for (auto it = changed.begin(); it != changed.end();) {
      std::vector<XMLElement*> uses;
      bool ready = true;
      for (XMLElement* t : kept) {
        const std::size_t before = uses.size();
        collectUses(*t, *it, uses);
        if (uses.size() != before && t->Attribute("ID") && changed.count(t->Attribute("ID"))) ready = false;
      }
      if (!ready) {
        ++it;
        continue;
      }
      bool same = !uses.empty();
      for (XMLElement* use : uses) same = same && portValues(*use) == portValues(*uses.front());
      if (same) {
        substitutePorts(*document.tree(*it), portValues(*uses.front()));
        for (XMLElement* use : uses)
          for (const auto& [name, value] : portValues(*use)) use->DeleteAttribute(name.c_str());
      }
      it = changed.erase(it);
      progress = true;
    }
  }
}

}  // namespace swarmbt::xml
