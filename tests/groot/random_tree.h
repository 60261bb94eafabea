#pragma once
// A generator of random, valid tree files in compact syntax, drawn from the node manifest and a
// behaviour library, for round-trip tests. Everything comes from one bt::Rng, so a seed gives
// the same file everywhere.
#include <cstdio>
#include <string>
#include <vector>

#include "bt/random.h"
#include "nodes/manifest.h"
#include "xml/behaviour_library.h"

namespace swarmbt::testing {

class RandomTreeFile {
 public:
  RandomTreeFile(bt::Rng& rng, const xml::BehaviourLibrary& library) : rng_(rng), library_(library) {}

  /// A whole file: sometimes an XML declaration, comments, BTCPP_format, an unknown <root>
  /// attribute; 1-3 trees, the main one not always first, SubTree references to later trees.
  std::string file() {
    std::string out;
    if (chance(0.2)) out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    if (chance(0.2)) out += comment("a comment before the root") + "\n";
    const int trees = static_cast<int>(rng_.uniformInt(1, 3));
    ids_.clear();
    for (int t = 0; t < trees; ++t) ids_.push_back(t == 0 ? "MainTree" : "Sub" + std::to_string(t));
    out += "<root main_tree_to_execute=\"MainTree\"";
    if (chance(0.3)) out += chance(0.5) ? " BTCPP_format=\"4\"" : " BTCPP_format=\"3\"";
    if (chance(0.1)) out += " project=\"test &amp; check\"";
    out += ">\n";
    // Trees in a shuffled order; tree t may reference trees t+1.. only (no recursion).
    std::vector<int> order;
    for (int t = 0; t < trees; ++t) order.push_back(t);
    for (int i = trees - 1; i > 0; --i) std::swap(order[i], order[rng_.uniformInt(0, i)]);
    for (int t : order) {
      if (chance(0.15)) out += "  " + comment("tree " + ids_[t]) + "\n";
      current_ = t;
      out += "  <BehaviorTree ID=\"" + ids_[t] + "\">\n";
      out += node(2, 0);
      out += "  </BehaviorTree>\n";
    }
    if (chance(0.1)) out += "  " + comment("the end") + "\n";
    out += "</root>\n";
    return out;
  }

 private:
  bool chance(double p) { return rng_.bernoulli(p); }

  /// A comment's text, sometimes with what XML forbids in comments ("--", a '-' at the end).
  std::string comment(const std::string& about) {
    static const std::vector<std::string> odd{" run it with --seed 3 ", " ends with a dash -", "--",
                                              "[escaped by swarmbt] &#45; &amp; lookalike", " a & b <c> "};
    return "<!--" + (chance(0.3) ? pick(odd) : " " + about + " ") + "-->";
  }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[static_cast<std::size_t>(rng_.uniformInt(0, static_cast<std::int64_t>(v.size()) - 1))];
  }

  std::string label() {
    if (!chance(0.15)) return {};
    static const std::vector<std::string> names{"step", "go &amp; see", "&lt;vote&gt;", "a &quot;quoted&quot; name", "n1"};
    return " name=\"" + pick(names) + "\"";
  }

  static std::string real(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return buf;
  }

  std::string literal(nodes::ArgType type) {
    using nodes::ArgType;
    switch (type) {
      case ArgType::I8:
      case ArgType::Angle8: return std::to_string(rng_.uniformInt(-128, 127));
      case ArgType::N100: return std::to_string(rng_.uniformInt(1, 100));
      case ArgType::Fx53: return real(static_cast<double>(rng_.uniformInt(-128, 127)) / 8.0);
      case ArgType::F32:
      case ArgType::F5: {
        const double range = type == ArgType::F5 ? 5.0 : 32.0;
        if (chance(0.15)) return std::to_string(rng_.uniformInt(-5, 5));  // a real written as an integer
        if (chance(0.2)) {  // a value that needs more than three decimals
          char buf[64];
          std::snprintf(buf, sizeof buf, "%.17g", rng_.uniform(-range, range));
          return buf;
        }
        return real(rng_.uniform(-range, range));
      }
      case ArgType::ScalarRead: return pick(std::vector<std::string>{"{sn}", "{sr}", "{sp}", "{pvote}", "{szero}", "{sscr}"});
      case ArgType::VectorRead:
        return pick(std::vector<std::string>{"{vprox}", "{vattr}", "{vrecr}", "{vhome}", "{vlift}", "{vvote}", "{vzero}", "{vscr}"});
      case ArgType::ScalarWrite: return pick(std::vector<std::string>{"{pvote}", "{sscr}"});
      case ArgType::VectorWrite: return pick(std::vector<std::string>{"{vvote}", "{vscr}"});
    }
    return "0";
  }

  std::string args(const std::vector<nodes::ArgType>& types) {
    std::string out;
    for (std::size_t i = 0; i < types.size(); ++i) out += " arg" + std::to_string(i) + "=\"" + literal(types[i]) + "\"";
    return out;
  }

  std::string node(int indent, int depth) {
    const std::string pad(2 * static_cast<std::size_t>(indent), ' ');
    std::vector<const nodes::NodeSpec*> leaves, inner;
    for (const nodes::NodeSpec& s : nodes::manifest()) (s.leaf() ? leaves : inner).push_back(&s);
    const bool leaf = depth >= 4 || chance(depth == 0 ? 0.15 : 0.45);
    if (leaf) {
      const double r = rng_.uniform();
      if (r < 0.1 && current_ + 1 < static_cast<int>(ids_.size())) {
        const int target = static_cast<int>(rng_.uniformInt(current_ + 1, static_cast<std::int64_t>(ids_.size()) - 1));
        const std::string name = chance(0.2) ? " name=\"" + ids_[target] + "\"" : label();  // name == ID
        return pad + "<SubTree ID=\"" + ids_[target] + "\"" + name + "/>\n";
      }
      if (r < 0.5) {
        const xml::Behaviour& b = library_.all()[static_cast<std::size_t>(
            rng_.uniformInt(0, static_cast<std::int64_t>(library_.all().size()) - 1))];
        return pad + "<" + b.name + label() + args(b.params) + "/>\n";
      }
      const nodes::NodeSpec& s = *pick(leaves);
      std::vector<nodes::ArgType> types;
      for (const auto& a : s.args) types.push_back(a.type);
      return pad + "<" + std::string(s.name) + label() + args(types) + "/>\n";
    }
    const nodes::NodeSpec& s = *pick(inner);
    std::vector<nodes::ArgType> types;
    for (const auto& a : s.args) types.push_back(a.type);
    // Repeat is sometimes written Repeati, as BehaviorTree.CPP names it.
    const std::string tag = s.name == "Repeat" && chance(0.3) ? "Repeati" : std::string(s.name);
    std::string out = pad + "<" + tag + label() + args(types) + ">\n";
    const int children = s.max_children == 1 ? 1 : static_cast<int>(rng_.uniformInt(1, 4));
    for (int c = 0; c < children; ++c) {
      if (chance(0.05)) out += pad + "  " + comment("child " + std::to_string(c)) + "\n";
      out += node(indent + 1, depth + 1);
    }
    out += pad + "</" + tag + ">\n";
    return out;
  }

  bt::Rng& rng_;
  const xml::BehaviourLibrary& library_;
  std::vector<std::string> ids_;
  int current_ = 0;
};

}  // namespace swarmbt::testing
