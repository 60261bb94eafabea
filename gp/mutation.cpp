#include "gp/mutation.h"

#include <algorithm>
#include <string>
#include <vector>

#include "gp/initialisation.h"

namespace swarmbt::gp {
namespace {

template <class T>
const T& pick(const std::vector<T>& items, bt::Rng& rng) {
  return items[static_cast<std::size_t>(rng.uniformInt(0, static_cast<std::int64_t>(items.size()) - 1))];
}

std::string argName(std::size_t i) { return "arg" + std::to_string(i); }

}  // namespace

bool mutatePoint(Genome& genome, const PrimitiveSet& set, bt::Rng& rng) {
  const std::vector<NodeRef> nodes = listNodes(genome.top());
  const NodeRef& point = pick(nodes, rng);
  tinyxml2::XMLElement& e = *point.element;
  const std::string old = e.Name();
  std::vector<const Primitive*> candidates;
  const auto& pool = point.children == 0 ? set.terminals() : set.functions();
  for (const Primitive& p : pool)
    if (p.name != old && point.children >= p.min_children && point.children <= p.max_children) candidates.push_back(&p);
  if (candidates.empty()) return false;
  const Primitive& chosen = *pick(candidates, rng);
  const std::vector<nodes::ArgType> oldTypes = set.argTypes(old).value_or(std::vector<nodes::ArgType>{});
  std::vector<std::string> values;
  for (std::size_t i = 0; i < chosen.args.size(); ++i) {
    const char* kept = i < oldTypes.size() && oldTypes[i] == chosen.args[i] ? e.Attribute(argName(i).c_str()) : nullptr;
    values.push_back(kept ? std::string(kept) : set.drawArgument(chosen.args[i], rng));
  }
  while (const tinyxml2::XMLAttribute* a = e.FirstAttribute()) {
    const std::string name = a->Name();
    e.DeleteAttribute(name.c_str());
  }
  e.SetName(chosen.name.c_str());
  for (std::size_t i = 0; i < values.size(); ++i) e.SetAttribute(argName(i).c_str(), values[i].c_str());
  return true;
}

void mutateSubtree(Genome& genome, const PrimitiveSet& set, int subtree_depth_max, int max_depth, bt::Rng& rng) {
  const std::vector<NodeRef> nodes = listNodes(genome.top());
  const NodeRef& point = pick(nodes, rng);
  const int depth = std::max(0, std::min(subtree_depth_max, max_depth - point.depth));
  tinyxml2::XMLDocument scratch;
  const tinyxml2::XMLElement* fresh = appendRandomTree(set, depth, GenMethod::Grow, scratch, rng);
  replaceWithCopy(*point.element, *fresh);
}

bool mutateParameters(Genome& genome, const PrimitiveSet& set, bt::Rng& rng) {
  std::vector<std::pair<tinyxml2::XMLElement*, std::vector<nodes::ArgType>>> withArgs;
  for (const NodeRef& n : listNodes(genome.top())) {
    auto types = set.argTypes(n.element->Name());
    if (types && !types->empty()) withArgs.emplace_back(n.element, std::move(*types));
  }
  if (withArgs.empty()) return false;
  const auto& [element, types] = pick(withArgs, rng);
  set.drawArguments(*element, types, rng);
  return true;
}

}  // namespace swarmbt::gp
