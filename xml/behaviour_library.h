#pragma once
#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <tinyxml2.h>

#include "bt/diagnostic.h"
#include "nodes/manifest.h"

namespace swarmbt::xml {

/// Whether the GP may use a behaviour (attribute gp= in the library file).
enum class GpUse { Default, Optional, Never };

/// A behaviour or condition of SPEC §6: a named fixed subtree with typed parameters.
struct Behaviour {
  std::string name;
  nodes::NodeKind kind = nodes::NodeKind::Action;  ///< Action or Condition
  std::vector<nodes::ArgType> params;                ///< arg0, arg1, ...
  std::vector<std::string> param_descriptions;
  std::string description;
  GpUse gp = GpUse::Default;
  const tinyxml2::XMLElement* body = nullptr;  ///< the single child of its <BehaviorTree>; "$argN" placeholders
  std::string file;                            ///< where it was defined
  int line = 0;
};

/// N for a body attribute value that is exactly "$argN", the placeholder of the behaviour's
/// argument N; -1 for any other text ("$argument", "$arg", "{vvote}", ...).
int placeholderIndex(const char* text);

/// The text with a "$argN" placeholder replaced by (*args)[N]; any other text, a placeholder
/// with no such argument, or a null `args`, gives the text as written.
std::string substitutePlaceholder(const char* text, const std::vector<std::string>* args);

/// The behaviours known to a run: the shipped library (nodes/behaviours.xml) and any user
/// files loaded after it. A behaviour body may use primitives and earlier or later behaviours
/// (not itself, directly or indirectly).
class BehaviourLibrary {
 public:
  BehaviourLibrary();
  BehaviourLibrary(BehaviourLibrary&&) noexcept;
  BehaviourLibrary& operator=(BehaviourLibrary&&) noexcept;
  ~BehaviourLibrary();

  /// The shipped library alone.
  static BehaviourLibrary shipped();

  /// Adds the behaviours of a library file's text. All problems are appended to `out`
  /// (nothing is added then); returns whether it was added.
  bool load(std::string_view text, const std::string& file, bt::Diagnostics& out);
  /// The same for a file on disk.
  bool loadFile(const std::string& path, bt::Diagnostics& out);

  const Behaviour* find(std::string_view name) const;
  const std::deque<Behaviour>& all() const { return behaviours_; }

 private:
  std::vector<std::unique_ptr<tinyxml2::XMLDocument>> documents_;
  std::deque<Behaviour> behaviours_;  // a deque: pointers from find() stay valid as files are added
  std::unordered_map<std::string, const Behaviour*> index_;  // by name
};

}  // namespace swarmbt::xml
