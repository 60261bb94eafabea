#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <tinyxml2.h>

#include "bt/diagnostic.h"
#include "bt/random.h"
#include "nodes/arg_types.h"
#include "xml/behaviour_library.h"

namespace swarmbt::gp {

/// One primitive the GP may place: a function (control node or decorator, with children) or
/// a terminal (execution node or behaviour, a leaf).
struct Primitive {
  std::string name;                   ///< compact XML tag
  std::vector<nodes::ArgType> args;   ///< arg0, arg1, ...
  int min_children = 0;               ///< 0 for a terminal
  int max_children = 0;               ///< within the configured limit (4 in the thesis)
  bool condition = false;             ///< a condition (manifest or behaviour kind), else an action or a function

  bool terminal() const { return max_children == 0; }
};

/// Which primitives and blackboard entries the GP uses (SPEC §12: configurable; the thesis'
/// §10 run removed Recruitment, RecruiterCount and the entries vrecr, sr).
struct PrimitiveSelection {
  std::vector<std::string> functions;  ///< control nodes and decorators of the manifest
  std::vector<std::string> terminals;  ///< execution nodes and behaviours (not gp="never")
  std::vector<std::string> entries;    ///< blackboard entries arguments may name
  int max_children = 4;                ///< children of a sequence/fallback (decorators: 1)
  int line = 0;                        ///< where the selection was read (for diagnostics)
};

/// The primitive set of a run: functions, terminals, and the entries each argument type may
/// draw, made from the node manifest, the behaviour library and a selection.
class PrimitiveSet {
 public:
  /// Checks the selection against the manifest, the library and the robot blackboard; every
  /// problem goes to `out` (attributed to `file`), nullopt when there was any. The library
  /// must outlive the set.
  static std::optional<PrimitiveSet> make(const PrimitiveSelection& selection, const xml::BehaviourLibrary& library,
                                          bt::Diagnostics& out, const std::string& file = {});

  const std::vector<Primitive>& functions() const { return functions_; }
  const std::vector<Primitive>& terminals() const { return terminals_; }
  int maxChildren() const { return max_children_; }
  const xml::BehaviourLibrary& library() const { return *library_; }

  /// Entries an argument of an entry type may name (read: every entry of the value type in
  /// the set; written: those with write access).
  const std::vector<std::string>& entries(nodes::ArgType type) const;

  /// The argument types of any node the builder knows (a primitive of the manifest or a
  /// behaviour of the library, in the set or not); nullopt for an unknown name.
  std::optional<std::vector<nodes::ArgType>> argTypes(std::string_view name) const;

  /// A random value for an argument, as canonical text: integers uniform over the type's GP
  /// range, fx53 uniform over its multiples of 0.125, other reals uniform on a 0.001 grid
  /// over the GP range ([-32, 32] for f32, [-5, 5] for f5), so that canonical three-decimal
  /// text is exact; entries uniform over entries(type), written "{name}".
  std::string drawArgument(nodes::ArgType type, bt::Rng& rng) const;

  /// Sets arg0..argN of `element` to fresh random values of the given types.
  void drawArguments(tinyxml2::XMLElement& element, const std::vector<nodes::ArgType>& types, bt::Rng& rng) const;

 private:
  PrimitiveSet() = default;

  const xml::BehaviourLibrary* library_ = nullptr;
  std::vector<Primitive> functions_;
  std::vector<Primitive> terminals_;
  int max_children_ = 4;
  std::vector<std::string> scalar_read_, vector_read_, scalar_write_, vector_write_;
};

}  // namespace swarmbt::gp
