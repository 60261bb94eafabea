#include "xml/expand.h"

#include <cstring>
#include <string>
#include <vector>

#include "nodes/manifest.h"
#include "xml/tree_index.h"

namespace swarmbt::xml {
namespace {

using tinyxml2::XMLElement;

// Recursion depth: the inlined depth plus the nesting, within bt::limits() for every tree
// readTreeText accepts.
void expand(const XMLElement& e, const BehaviourLibrary& library, const std::vector<std::string>* args,
            tinyxml2::XMLNode& parent, TreeIndex& trees) {
  auto value = [&](const char* text) { return substitutePlaceholder(text, args); };
  if (std::strcmp(e.Name(), "SubTree") == 0) {
    if (const XMLElement* t = e.Attribute("ID") ? trees.find(e, e.Attribute("ID")) : nullptr)
      if (const XMLElement* body = t->FirstChildElement()) expand(*body, library, args, parent, trees);
    return;
  }
  if (!nodes::findNode(e.Name())) {
    if (const Behaviour* b = library.find(e.Name())) {
      std::vector<std::string> callArgs;
      for (std::size_t i = 0; i < b->params.size(); ++i) {
        const char* v = e.Attribute(("arg" + std::to_string(i)).c_str());
        callArgs.push_back(v ? value(v) : "");
      }
      expand(*b->body, library, &callArgs, parent, trees);
      return;
    }
  }
  XMLElement* copy = parent.GetDocument()->NewElement(e.Name());
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next())
    copy->SetAttribute(a->Name(), value(a->Value()).c_str());
  parent.InsertEndChild(copy);
  for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) expand(*c, library, args, *copy, trees);
}

}  // namespace

void appendExpanded(const XMLElement& element, const BehaviourLibrary& library, tinyxml2::XMLNode& parent) {
  TreeIndex trees;
  expand(element, library, nullptr, parent, trees);
}

TreeDocument expandDocument(const TreeDocument& document, const BehaviourLibrary& library) {
  tinyxml2::XMLDocument scratch;
  XMLElement* holder = scratch.NewElement("holder");
  scratch.InsertEndChild(holder);
  if (const XMLElement* body = document.mainBody()) appendExpanded(*body, library, *holder);
  TreeDocument out = TreeDocument::fromElement(*holder->FirstChildElement(), document.file());
  if (const char* f = document.rootElement()->Attribute("BTCPP_format"))
    out.rootElement()->SetAttribute("BTCPP_format", f);
  return out;
}

}  // namespace swarmbt::xml
