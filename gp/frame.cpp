#include "gp/frame.h"

#include <cstring>

namespace swarmbt::gp {

using tinyxml2::XMLElement;

XMLElement* appendFramed(const XMLElement& evolved, tinyxml2::XMLNode& parent) {
  tinyxml2::XMLDocument& doc = *parent.GetDocument();
  XMLElement* frame = doc.NewElement(kFrameTag);
  parent.InsertEndChild(frame);
  frame->InsertEndChild(doc.NewElement(kFrameAvoidance));
  frame->InsertEndChild(evolved.DeepClone(&doc));
  return frame;
}

xml::TreeDocument framedDocument(const Genome& genome, std::string file) {
  tinyxml2::XMLDocument scratch;
  const XMLElement* framed = appendFramed(genome.top(), scratch);
  return xml::TreeDocument::fromElement(*framed, std::move(file));
}

namespace {

/// Whether `body` is a ReactiveFallback whose first child is a bare <Avoidance/> (a name label
/// aside) and which has at least one more child.
bool framed(const XMLElement& body) {
  if (std::strcmp(body.Name(), kFrameTag) != 0) return false;
  const XMLElement* first = body.FirstChildElement();
  if (!first || !first->NextSiblingElement()) return false;
  if (std::strcmp(first->Name(), kFrameAvoidance) != 0 || first->FirstChildElement()) return false;
  for (const tinyxml2::XMLAttribute* a = first->FirstAttribute(); a; a = a->Next())
    if (std::strcmp(a->Name(), "name") != 0) return false;
  return true;
}

}  // namespace

const XMLElement* evolvedPart(const XMLElement& body) {
  if (!framed(body)) return nullptr;
  const XMLElement* second = body.FirstChildElement()->NextSiblingElement();
  return second->NextSiblingElement() ? nullptr : second;
}

std::optional<Genome> unframed(const XMLElement& body) {
  if (!framed(body)) return std::nullopt;
  if (const XMLElement* only = evolvedPart(body)) return Genome(*only);
  tinyxml2::XMLDocument scratch;
  XMLElement* fallback = scratch.NewElement(kFrameTag);
  scratch.InsertEndChild(fallback);
  for (const XMLElement* c = body.FirstChildElement()->NextSiblingElement(); c; c = c->NextSiblingElement())
    fallback->InsertEndChild(c->DeepClone(&scratch));
  return Genome(*fallback);
}

}  // namespace swarmbt::gp
