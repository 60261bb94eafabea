#include "gp/crossover.h"

namespace swarmbt::gp {
namespace {

std::size_t pickIndex(const std::vector<std::size_t>& from, bt::Rng& rng) {
  return from[static_cast<std::size_t>(rng.uniformInt(0, static_cast<std::int64_t>(from.size()) - 1))];
}

}  // namespace

Genome crossover(const Genome& first, const Genome& second, double p_inner, int max_depth, bt::Rng& rng) {
  Genome child = first;
  const std::vector<NodeRef> a = listNodes(child.top());
  std::vector<std::size_t> innerA, leavesA;
  // As DEAP's cxOnePoint: the top node is no crossover point, unless it is the whole tree.
  for (std::size_t i = a.size() > 1 ? 1 : 0; i < a.size(); ++i) (a[i].children > 0 ? innerA : leavesA).push_back(i);
  const bool wantInnerA = rng.bernoulli(p_inner);
  const NodeRef& pointA = a[pickIndex(wantInnerA && !innerA.empty() ? innerA : leavesA, rng)];

  Genome source = second;  // listNodes needs mutable elements; the parent stays untouched
  const std::vector<NodeRef> b = listNodes(source.top());
  const int budget = max_depth - pointA.depth;
  const bool wantInnerB = rng.bernoulli(p_inner);
  std::vector<std::size_t> wanted, fitting;
  for (std::size_t i = b.size() > 1 ? 1 : 0; i < b.size(); ++i) {
    if (b[i].height > budget) continue;
    fitting.push_back(i);
    if ((b[i].children > 0) == wantInnerB) wanted.push_back(i);
  }
  if (fitting.empty()) return child;  // only when `first` already breaks the limit
  const NodeRef& pointB = b[pickIndex(wanted.empty() ? fitting : wanted, rng)];
  replaceWithCopy(*pointA.element, *pointB.element);
  return child;
}

}  // namespace swarmbt::gp
