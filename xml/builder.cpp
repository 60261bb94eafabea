#include "xml/builder.h"

#include <algorithm>
#include <cstring>
#include <string_view>

#include "bt/limits.h"
#include "nodes/robot_blackboard.h"
#include "xml/element_path.h"
#include "xml/inlined_size.h"
#include "xml/suggestion.h"
#include "xml/tree_index.h"
#include "xml/values.h"

namespace swarmbt::xml {
namespace {

using tinyxml2::XMLElement;
using nodes::ArgType;

std::string argName(std::size_t i) { return "arg" + std::to_string(i); }

/// Parses "argN" to N; -1 if the attribute is not of that form.
int argIndex(const char* attribute) {
  if (std::strncmp(attribute, "arg", 3) != 0 || attribute[3] == '\0') return -1;
  int n = 0;
  for (const char* p = attribute + 3; *p; ++p) {
    if (*p < '0' || *p > '9' || n > 1000) return -1;
    n = n * 10 + (*p - '0');
  }
  return n;
}

/// A representative literal of a parameter type, used to check a behaviour body on its own.
const char* sampleText(ArgType type) {
  switch (type) {
    case ArgType::N100: return "1";
    case ArgType::I8:
    case ArgType::Angle8: return "0";
    default: return "0.000";
  }
}

/// One behaviour being expanded: its definition and the argument texts of the call.
struct Call {
  const Behaviour* behaviour;
  std::vector<std::string> args;
};

/// Walks a compact element tree, checking every rule and, when `tree` is set, building it.
class Builder {
 public:
  Builder(const BehaviourLibrary& library, bt::Tree* tree, bt::Blackboard& blackboard, std::string file,
          bt::DiagnosticCap& out, bool followSubtrees, TreeIndex* trees = nullptr)
      : library_(library), tree_(tree), blackboard_(blackboard), file_(std::move(file)), out_(out),
        followSubtrees_(followSubtrees), trees_(trees ? *trees : ownTrees_) {}

  /// Checks a behaviour body on its own, with sample values for its parameters.
  void checkBody(const Behaviour& b) {
    Call call{&b, {}};
    for (ArgType t : b.params) call.args.emplace_back(sampleText(t));
    calls_.push_back(std::move(call));
    visit(*b.body);
    calls_.pop_back();
  }

  bt::Node* visit(const XMLElement& e);
  bool ok() const { return errors_ == 0; }

 private:
  /// Whether a node may be visited: a work limit (bt/limits.h) on the nodes once inlined and
  /// their depth. Over a limit, one diagnostic and nothing more is visited.
  bool withinLimits(const XMLElement& e) {
    if (stopped_) return false;
    const bt::Limits& limits = bt::limits();
    std::string problem;
    if (++nodes_ > limits.max_nodes)
      problem = "more than " + std::to_string(limits.max_nodes) +
                " nodes once SubTrees and behaviours are inlined (--max-nodes raises the limit)";
    else if (depth_ > limits.max_depth)
      problem = "nodes nested more than " + std::to_string(limits.max_depth) +
                " deep once SubTrees and behaviours are inlined" + bt::depthHint();
    if (problem.empty()) return true;
    error(e, problem);
    stopped_ = true;
    return false;
  }
  /// The same for SubTrees and behaviours inside each other.
  bool nestingWithinLimits(const XMLElement& e) {
    if (stopped_) return false;
    const int most = bt::limits().max_nesting;
    if (static_cast<int>(calls_.size() + subtrees_.size()) < most) return true;
    error(e, "SubTrees and behaviours nested more than " + std::to_string(most) +
                 " deep (--max-nesting raises the limit)");
    stopped_ = true;
    return false;
  }

