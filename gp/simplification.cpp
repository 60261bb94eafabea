#include "gp/simplification.h"

#include <cstring>
#include <string_view>

#include "gp/composite_kind.h"
#include "nodes/manifest.h"

namespace swarmbt::gp {
namespace {

constexpr unsigned kAny = kMaySucceed | kMayFail | kMayRun;
// Behaviour bodies may use other behaviours; the library refuses cycles, this bounds the walk
// in any case.
constexpr int kMaxNesting = 64;

bool isComposite(const tinyxml2::XMLElement& e) {
  const nodes::NodeSpec* spec = nodes::findNode(e.Name());
  return spec && spec->kind == nodes::NodeKind::Control && (isSequenceName(e.Name()) || isFallbackName(e.Name()));
}

/// A sequence goes past a child only on SUCCESS, a fallback only on FAILURE.
unsigned passOn(std::string_view composite) { return isSequenceName(composite) ? kMaySucceed : kMayFail; }

unsigned outcomesAt(const tinyxml2::XMLElement& node, const xml::BehaviourLibrary& library, int nesting) {
  if (nesting > kMaxNesting) return kAny;
  const std::string_view name = node.Name();
  if (const xml::Behaviour* b = library.find(name)) return b->body ? outcomesAt(*b->body, library, nesting + 1) : kAny;
  const nodes::NodeSpec* spec = nodes::findNode(name);
  if (!spec) return kAny;
  switch (spec->kind) {
    case nodes::NodeKind::Action: return kMaySucceed | kMayRun;
    case nodes::NodeKind::Condition: return kMaySucceed | kMayFail;
    case nodes::NodeKind::Decorator: {
      const tinyxml2::XMLElement* child = node.FirstChildElement();
      if (!child) return kAny;
      const unsigned c = outcomesAt(*child, library, nesting);
      const unsigned running = c & kMayRun;
      if (name == "Inverter")
        return running | ((c & kMaySucceed) ? kMayFail : 0u) | ((c & kMayFail) ? kMaySucceed : 0u);
      if (name == "ForceSuccess") return running | ((c & (kMaySucceed | kMayFail)) ? kMaySucceed : 0u);
      if (name == "ForceFailure") return running | ((c & (kMaySucceed | kMayFail)) ? kMayFail : 0u);
      return kAny;
    }
    case nodes::NodeKind::Control: {
      if (!isComposite(node)) return kAny;
      // A child is reached when every child before it may pass on; the composite passes on
      // (SUCCESS for a sequence, FAILURE for a fallback) when every child may.
      const unsigned pass = passOn(name);
      const unsigned stop = (kMaySucceed | kMayFail) & ~pass;
      unsigned result = 0;
      bool reached = true;
      for (const tinyxml2::XMLElement* c = node.FirstChildElement(); c && reached; c = c->NextSiblingElement()) {
        const unsigned o = outcomesAt(*c, library, nesting);
        result |= o & (stop | kMayRun);
        reached = (o & pass) != 0;
      }
      if (reached) result |= pass;
      return result;
    }
  }
  return kAny;
}

/// Simplifies the subtree under `node` (children first); returns the element that now stands
/// where `node` stood.
tinyxml2::XMLElement* simplifyAt(tinyxml2::XMLElement& node, const xml::BehaviourLibrary& library) {
  // Behaviours are leaves to the GP: their bodies are not the genome's.
  if (library.find(node.Name())) return &node;
  for (tinyxml2::XMLElement* c = node.FirstChildElement(); c;) c = simplifyAt(*c, library)->NextSiblingElement();
  if (isComposite(node)) {
    const unsigned pass = passOn(node.Name());
    for (tinyxml2::XMLElement* c = node.FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (outcomesAt(*c, library, 0) & pass) continue;
      while (c->NextSiblingElement()) node.DeleteChild(c->NextSiblingElement());
      break;
    }
    const tinyxml2::XMLElement* only = node.FirstChildElement();
    if (only && !only->NextSiblingElement()) return replaceWithCopy(node, *only);
  }
  if (std::strcmp(node.Name(), "Inverter") == 0) {
    const tinyxml2::XMLElement* child = node.FirstChildElement();
    if (child && std::strcmp(child->Name(), "Inverter") == 0 && child->FirstChildElement() &&
        !child->FirstChildElement()->NextSiblingElement())
      return replaceWithCopy(node, *child->FirstChildElement());
  }
  return &node;
}

}  // namespace

unsigned outcomes(const tinyxml2::XMLElement& node, const xml::BehaviourLibrary& library) {
  return outcomesAt(node, library, 0);
}

int simplify(Genome& genome, const xml::BehaviourLibrary& library) {
  const int before = genome.size();
  simplifyAt(genome.top(), library);
  return before - genome.size();
}

}  // namespace swarmbt::gp
