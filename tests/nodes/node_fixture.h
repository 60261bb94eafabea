#pragma once
// Builds execution and control nodes through the manifest factories on a robot blackboard,
// resolving each argument by the type the manifest declares for it, the way the XML builder
// does (so a wrong type in the manifest shows up as a failed test).
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "bt/tree.h"
#include "nodes/manifest.h"
#include "nodes/robot_blackboard.h"

namespace swarmbt::test_support {

class RobotTree {
 public:
  explicit RobotTree(std::uint64_t seed = 1) : tree_(nodes::robotBlackboardLayout(), seed) {}

  /// Makes the node `name` with arguments as written in XML ("{vscr}", "-1", "64"); children
  /// are added with addChild.
  bt::Node& make(std::string_view name, const std::vector<std::string>& args = {}) {
    const nodes::NodeSpec* spec = nodes::findNode(name);
    if (spec == nullptr) throw std::invalid_argument("unknown node " + std::string(name));
    if (args.size() != spec->args.size()) throw std::invalid_argument("wrong arity for " + std::string(name));
    std::vector<nodes::Arg> resolved;
    for (std::size_t i = 0; i < args.size(); ++i) resolved.push_back(resolve(spec->args[i].type, args[i]));
    return spec->make(nodes::BuildContext{resolved, tree_});
  }
  /// Makes a node and sets it as the root.
  bt::Node& root(std::string_view name, const std::vector<std::string>& args = {}) {
    bt::Node& n = make(name, args);
    tree_.setRoot(n);
    return n;
  }

  bt::Status tick() { return tree_.tick(); }
  bt::Tree& tree() { return tree_; }
  bt::Blackboard& bb() { return tree_.blackboard(); }
  bt::Vec2& vec(nodes::RobotEntry e) { return tree_.blackboard().vector(e); }
  double& scalar(nodes::RobotEntry e) { return tree_.blackboard().scalar(e); }

 private:
  nodes::Arg resolve(nodes::ArgType type, const std::string& text) {
    const nodes::ArgTypeInfo& info = nodes::info(type);
    if (!info.entry) return std::stod(text);
    if (text.size() < 3 || text.front() != '{' || text.back() != '}')
      throw std::invalid_argument("expected {entry}, got " + text);
    const auto entry = tree_.blackboard().find(text.substr(1, text.size() - 2));
    if (!entry) throw std::invalid_argument("no entry " + text);
    bt::Blackboard& bb = tree_.blackboard();
    const bool vector = bb.spec(*entry).type == bt::ValueType::Vector;
    if (vector != info.vector) throw std::invalid_argument("wrong entry type " + text);
    if (info.write) {
      if (bb.spec(*entry).access != bt::Access::ReadWrite) throw std::invalid_argument("read-only " + text);
      if (vector) return bb.vectorOut(*entry);
      return bb.scalarOut(*entry);
    }
    if (vector) return bb.vectorIn(*entry);
    return bb.scalarIn(*entry);
  }

  bt::Tree tree_;
};

}  // namespace swarmbt::test_support