  void error(const XMLElement& e, const std::string& message) {
    ++errors_;
    if (out_.full()) {  // counted, not built: a path costs a walk over the siblings
      out_.drop();
      return;
    }
    // Inside a behaviour called from the user's file, point at the call.
    const XMLElement& at = caller_ ? *caller_ : e;
    std::string prefix;
    if (caller_)
      for (const Call& c : calls_) prefix += "in behaviour " + c.behaviour->name + ": ";
    out_.add({caller_ ? file_ : fileOf(e), at.GetLineNum(), elementPath(at), prefix + message});
  }
  std::string fileOf(const XMLElement& e) const {
    for (const Call& c : calls_)
      if (c.behaviour->body->GetDocument() == e.GetDocument()) return c.behaviour->file;
    return file_;
  }

  /// The text of an argument with "$argN" placeholders replaced; nullopt after an error.
  std::optional<std::string> argText(const XMLElement& e, const char* attribute) {
    std::string text = e.Attribute(attribute);
    if (text.size() > 1 && text[0] == '$') {
      const int k = placeholderIndex(text.c_str());
      if (calls_.empty() || k < 0 || static_cast<std::size_t>(k) >= calls_.back().args.size()) {
        error(e, std::string(attribute) + ": placeholder \"" + bt::quoted(text) + "\" names no parameter of the behaviour");
        return std::nullopt;
      }
      text = calls_.back().args[static_cast<std::size_t>(k)];
    }
    return text;
  }

  /// Checks the attributes of a node with `count` arguments: arg0..arg(count-1) present,
  /// nothing else but name. Returns false after reporting.
  bool checkAttributes(const XMLElement& e, std::size_t count, std::string_view what) {
    bool good = true;
    for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
      const char* name = a->Name();
      if (std::strcmp(name, "name") == 0) continue;
      const int k = argIndex(name);
      if (k < 0) {
        error(e, "unknown attribute " + bt::quoted(name) + " (" + std::string(what) + " takes " + argList(count) + ")");
        good = false;
      } else if (static_cast<std::size_t>(k) >= count) {
        error(e, "unexpected attribute " + bt::quoted(name) + ": " + std::string(what) + " takes " + argList(count));
        good = false;
      }
    }
    for (std::size_t i = 0; i < count; ++i)
      if (!e.Attribute(argName(i).c_str())) {
        error(e, "missing " + argName(i) + ": " + std::string(what) + " takes " + argList(count));
        good = false;
      }
    return good;
  }
  static std::string argList(std::size_t count) {
    if (count == 0) return "no arguments";
    if (count == 1) return "1 argument (arg0)";
    return std::to_string(count) + " arguments (arg0.." + argName(count - 1) + ")";
  }

  /// Resolves one argument against its type; nullopt after reporting.
  std::optional<nodes::Arg> resolve(const XMLElement& e, std::size_t index, ArgType type);

  bt::Node* visitPrimitive(const XMLElement& e, const nodes::NodeSpec& spec);
  bt::Node* visitBehaviour(const XMLElement& e, const Behaviour& b);
  bt::Node* visitSubTree(const XMLElement& e);
  bool checkChildren(const XMLElement& e, int min, int max, std::string_view what);

