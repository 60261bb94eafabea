#pragma once
// The entry point for programs that use swarmbt as a library (docs/library.md): read and check
// a controller file, build its tree for a robot, or hand it to the simulator as a factory.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <tinyxml2.h>

#include "bt/diagnostic.h"
#include "bt/tree.h"
#include "xml/behaviour_library.h"
#include "xml/tree_document.h"

namespace swarmbt::xml {

/// Makes one robot's tree, its generator seeded with `seed`: the type sim::ControllerFactory
/// takes, so Controller::factory() goes straight into sim::evaluate.
using TreeFactory = std::function<std::unique_ptr<bt::Tree>(std::size_t robot, std::uint64_t seed)>;

/// The shipped behaviour library (SPEC §6) followed by `extraFiles`, loaded in order. Every
/// problem of the files goes to `out`; nullptr when there was any.
std::shared_ptr<const BehaviourLibrary> loadLibrary(const std::vector<std::string>& extraFiles, bt::Diagnostics& out);

/// A controller: a tree file read, normalised and checked against a behaviour library, ready to
/// build one executable tree per robot. Cheap to copy (the document and the library are
/// shared and never change); build() and factory() may be used from several threads at once.
class Controller {
 public:
  /// Reads and checks a tree file (compact, explicit or Groot XML; SPEC §3). Every problem goes
  /// to `out` as FILE:LINE: PATH: message; nullopt when there was any. A null `library` means
  /// the shipped one.
  static std::optional<Controller> readFile(const std::string& path, bt::Diagnostics& out,
                                            std::shared_ptr<const BehaviourLibrary> library = nullptr);
  /// The same for text in memory; `file` names it in diagnostics.
  static std::optional<Controller> readText(std::string_view text, const std::string& file, bt::Diagnostics& out,
                                            std::shared_ptr<const BehaviourLibrary> library = nullptr);
  /// The robots' exploration-phase controller, <Exploration/> (SPEC §11), of `library`.
  static std::optional<Controller> exploration(bt::Diagnostics& out,
                                               std::shared_ptr<const BehaviourLibrary> library = nullptr);

  /// One robot's executable tree: a robot blackboard (nodes/robot_blackboard.h; fill it with
  /// nodes::setInputs, or use nodes::tickRobot of nodes/robot_io.h) and a generator seeded with `seed`. Never null.
  std::unique_ptr<bt::Tree> build(std::uint64_t seed) const;
  /// build() as a factory, for sim::evaluate and sim::evaluateMany. Thread-safe.
  TreeFactory factory() const;

  const TreeDocument& document() const { return *document_; }
  const BehaviourLibrary& library() const { return *library_; }
  const std::shared_ptr<const BehaviourLibrary>& sharedLibrary() const { return library_; }

 private:
  Controller(std::shared_ptr<const TreeDocument> document, std::shared_ptr<const BehaviourLibrary> library)
      : document_(std::move(document)), library_(std::move(library)) {}
  static std::optional<Controller> checked(std::optional<TreeDocument> document,
                                           std::shared_ptr<const BehaviourLibrary> library, bt::Diagnostics& out);

  std::shared_ptr<const TreeDocument> document_;
  std::shared_ptr<const BehaviourLibrary> library_;
};

/// A factory that builds a compact element subtree (e.g. a framed GP genome handed to a
/// gp::FitnessFunction) for each robot. The element must outlive the factory, and must have
/// been checked (xml::checkElement): a tree that does not build gives null trees.
TreeFactory elementFactory(const tinyxml2::XMLElement& body, std::shared_ptr<const BehaviourLibrary> library,
                               std::string file = "genome");

}  // namespace swarmbt::xml
