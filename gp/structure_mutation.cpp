#include "gp/structure_mutation.h"

#include <algorithm>
#include <cstring>
#include <string_view>
#include <vector>

#include "gp/composite_kind.h"
#include "gp/initialisation.h"

namespace swarmbt::gp {
namespace {

std::size_t index(std::size_t count, bt::Rng& rng) {
  return static_cast<std::size_t>(rng.uniformInt(0, static_cast<std::int64_t>(count) - 1));
}

const Primitive* functionNamed(const PrimitiveSet& set, const char* name) {
  for (const Primitive& p : set.functions())
    if (p.name == name) return &p;
  return nullptr;
}

/// The element's `k`-th child element.
tinyxml2::XMLElement* childAt(tinyxml2::XMLElement& parent, int k) {
  tinyxml2::XMLElement* c = parent.FirstChildElement();
  for (int i = 0; i < k && c; ++i) c = c->NextSiblingElement();
  return c;
}

/// A sequence of a random condition and a random action, in a scratch document; null when the
/// set lacks one of the three.
const tinyxml2::XMLElement* rule(const PrimitiveSet& set, tinyxml2::XMLDocument& scratch, bt::Rng& rng) {
  std::vector<const Primitive*> sequences, pairs, conditions, actions;
  for (const Primitive& p : set.functions()) {
    if (p.min_children > 2 || p.max_children < 2) continue;
    pairs.push_back(&p);
    if (isSequenceName(p.name)) sequences.push_back(&p);
  }
  for (const Primitive& p : set.terminals()) (p.condition ? conditions : actions).push_back(&p);
  const auto& tops = sequences.empty() ? pairs : sequences;
  if (tops.empty() || conditions.empty() || actions.empty()) return nullptr;
  auto element = [&](const Primitive& p, tinyxml2::XMLNode& parent) {
    tinyxml2::XMLElement* e = scratch.NewElement(p.name.c_str());
    parent.InsertEndChild(e);
    set.drawArguments(*e, p.args, rng);
    return e;
  };
  tinyxml2::XMLElement* top = element(*tops[index(tops.size(), rng)], scratch);
  element(*conditions[index(conditions.size(), rng)], *top);
  element(*actions[index(actions.size(), rng)], *top);
  return top;
}

/// A fresh subtree of the shape asked for, of at most `depth` edges, in a scratch document;
/// null when it cannot be made within that depth.
const tinyxml2::XMLElement* grown(const PrimitiveSet& set, int depth, InsertShape shape, tinyxml2::XMLDocument& scratch,
                                  bt::Rng& rng) {
  if (shape == InsertShape::Rule) return depth >= 1 ? rule(set, scratch, rng) : nullptr;
  return appendRandomTree(set, std::max(0, depth), GenMethod::Grow, scratch, rng);
}

/// Puts `at` (and its subtree) under a new `wrapper` node, beside a copy of `fresh` (first or
/// second), where `at` was.
void wrapNode(Genome& genome, const NodeRef& at, const Primitive& wrapper, const tinyxml2::XMLElement& fresh,
              bool freshFirst, const PrimitiveSet& set, bt::Rng& rng) {
  tinyxml2::XMLDocument scratch;
  tinyxml2::XMLElement* node = scratch.NewElement(wrapper.name.c_str());
  scratch.InsertEndChild(node);
  set.drawArguments(*node, wrapper.args, rng);
  node->InsertEndChild((freshFirst ? &fresh : at.element)->DeepClone(&scratch));
  node->InsertEndChild((freshFirst ? at.element : &fresh)->DeepClone(&scratch));
  if (at.depth == 0) genome = Genome(*node);
  else replaceWithCopy(*at.element, *node);
}

}  // namespace

bool mutateInsert(Genome& genome, const PrimitiveSet& set, int subtree_depth_max, int max_depth, bt::Rng& rng,
                  InsertShape shape) {
  const int needs = shape == InsertShape::Rule ? 2 : 1;  // edges below the node the subtree goes into
  const std::vector<NodeRef> nodes = listNodes(genome.top());
  std::vector<NodeRef> roomy;
  for (const NodeRef& n : nodes) {
    const Primitive* p = functionNamed(set, n.element->Name());
    if (p && n.children < p->max_children && n.depth + needs <= max_depth) roomy.push_back(n);
  }
  tinyxml2::XMLDocument scratch;
  // A rule goes in front of (or behind) any node half of the time: a branch of its own, with a
  // fallback's priority, where a child slot may only extend a sequence.
  const bool wrap = roomy.empty() || (shape == InsertShape::Rule && rng.bernoulli(0.5));
  if (!wrap) {
    const NodeRef& at = roomy[index(roomy.size(), rng)];
    const tinyxml2::XMLElement* fresh =
        grown(set, std::min(subtree_depth_max, max_depth - at.depth - 1), shape, scratch, rng);
    if (!fresh) return false;
    const int position = static_cast<int>(index(static_cast<std::size_t>(at.children) + 1, rng));
    tinyxml2::XMLElement* copy = fresh->DeepClone(&genome.document())->ToElement();
    if (position == 0) at.element->InsertFirstChild(copy);
    else at.element->InsertAfterChild(childAt(*at.element, position - 1), copy);
    return true;
  }
  // Wrapping: a rule wraps any node that can go one level deeper (into a fallback where the set
  // has one); a subtree only the whole genome, when no node has room.
  std::vector<const Primitive*> pairs, fallbacks;
  for (const Primitive& p : set.functions()) {
    if (p.min_children > 2 || p.max_children < 2) continue;
    pairs.push_back(&p);
    if (isFallbackName(p.name)) fallbacks.push_back(&p);
  }
  const auto& wrappers = shape == InsertShape::Rule && !fallbacks.empty() ? fallbacks : pairs;
  if (wrappers.empty()) return false;
  std::vector<NodeRef> wrappable;
  for (const NodeRef& n : nodes)
    if ((shape == InsertShape::Rule || n.depth == 0) && n.depth + 1 + std::max(n.height, needs - 1) <= max_depth)
      wrappable.push_back(n);
  if (wrappable.empty()) return false;
  const NodeRef& at = wrappable[index(wrappable.size(), rng)];
  const Primitive& wrapper = *wrappers[index(wrappers.size(), rng)];
  const bool freshFirst = !rng.bernoulli(0.5);
  const tinyxml2::XMLElement* fresh =
      grown(set, std::min(subtree_depth_max, max_depth - at.depth - 1), shape, scratch, rng);
  if (!fresh) return false;
  wrapNode(genome, at, wrapper, *fresh, freshFirst, set, rng);
  return true;
}

bool mutateDelete(Genome& genome, const PrimitiveSet& set, bt::Rng& rng) {
  std::vector<NodeRef> spare;
  for (const NodeRef& n : listNodes(genome.top())) {
    const Primitive* p = functionNamed(set, n.element->Name());
    const int needed = p ? std::max(1, p->min_children) : 1;
    if (n.children > needed) spare.push_back(n);
  }
  if (spare.empty()) return false;
  const NodeRef& at = spare[index(spare.size(), rng)];
  at.element->DeleteChild(childAt(*at.element, static_cast<int>(index(static_cast<std::size_t>(at.children), rng))));
  return true;
}

}  // namespace swarmbt::gp