  const BehaviourLibrary& library_;
  bt::Tree* tree_;
  bt::Blackboard& blackboard_;
  std::string file_;
  bt::DiagnosticCap& out_;
  bool followSubtrees_;
  int errors_ = 0;
  bool stopped_ = false;
  std::uint64_t nodes_ = 0;
  int depth_ = 0;
  TreeIndex ownTrees_;
  TreeIndex& trees_;  // shared by the checks of all trees of a file: one index, not one per tree
  std::vector<Call> calls_;
  std::vector<std::string> subtrees_;
  const XMLElement* caller_ = nullptr;
};

std::optional<nodes::Arg> Builder::resolve(const XMLElement& e, std::size_t index, ArgType type) {
  const std::string attr = argName(index);
  const auto text = argText(e, attr.c_str());
  if (!text) return std::nullopt;
  const nodes::ArgTypeInfo& t = nodes::info(type);
  std::string why;
  const auto parsed = parseArgText(*text, &why);
  const std::string got = ", got \"" + bt::quoted(*text) + "\"";
  if (t.entry) {
    const char* kind = t.vector ? "vector" : "scalar";
    const auto* ref = parsed ? std::get_if<EntryRef>(&*parsed) : nullptr;
    if (!ref) {
      error(e, attr + " must be a blackboard " + kind + " entry such as " + (t.vector ? "{vvote}" : "{pvote}") + got);
      return std::nullopt;
    }
    const auto entry = blackboard_.find(ref->name);
    if (!entry) {
      std::vector<std::string_view> known;
      for (const bt::EntrySpec& s : blackboard_.schema()) known.push_back(s.name);
      error(e, attr + ": unknown blackboard entry {" + bt::quoted(ref->name) + "}" + didYouMean(ref->name, known));
      return std::nullopt;
    }
    const bt::EntrySpec& spec = blackboard_.spec(*entry);
    const bool isVector = spec.type == bt::ValueType::Vector;
    if (isVector != t.vector) {
      error(e, attr + " must be a " + kind + " entry, but {" + bt::quoted(ref->name) + "} is a " + (isVector ? "vector" : "scalar"));
      return std::nullopt;
    }
    if (t.write && spec.access != bt::Access::ReadWrite) {
      error(e, attr + " is written, but {" + bt::quoted(ref->name) + "} is read-only");
      return std::nullopt;
    }
    if (t.write) {
      if (t.vector) return nodes::Arg{blackboard_.vectorOut(*entry)};
      return nodes::Arg{blackboard_.scalarOut(*entry)};
    }
    if (t.vector) return nodes::Arg{blackboard_.vectorIn(*entry)};
    return nodes::Arg{blackboard_.scalarIn(*entry)};
  }
  const auto* number = parsed ? std::get_if<double>(&*parsed) : nullptr;
  const bool integerOk = !t.integer || isIntegerText(*text);
  if (!number || !integerOk) {
    std::string expected;
    if (t.integer)
      expected = "an integer in " + formatInteger(t.min) + ".." + formatInteger(t.max);
    else if (type == ArgType::Fx53)
      expected = "a 5.3 fixed-point number (a multiple of 0.125 in -16.000..15.875)";
    else
      expected = "a real number";
    error(e, attr + " must be " + expected + got);
    return std::nullopt;
  }
  if (const auto problem = nodes::checkLiteral(type, *number)) {
    error(e, attr + " must be " + problem->expected + got + (problem->hint.empty() ? "" : "; " + problem->hint));
    return std::nullopt;
  }
  return nodes::Arg{*number};
}

bool Builder::checkChildren(const XMLElement& e, int min, int max, std::string_view what) {
  int n = 0;
  for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) ++n;
  if (max == 0 && n > 0) {
    error(e, std::string(what) + " takes no children, has " + std::to_string(n));
    return false;
  }
  if (min == 1 && max == 1 && n != 1) {
    error(e, std::string(what) + " is a decorator and must have exactly one child, has " + std::to_string(n));
    return false;
  }
  if (n < min) {
    error(e, std::string(what) + " is a control node and must have at least one child");
    return false;
  }
  return true;
}

bt::Node* Builder::visitPrimitive(const XMLElement& e, const nodes::NodeSpec& spec) {
  if (!withinLimits(e)) return nullptr;
  const std::string what(spec.name);
  bool good = checkChildren(e, spec.min_children, spec.max_children, what);
  good = checkAttributes(e, spec.args.size(), what) && good;
  std::vector<nodes::Arg> args;
  for (std::size_t i = 0; i < spec.args.size(); ++i) {
      if (!e.Attribute(argName(i).c_str())) continue;  // reported above
      auto arg = resolve(e, i, spec.args[i].type);
      if (!arg) {
        good = false;
        continue;
      }
      args.push_back(*arg);
    }
  std::vector<bt::Node*> children;
  ++depth_;
  for (const XMLElement* c = e.FirstChildElement(); c && !stopped_; c = c->NextSiblingElement())
    children.push_back(visit(*c));
  --depth_;
  if (!good || !tree_ || !ok()) return nullptr;
  bt::Node& node = spec.make(nodes::BuildContext{args, *tree_});
  node.reserveChildren(children.size());
  for (bt::Node* c : children) node.addChild(c);
  return &node;
}

