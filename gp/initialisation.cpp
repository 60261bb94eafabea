#include "gp/initialisation.h"

#include <algorithm>
#include <set>
#include <string>

namespace swarmbt::gp {
namespace {

template <class T>
const T& pick(const std::vector<T>& items, bt::Rng& rng) {
  return items[static_cast<std::size_t>(rng.uniformInt(0, static_cast<std::int64_t>(items.size()) - 1))];
}

}  // namespace

tinyxml2::XMLElement* appendRandomTree(const PrimitiveSet& set, int depth, GenMethod method, tinyxml2::XMLNode& parent,
                                       bt::Rng& rng) {
  const Primitive* p = nullptr;
  if (depth <= 0 || set.functions().empty()) {
    p = &pick(set.terminals(), rng);
  } else if (method == GenMethod::Full) {
    p = &pick(set.functions(), rng);
  } else {
    const std::size_t f = set.functions().size(), t = set.terminals().size();
    const auto i = static_cast<std::size_t>(rng.uniformInt(0, static_cast<std::int64_t>(f + t) - 1));
    p = i < f ? &set.functions()[i] : &set.terminals()[i - f];
  }
  tinyxml2::XMLElement* e = parent.GetDocument()->NewElement(p->name.c_str());
  parent.InsertEndChild(e);
  set.drawArguments(*e, p->args, rng);
  if (!p->terminal()) {
    const auto n = rng.uniformInt(p->min_children, p->max_children);
    for (std::int64_t i = 0; i < n; ++i) appendRandomTree(set, depth - 1, method, *e, rng);
  }
  return e;
}

Genome randomGenome(const PrimitiveSet& set, int depth, GenMethod method, bt::Rng& rng) {
  Genome g;
  tinyxml2::XMLDocument& doc = g.document();
  doc.DeleteChildren();
  appendRandomTree(set, depth, method, doc, rng);
  return g;
}

std::vector<Genome> rampedHalfAndHalf(const PrimitiveSet& set, int count, int depth_min, int depth_max, bt::Rng& rng) {
  std::vector<Genome> out;
  std::set<std::string> seen;
  const int depths = std::max(1, depth_max - depth_min + 1);
  for (int i = 0; i < count; ++i) {
    const int depth = depth_min + i % depths;
    const GenMethod method = (i / depths) % 2 == 0 ? GenMethod::Full : GenMethod::Grow;
    Genome g = randomGenome(set, depth, method, rng);
    for (int attempt = 0; attempt < 20 && seen.count(g.text(set.library())); ++attempt)
      g = randomGenome(set, depth, method, rng);
    seen.insert(g.text(set.library()));
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace swarmbt::gp
