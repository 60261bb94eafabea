#pragma once
// Controllers for the simulator tests, built from XML text like `swarmbt simulate` does.
#include <memory>
#include <string>

#include "bt/file_io.h"
#include "sim/evaluation.h"
#include "xml/behaviour_library.h"
#include "xml/builder.h"
#include "xml/tree_document.h"

namespace swarmbt::sim::testing {

/// A factory for a tree given as XML text (or read from a file of the repository).
class TreeFactory {
 public:
  static TreeFactory fromText(const std::string& text) { return TreeFactory(text); }
  static TreeFactory fromFile(const std::string& repoPath) {
    const auto text = bt::readTextFile(std::string(SWARMBT_SOURCE_DIR) + "/" + repoPath);
    return TreeFactory(text ? *text : std::string());
  }
  bool ok() const { return doc_ != nullptr; }
  const std::string& problems() const { return problems_; }
  ControllerFactory factory() const {
    auto doc = doc_;
    auto library = library_;
    return [doc, library](std::size_t, std::uint64_t seed) {
      bt::Diagnostics d;
      return xml::buildTree(*doc, *library, seed, d);
    };
  }

 private:
  explicit TreeFactory(const std::string& text)
      : library_(std::make_shared<xml::BehaviourLibrary>(xml::BehaviourLibrary::shipped())) {
    bt::Diagnostics d;
    auto doc = xml::readTreeText(text, "test", *library_, d);
    if (doc && xml::buildTree(*doc, *library_, 1, d)) doc_ = std::make_shared<xml::TreeDocument>(std::move(*doc));
    problems_ = bt::formatAll(d);
  }
  std::shared_ptr<xml::BehaviourLibrary> library_;
  std::shared_ptr<xml::TreeDocument> doc_;
  std::string problems_;
};

inline const char* kExplorationXml = R"(<BehaviorTree ID="MainTree"><Exploration/></BehaviorTree>)";
/// Straight on at full speed, no obstacle avoidance: robots ram the walls and each other.
inline const char* kRammerXml = R"(<BehaviorTree ID="MainTree"><Movcv arg0="{vvote}" arg1="0"/></BehaviorTree>)";
/// A new random direction every tick, no obstacle avoidance.
inline const char* kJitterXml =
    R"(<BehaviorTree ID="MainTree"><Movpv arg0="{vvote}" arg1="{vzero}" arg2="127"/></BehaviorTree>)";

}  // namespace swarmbt::sim::testing