bt::Node* Builder::visitBehaviour(const XMLElement& e, const Behaviour& b) {
  if (!nestingWithinLimits(e)) return nullptr;
  for (const Call& c : calls_)
    if (c.behaviour == &b) {
      std::string chain;
      for (const Call& d : calls_) chain += bt::quoted(d.behaviour->name) + " -> ";
      error(e, "behaviour " + bt::quoted(b.name) + " uses itself (" + chain + bt::quoted(b.name) + ")");
      return nullptr;
    }
  bool good = checkChildren(e, 0, 0, "behaviour " + bt::quoted(b.name));
  good = checkAttributes(e, b.params.size(), bt::quoted(b.name)) && good;
  Call call{&b, {}};
  for (std::size_t i = 0; i < b.params.size(); ++i) {
      if (!e.Attribute(argName(i).c_str())) continue;  // reported above
      if (!resolve(e, i, b.params[i])) {
        good = false;
        continue;
      }
      call.args.push_back(*argText(e, argName(i).c_str()));
    }
  if (!good) return nullptr;
  const bool outermost = caller_ == nullptr && calls_.empty();
  if (outermost) caller_ = &e;
  calls_.push_back(std::move(call));
  bt::Node* node = visit(*b.body);
  calls_.pop_back();
  if (outermost) caller_ = nullptr;
  return node;
}

bt::Node* Builder::visitSubTree(const XMLElement& e) {
  if (!calls_.empty()) {
    // A body lives in the library file, where a SubTree would name another behaviour (and one
    // naming its own behaviour would recurse for ever in expandDocument).
    error(e, "a behaviour body cannot hold a SubTree: use the behaviour by its name");
    return nullptr;
  }
  const char* id = e.Attribute("ID");
  if (!id) {
    error(e, "SubTree needs an ID naming a BehaviorTree of this file");
    return nullptr;
  }
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next())
    if (std::strcmp(a->Name(), "ID") != 0 && std::strcmp(a->Name(), "name") != 0) {
      error(e, "unknown attribute " + bt::quoted(a->Name()) + " on SubTree (port remapping is not supported; every tree shares the robot's blackboard)");
      return nullptr;
    }
  if (e.FirstChildElement()) {
    error(e, "SubTree takes no children");
    return nullptr;
  }
  const XMLElement* target = trees_.find(e, id);
  if (!target) {
    error(e, "SubTree names no tree: \"" + bt::quoted(id) + "\"");
    return nullptr;
  }
  if (!followSubtrees_) return nullptr;
  if (!nestingWithinLimits(e)) return nullptr;
  if (std::find(subtrees_.begin(), subtrees_.end(), id) != subtrees_.end()) {
    std::string chain;
    for (const auto& s : subtrees_) chain += bt::quoted(s) + " -> ";
    error(e, "SubTree " + bt::quoted(id) + " recurses (" + chain + bt::quoted(id) + ")");
    return nullptr;
  }
  const XMLElement* body = target->FirstChildElement();
  if (!body) return nullptr;  // reported where the tree is read
  subtrees_.emplace_back(id);
  bt::Node* node = visit(*body);
  subtrees_.pop_back();
  return node;
}

bt::Node* Builder::visit(const XMLElement& e) {
  const std::string_view name = e.Name();
  if (name == "SubTree") return visitSubTree(e);
  if (const nodes::NodeSpec* spec = nodes::findNode(name)) return visitPrimitive(e, *spec);
  if (const Behaviour* b = library_.find(name)) return visitBehaviour(e, *b);
  if (name == "Parallel" || name == "ParallelAll") {
    error(e, "Parallel nodes are not supported (SPEC §2)");
    return nullptr;
  }
  if (!withinLimits(e)) return nullptr;
  std::string message;
  if (!out_.full()) message = "unknown node <" + bt::quoted(name) + ">";  // else only counted
  if (!message.empty()) {
    std::vector<std::string_view> known;
    for (const auto& n : nodes::manifest()) known.push_back(n.name);
    for (const auto& b : library_.all()) known.push_back(b.name);
    message += didYouMean(name, known);
  }
  error(e, message);
  ++depth_;
  for (const XMLElement* c = e.FirstChildElement(); c && !stopped_; c = c->NextSiblingElement()) visit(*c);
  --depth_;
  return nullptr;
}

