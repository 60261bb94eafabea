#include "xml/element_path.h"

#include <cstring>
#include <vector>

#include "bt/limits.h"

namespace swarmbt::xml {
namespace {

std::string step(const tinyxml2::XMLElement& e) {
  const char* name = e.Name();
  if (std::strcmp(name, "BehaviorTree") == 0) {
    const char* id = e.Attribute("ID");
    return id ? "BehaviorTree[" + bt::quoted(id) + "]" : std::string("BehaviorTree");
  }
  const tinyxml2::XMLNode* parent = e.Parent();
  int index = 0, same = 0;
  if (parent) {
    for (auto* s = parent->FirstChildElement(name); s; s = s->NextSiblingElement(name)) {
      ++same;
      if (s == &e) index = same;
    }
  }
  std::string out = bt::quoted(name);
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
  // A deep element's path keeps its first and last steps: every step may hold a quoted name,
  // and a diagnostic line stays short at any depth.
  constexpr std::size_t kHead = 3, kTail = 8;
  std::string path;
  const std::size_t n = steps.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (n > kHead + kTail + 1 && i == kHead) {
      path += "/... (" + std::to_string(n - kHead - kTail) + " more)";
      i = n - kTail - 1;
      continue;
    }
    path += "/" + steps[n - 1 - i];
  }
  return path;
}

}  // namespace swarmbt::xml
