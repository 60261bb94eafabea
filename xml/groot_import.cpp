#include "xml/groot_import.h"

#include <cstring>
#include <map>
#include <vector>

#include "bt/file_io.h"
#include "xml/groot_names.h"
#include "xml/groot_ports.h"
#include "xml/reading_options.h"

namespace swarmbt::xml {
namespace {

using tinyxml2::XMLElement;

bool is(const XMLElement& e, const char* name) { return std::strcmp(e.Name(), name) == 0; }

/// Groot 1 writes <!-- ////////// --> between the trees of a file it saves.
bool isGrootSeparator(const tinyxml2::XMLComment& c) {
  const std::string_view text = c.Value();
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return false;
  const std::size_t last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1).find_first_not_of('/') == std::string_view::npos;
}

void removeSeparators(tinyxml2::XMLNode& parent) {
  for (tinyxml2::XMLNode* n = parent.FirstChild(); n;) {
    tinyxml2::XMLNode* next = n->NextSibling();
    if (const tinyxml2::XMLComment* c = n->ToComment(); c && isGrootSeparator(*c)) parent.DeleteChild(n);
    n = next;
  }
}

/// Undoes escapeComment on every comment of the document.
void unescapeComments(tinyxml2::XMLNode& parent) {
  for (tinyxml2::XMLNode* n = parent.FirstChild(); n; n = n->NextSibling()) {
    if (tinyxml2::XMLComment* c = n->ToComment())
      c->SetValue(unescapeComment(c->Value()).c_str());
    else if (n->ToElement())
      unescapeComments(*n);
  }
}

void collectSubTrees(XMLElement& e, std::vector<XMLElement*>& out) {
  if (is(e, "SubTree")) out.push_back(&e);
  for (XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) collectSubTrees(*c, out);
}

std::vector<XMLElement*> allSubTrees(TreeDocument& doc) {
  std::vector<XMLElement*> refs;
  for (XMLElement* t = doc.rootElement()->FirstChildElement("BehaviorTree"); t; t = t->NextSiblingElement("BehaviorTree"))
    if (XMLElement* body = t->FirstChildElement()) collectSubTrees(*body, refs);
  return refs;
}

/// Turns the behaviours' trees of the subtree view back into behaviour elements.
void foldBehaviourTrees(TreeDocument& doc, const BehaviourLibrary& library) {
  std::map<std::string, BehaviourCall> folded;
  for (XMLElement* t = doc.rootElement()->FirstChildElement("BehaviorTree"); t; t = t->NextSiblingElement("BehaviorTree")) {
    const char* id = t->Attribute("ID");
    if (!id || doc.mainTreeId() == id) continue;
    for (BehaviourCall& call : parseBehaviourTreeId(id, library))
      if (showsBehaviour(*t, call, library)) {
        folded.emplace(id, std::move(call));
        break;
      }
  }
  if (folded.empty()) return;
  for (XMLElement* ref : allSubTrees(doc)) {
    const char* id = ref->Attribute("ID");
    const auto it = id ? folded.find(id) : folded.end();
    if (it == folded.end()) continue;
    XMLElement* element = doc.dom().NewElement(it->second.behaviour->name.c_str());
    if (const char* label = ref->Attribute("name")) element->SetAttribute("name", label);
    for (std::size_t i = 0; i < it->second.args.size(); ++i)
      element->SetAttribute(("arg" + std::to_string(i)).c_str(), it->second.args[i].c_str());
    ref->Parent()->InsertAfterChild(ref, element);
    ref->Parent()->DeleteChild(ref);
  }
  XMLElement* root = doc.rootElement();
  for (XMLElement* t = root->FirstChildElement("BehaviorTree"); t;) {
    XMLElement* next = t->NextSiblingElement("BehaviorTree");
    if (const char* id = t->Attribute("ID"); id && folded.count(id)) root->DeleteChild(t);
    t = next;
  }
}

/// The header comment of a `swarmbt groot` file, if it has one.
std::pair<tinyxml2::XMLNode*, std::optional<GrootHeader>> findHeader(tinyxml2::XMLDocument& dom) {
  for (tinyxml2::XMLNode* n = dom.FirstChild(); n && n != dom.RootElement(); n = n->NextSibling())
    if (const tinyxml2::XMLComment* c = n->ToComment())
      if (auto h = parseGrootHeader(c->Value())) return {n, h};
  return {nullptr, std::nullopt};
}

}  // namespace

std::optional<TreeDocument> readGrootText(std::string_view text, const std::string& file,
                                          const BehaviourLibrary& library, bt::Diagnostics& out,
                                          const std::string& mainTree) {
  // Before checking: the SubTree ports of the subtree view are no arguments swarmbt knows.
  auto beforeChecking = [&](TreeDocument& d) {
    const std::optional<GrootHeader> header = findHeader(d.dom()).second;
    // Groot 1 names every node it saves after its ID; a file still carrying the header comes
    // straight from `swarmbt groot`, which keeps the names of the source as they were.
    if (!header)
      for (XMLElement* ref : allSubTrees(d))
        if (const char* label = ref->Attribute("name"); label && ref->Attribute("ID") &&
                                                        std::strcmp(label, ref->Attribute("ID")) == 0)
          ref->DeleteAttribute("name");
    if (!header || header->behaviours == BehaviourView::Subtree) foldPortedBehaviourTrees(d, library);
  };
  auto doc = readTreeText(text, file, library, out, beforeChecking, mainTree);
  if (!doc) return std::nullopt;
  tinyxml2::XMLDocument& dom = doc->dom();
  XMLElement* root = doc->rootElement();

  const auto [headerComment, header] = findHeader(dom);
  if (headerComment) dom.DeleteChild(headerComment);
  removeSeparators(dom);
  removeSeparators(*root);
  unescapeComments(dom);

  if (header) {
    if (header->source_format)
      root->SetAttribute("BTCPP_format", header->source_format->c_str());
    else
      root->DeleteAttribute("BTCPP_format");
  }
  // Trees written with the arguments in their IDs (behaviourTreeId).
  if (!header || header->behaviours == BehaviourView::Subtree) foldBehaviourTrees(*doc, library);
  return doc;
}

std::optional<TreeDocument> readGrootFile(const std::string& path, const BehaviourLibrary& library,
                                          bt::Diagnostics& out) {
  std::string why;
  const auto text = bt::readTextFile(path, &why);
  if (!text) {
    out.push_back({path, 0, "", "cannot read the file: " + why});
    return std::nullopt;
  }
  return readGrootText(*text, path, library, out, readingOptions().main_tree);
}

}  // namespace swarmbt::xml
