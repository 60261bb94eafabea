#pragma once
// What kind of composite a control node is, by its name: ReactiveSequence and Sequence are
// sequences, ReactiveFallback and Fallback are fallbacks (SPEC §2). The GP's structural
// operators and simplification ask this of primitives and genome elements alike.
#include <string_view>

namespace swarmbt::gp {

inline bool endsWith(std::string_view name, std::string_view kind) {
  return name.size() >= kind.size() && name.substr(name.size() - kind.size()) == kind;
}
inline bool isSequenceName(std::string_view name) { return endsWith(name, "Sequence"); }
inline bool isFallbackName(std::string_view name) { return endsWith(name, "Fallback"); }

}  // namespace swarmbt::gp
