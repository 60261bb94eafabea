#include "gp/genome.h"

#include <algorithm>

#include "xml/builder.h"
#include "xml/writer.h"
#include "xml/xml_errors.h"

namespace swarmbt::gp {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

std::unique_ptr<XMLDocument> newDocument() {
  return std::make_unique<XMLDocument>(true, tinyxml2::COLLAPSE_WHITESPACE);
}

/// Removes everything that is not an element (comments, text) from a subtree.
void keepElementsOnly(XMLNode& node) {
  for (XMLNode* c = node.FirstChild(); c;) {
    XMLNode* next = c->NextSibling();
    if (c->ToElement()) {
      keepElementsOnly(*c);
    } else {
      node.DeleteChild(c);
    }
    c = next;
  }
}

int visit(XMLElement& e, int depth, std::vector<NodeRef>& out) {
  const std::size_t index = out.size();
  out.push_back({&e, depth, 0, 0});
  int height = 0, children = 0;
  for (XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    height = std::max(height, 1 + visit(*c, depth + 1, out));
    ++children;
  }
  out[index].height = height;
  out[index].children = children;
  return height;
}

}  // namespace

Genome::Genome() : doc_(newDocument()) { doc_->InsertEndChild(doc_->NewElement("AlwaysFailure")); }

Genome::Genome(const XMLElement& top) : doc_(newDocument()) { doc_->InsertEndChild(top.DeepClone(doc_.get())); }

Genome::Genome(const Genome& other) : Genome(other.top()) {}

Genome& Genome::operator=(const Genome& other) {
  if (this != &other) {
    auto doc = newDocument();
    doc->InsertEndChild(other.top().DeepClone(doc.get()));
    doc_ = std::move(doc);
  }
  return *this;
}

Genome::Genome(Genome&&) noexcept = default;
Genome& Genome::operator=(Genome&&) noexcept = default;
Genome::~Genome() = default;

int Genome::size() const { return xml::treeStats(top()).nodes; }
int Genome::depth() const { return xml::treeStats(top()).depth; }

std::string Genome::text(const xml::BehaviourLibrary& library, int indent) const {
  return xml::writeCanonicalElement(top(), library, indent);
}

void Genome::canonicalise(const xml::BehaviourLibrary& library) {
  std::string error;
  if (auto again = parse(text(library), &error)) *this = std::move(*again);
}

std::optional<Genome> Genome::parse(std::string_view text, std::string* error) {
  auto doc = newDocument();
  if (doc->Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    if (error) *error = "line " + std::to_string(doc->ErrorLineNum()) + ": " + xml::describeXmlError(*doc);
    return std::nullopt;
  }
  int elements = 0;
  for (const XMLElement* e = doc->FirstChildElement(); e; e = e->NextSiblingElement()) ++elements;
  if (elements != 1) {
    if (error) *error = "a genome is exactly one element, found " + std::to_string(elements);
    return std::nullopt;
  }
  keepElementsOnly(*doc);
  Genome g;
  g.doc_ = std::move(doc);
  return g;
}

std::vector<NodeRef> listNodes(XMLElement& top) {
  std::vector<NodeRef> out;
  visit(top, 0, out);
  return out;
}

XMLElement* replaceWithCopy(XMLElement& target, const XMLElement& source) {
  XMLDocument* doc = target.GetDocument();
  XMLNode* parent = target.Parent();
  XMLNode* copy = source.DeepClone(doc);
  parent->InsertAfterChild(&target, copy);
  parent->DeleteChild(&target);
  return copy->ToElement();
}

XMLElement* moveSubtree(XMLElement& source, XMLNode& parent, XMLNode* after) {
  XMLNode* copy = source.DeepClone(parent.GetDocument());
  if (after) {
    parent.InsertAfterChild(after, copy);
  } else {
    parent.InsertEndChild(copy);
  }
  source.Parent()->DeleteChild(&source);
  return copy->ToElement();
}

}  // namespace swarmbt::gp
