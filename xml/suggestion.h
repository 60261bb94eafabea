#pragma once
// "Did you mean ...?" for a misspelt node, behaviour, blackboard entry or tree name.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace swarmbt::xml {

/// Edits between two names, ignoring case: insertions, deletions, substitutions and swaps of
/// two neighbouring letters (optimal string alignment: "Itme" is one edit from "Item").
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate nearest to `wrong` (the first of equals), at most two edits away, one for a
/// name of 3 or 4 letters, none for a shorter one; "" if none.
/// Candidates more than two letters longer or shorter are skipped unmeasured, so a huge name
/// costs nothing.
std::string closestName(std::string_view wrong, const std::vector<std::string_view>& candidates);

/// " (did you mean NAME?)" for closestName, or "".
std::string didYouMean(std::string_view wrong, const std::vector<std::string_view>& candidates);

}  // namespace swarmbt::xml
