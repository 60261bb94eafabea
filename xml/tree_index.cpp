#include "xml/tree_index.h"

#include <cstring>

namespace swarmbt::xml {

const tinyxml2::XMLElement* TreeIndex::find(const tinyxml2::XMLElement& anywhere, std::string_view id) {
  const tinyxml2::XMLDocument* doc = anywhere.GetDocument();
  auto [it, added] = documents_.try_emplace(doc);
  Ids& ids = it->second;
  if (added) {
    if (const tinyxml2::XMLElement* root = doc->RootElement()) {
      if (std::strcmp(root->Name(), "BehaviorTree") == 0) {
        if (const char* tid = root->Attribute("ID")) ids.emplace(tid, root);
      } else {
        for (const tinyxml2::XMLElement* t = root->FirstChildElement("BehaviorTree"); t;
             t = t->NextSiblingElement("BehaviorTree"))
          if (const char* tid = t->Attribute("ID")) ids.emplace(tid, t);  // emplace keeps the first
      }
    }
  }
  const auto found = ids.find(std::string(id));
  return found == ids.end() ? nullptr : found->second;
}

}  // namespace swarmbt::xml
