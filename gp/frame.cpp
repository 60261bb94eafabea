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

const XMLElement* evolvedPart(const XMLElement& body) {
  if (std::strcmp(body.Name(), kFrameTag) != 0) return nullptr;
  const XMLElement* first = body.FirstChildElement();
  const XMLElement* second = first ? first->NextSiblingElement() : nullptr;
  if (!second || second->NextSiblingElement()) return nullptr;
  if (std::strcmp(first->Name(), kFrameAvoidance) != 0 || first->FirstChildElement()) return nullptr;
  for (const tinyxml2::XMLAttribute* a = first->FirstAttribute(); a; a = a->Next())
    if (std::strcmp(a->Name(), "name") != 0) return nullptr;
  return second;
}

}  // namespace swarmbt::gp
