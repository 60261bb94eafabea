#include "xml/element_path.h"

#include <cstring>
#include <vector>

namespace swarmbt::xml {
namespace {

std::string step(const tinyxml2::XMLElement& e) {
  const char* name = e.Name();
  if (std::strcmp(name, "BehaviorTree") == 0) {
    const char* id = e.Attribute("ID");
    return id ? std::string("BehaviorTree[") + id + "]" : std::string("BehaviorTree");
  }
  const tinyxml2::XMLNode* parent = e.Parent();
  int index = 0, same = 0;
  if (parent) {
    for (auto* s = parent->FirstChildElement(name); s; s = s->NextSiblingElement(name)) {
      ++same;
      if (s == &e) index = same;
    }
  }
  std::string out = name;
  if (same > 1) out += "[" + std::to_string(index) + "]";
  return out;
}

}  // namespace

std::string elementPath(const tinyxml2::XMLElement& element) {
  std::vector<std::string> steps;
  for (const tinyxml2::XMLElement* e = &element; e; e = e->Parent() ? e->Parent()->ToElement() : nullptr) {
    if (std::strcmp(e->Name(), "root") == 0) break;
    steps.push_back(step(*e));
    if (std::strcmp(e->Name(), "BehaviorTree") == 0) break;
  }
  std::string path;
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) path += "/" + *it;
  return path;
}

}  // namespace swarmbt::xml
