#include "xml/inlined_size.h"

#include <algorithm>
#include <cstring>
#include <utility>
#include <vector>

#include "bt/limits.h"
#include "nodes/manifest.h"

namespace swarmbt::xml {

InlinedSizes::Frame InlinedSizes::scan(const tinyxml2::XMLElement& body, bool tree) {
  Frame f;
  f.body = &body;
  std::vector<std::pair<const tinyxml2::XMLElement*, int>> todo{{&body, 0}};
  while (!todo.empty()) {
    const auto [e, depth] = todo.back();
    todo.pop_back();
    ++visited_;
    const char* name = e->Name();
    if (std::strcmp(name, "SubTree") == 0 && tree) {
      const char* id = e->Attribute("ID");
      const tinyxml2::XMLElement* target = id ? trees_.find(*e, id) : nullptr;
      if (target && target->FirstChildElement()) {
        f.refs.push_back({target->FirstChildElement(), true, depth});
        continue;
      }
    } else if (!nodes::findNode(name)) {
      if (const Behaviour* b = library_.find(name)) {
        f.refs.push_back({b->body, false, depth});
        continue;
      }
    }
    // A primitive, an unknown node or a SubTree that names nothing: one node, as the builder sees it.
    f.size.nodes = std::min(f.size.nodes + 1, InlinedSize::kSaturated);
    f.size.depth = std::max(f.size.depth, depth);
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      todo.emplace_back(c, depth + 1);
  }
  return f;
}

InlinedSize InlinedSizes::of(const tinyxml2::XMLElement& body, bool tree) {
  if (const auto it = done_.find(&body); it != done_.end()) return it->second;
  std::vector<Frame> stack;
  stack.push_back(scan(body, tree));
  open_.insert(&body);
  InlinedSize result;
  while (!stack.empty()) {
    Frame& f = stack.back();
    if (f.next < f.refs.size()) {
      const Ref& r = f.refs[f.next];
      InlinedSize sub{1, 0, 0};  // a use that recurses: one node, reported by the checker
      if (const auto it = done_.find(r.body); it != done_.end()) {
        sub = it->second;
      } else if (!open_.count(r.body)) {
        const Ref copy = r;  // push_back may move the frame
        open_.insert(copy.body);
        stack.push_back(scan(*copy.body, copy.tree));
        continue;
      }
      f.size.nodes = std::min(f.size.nodes + sub.nodes, InlinedSize::kSaturated);
      f.size.depth = std::max(f.size.depth, r.depth + sub.depth);
      f.size.nesting = std::max(f.size.nesting, sub.nesting + 1);
      ++f.next;
      continue;
    }
    result = f.size;
    done_[f.body] = result;
    open_.erase(f.body);
    stack.pop_back();
  }
  return result;
}

std::optional<std::string> inlinedSizeProblem(const InlinedSize& size, const std::string& what) {
  const bt::Limits& limits = bt::limits();
  if (size.nodes > limits.max_nodes)
    return what + " has " + (size.nodes >= InlinedSize::kSaturated ? "more than 4611686018427387904" : std::to_string(size.nodes)) +
           " nodes once SubTrees and behaviours are inlined, more than the limit of " + std::to_string(limits.max_nodes) +
           " (--max-nodes raises it)";
  if (size.depth > limits.max_depth)
    return what + " is " + std::to_string(size.depth) + " nodes deep once SubTrees and behaviours are inlined, more than the limit of " +
           std::to_string(limits.max_depth) + bt::depthHint();
  if (size.nesting > limits.max_nesting)
    return what + " nests SubTrees and behaviours " + std::to_string(size.nesting) + " deep, more than the limit of " +
           std::to_string(limits.max_nesting) + " (--max-nesting raises it)";
  return std::nullopt;
}

}  // namespace swarmbt::xml
