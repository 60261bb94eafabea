#include "gp/structure_mutation.h"

#include <algorithm>
#include <cstring>
#include <vector>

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
    if (p.name.size() >= 8 && p.name.compare(p.name.size() - 8, 8, "Sequence") == 0) sequences.push_back(&p);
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

}  // namespace

bool mutateInsert(Genome& genome, const PrimitiveSet& set, int subtree_depth_max, int max_depth, bt::Rng& rng,
                  InsertShape shape) {
  const int needs = shape == InsertShape::Rule ? 2 : 1;  // edges below the node the subtree goes into
  std::vector<NodeRef> roomy;
  for (const NodeRef& n : listNodes(genome.top())) {
    const Primitive* p = functionNamed(set, n.element->Name());
    if (p && n.children < p->max_children && n.depth + needs <= max_depth) roomy.push_back(n);
  }
  tinyxml2::XMLDocument scratch;
  if (!roomy.empty()) {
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
  // No room anywhere: a new top node holding the genome and a new subtree.
  if (genome.depth() + 1 > max_depth || needs > max_depth) return false;
  std::vector<const Primitive*> pairs;
  for (const Primitive& p : set.functions())
    if (p.min_children <= 2 && p.max_children >= 2) pairs.push_back(&p);
  if (pairs.empty()) return false;
  const Primitive& top = *pairs[index(pairs.size(), rng)];
  const bool genomeFirst = rng.bernoulli(0.5);
  const tinyxml2::XMLElement* fresh = grown(set, std::min(subtree_depth_max, max_depth - 1), shape, scratch, rng);
  if (!fresh) return false;
  tinyxml2::XMLDocument wrapped;
  tinyxml2::XMLElement* node = wrapped.NewElement(top.name.c_str());
  wrapped.InsertEndChild(node);
  set.drawArguments(*node, top.args, rng);
  const tinyxml2::XMLElement* old = &genome.top();
  node->InsertEndChild((genomeFirst ? old : fresh)->DeepClone(&wrapped));
  node->InsertEndChild((genomeFirst ? fresh : old)->DeepClone(&wrapped));
  genome = Genome(*node);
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