bt::Blackboard& checkingBlackboard() {
  thread_local bt::Blackboard blackboard(nodes::robotBlackboardSchema());
  return blackboard;
}

}  // namespace

std::unique_ptr<bt::Tree> buildTree(const XMLElement& body, const BehaviourLibrary& library, std::uint64_t seed,
                                    bt::Diagnostics& out, const std::string& file) {
  // The arena's first block holds the whole tree: about 96 bytes a node (the node, its place
  // in its parent's child list, the arena's alignment) and the blackboard's values.
  const std::uint64_t nodes = InlinedSizes(library).ofTree(body).nodes;
  const std::size_t arenaBytes = 256 + 96 * static_cast<std::size_t>(std::min<std::uint64_t>(nodes, 1u << 16));
  auto tree = std::make_unique<bt::Tree>(nodes::robotBlackboardLayout(), seed, arenaBytes);
  bt::DiagnosticCap cap(out);
  Builder builder(library, tree.get(), tree->blackboard(), file, cap, true);
  bt::Node* root = builder.visit(body);
  cap.finish(file);
  if (!builder.ok() || !root) return nullptr;
  tree->setRoot(*root);
  return tree;
}

std::unique_ptr<bt::Tree> buildTree(const TreeDocument& document, const BehaviourLibrary& library,
                                    std::uint64_t seed, bt::Diagnostics& out) {
  const XMLElement* body = document.mainBody();
  if (!body) {
    out.push_back({document.file(), 0, "", "the main tree has no node"});
    return nullptr;
  }
  return buildTree(*body, library, seed, out, document.file());
}

bool checkElement(const XMLElement& body, const BehaviourLibrary& library, bt::Diagnostics& out,
                  const std::string& file) {
  bt::DiagnosticCap cap(out);
  const bool ok = checkElement(body, library, cap, file);
  cap.finish(file);
  return ok;
}

bool checkElement(const XMLElement& body, const BehaviourLibrary& library, bt::DiagnosticCap& out,
                  const std::string& file, TreeIndex* trees) {
  Builder builder(library, nullptr, checkingBlackboard(), file, out, false, trees);
  builder.visit(body);
  return builder.ok();
}

bool checkBehaviourBody(const Behaviour& behaviour, const BehaviourLibrary& library, bt::DiagnosticCap& out) {
  Builder builder(library, nullptr, checkingBlackboard(), behaviour.file, out, false);
  builder.checkBody(behaviour);
  return builder.ok();
}

namespace {
// Recursion depth: the tree's inlined depth plus its nesting, both within bt::limits() for any
// tree readTreeText accepted (and any GP genome).
void stats(const XMLElement& e, int depth, TreeStats& s, std::vector<std::string>& subtrees, TreeIndex& trees) {
  if (std::strcmp(e.Name(), "SubTree") == 0) {
    const char* id = e.Attribute("ID");
    const XMLElement* t = id ? trees.find(e, id) : nullptr;
    if (t && t->FirstChildElement() && std::find(subtrees.begin(), subtrees.end(), id) == subtrees.end()) {
      subtrees.emplace_back(id);
      stats(*t->FirstChildElement(), depth, s, subtrees, trees);
      subtrees.pop_back();
      return;
    }
  }
  ++s.nodes;
  s.depth = std::max(s.depth, depth);
  for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) stats(*c, depth + 1, s, subtrees, trees);
}
}  // namespace

TreeStats treeStats(const XMLElement& body) {
  TreeStats s;
  std::vector<std::string> subtrees;
  TreeIndex trees;
  stats(body, 0, s, subtrees, trees);
  return s;
}

}  // namespace swarmbt::xml
