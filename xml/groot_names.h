#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <tinyxml2.h>

#include "xml/behaviour_library.h"

namespace swarmbt::xml {

/// Which editor a file is written for (SPEC §14).
enum class GrootVersion { Groot1 = 1, Groot2 = 2 };

/// How `swarmbt groot` shows behaviours: one node each, one <BehaviorTree> each (referenced by
/// <SubTree>), or expanded into primitive nodes.
enum class BehaviourView { Leaf, Subtree, Inline };

std::string_view toString(BehaviourView view);  // "leaf", "subtree", "inline"
std::optional<BehaviourView> behaviourViewFromString(std::string_view text);

/// A behaviour with its arguments, as canonical literal text ("2.500", "-3").
struct BehaviourCall {
  const Behaviour* behaviour = nullptr;
  std::vector<std::string> args;
};

/// The tree ID that shows a behaviour call in subtree view: the behaviour's name, then for
/// each argument "_" and its canonical text with '-' written 'm' and '.' written '_':
/// Exploration, Attraction_2_500, NeighbourCount_m1_500_2_000, Porter_0_125.
/// A real always has a '.', an integer never, so the parameter types make it decodable.
std::string behaviourTreeId(const BehaviourCall& call);

/// The calls an ID can stand for (usually one; several only if behaviour names are prefixes of
/// each other). A trailing "__N" (N digits), which `swarmbt groot` adds when the plain ID is
/// taken by a tree of the input, is ignored. Arguments are checked against their types (range,
/// step, integer); an ID whose arguments are not legal stands for nothing.
std::vector<BehaviourCall> parseBehaviourTreeId(std::string_view id, const BehaviourLibrary& library);

/// Whether `tree` (a <BehaviorTree> of a checked compact document) is the subtree view of
/// `call`: its body, expanded through behaviours and SubTrees, is exactly the call's expansion
/// (canonical text compared).
bool showsBehaviour(const tinyxml2::XMLElement& tree, const BehaviourCall& call, const BehaviourLibrary& library);

/// What the first comment of a `swarmbt groot` file records, so that `swarmbt compact` restores
/// the source exactly: the view of behaviours, and the <root>'s BTCPP_format in the source
/// (which the Groot forms change: Groot 1 files have none, Groot 2 files have "4").
struct GrootHeader {
  GrootVersion version = GrootVersion::Groot1;
  BehaviourView behaviours = BehaviourView::Leaf;
  std::optional<std::string> source_format;  ///< "3" or "4"; nullopt: the source had none
};

/// The comment's text (without <!-- -->), one line:
///  " Written by swarmbt groot for Groot 2 (behaviours: leaf; source BTCPP_format: none).
///    Convert back with: swarmbt compact FILE "
std::string grootHeaderText(const GrootHeader& header);
/// The header a comment's text holds; nullopt if it is not one.
std::optional<GrootHeader> parseGrootHeader(std::string_view comment);

/// XML forbids "--" inside a comment and a '-' at its end, which tinyxml2 (and so swarmbt) lets
/// through. A comment's text that has them is written prefixed with kEscapedComment, '&' as
/// "&amp;" and each offending '-' as "&#45;"; unescapeComment gives the text back.
inline constexpr std::string_view kEscapedComment = "[escaped by swarmbt]";
std::string escapeComment(std::string_view text);
/// The original text of a comment written by escapeComment (other comments unchanged).
std::string unescapeComment(std::string_view text);

/// Canonical text of an argument value for a type (as `swarmbt fmt` writes it): literals
/// re-formatted, {entries} kept; anything unparsable is returned unchanged.
std::string canonicalArgText(std::string_view text, const nodes::ArgType* type);

}  // namespace swarmbt::xml
