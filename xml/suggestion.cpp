#include "xml/suggestion.h"

#include <algorithm>
#include <cctype>

namespace swarmbt::xml {
namespace {

bool sameLetter(char a, char b) {
  return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
}

}  // namespace

std::size_t editDistance(std::string_view a, std::string_view b) {
  // Three rows of the table: two back for the swap of neighbours.
  std::vector<std::size_t> before(b.size() + 1), last(b.size() + 1), row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) last[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const bool same = sameLetter(a[i - 1], b[j - 1]);
      row[j] = std::min({last[j] + 1, row[j - 1] + 1, last[j - 1] + (same ? 0 : 1)});
      if (i > 1 && j > 1 && sameLetter(a[i - 1], b[j - 2]) && sameLetter(a[i - 2], b[j - 1]))
        row[j] = std::min(row[j], before[j - 2] + 1);
    }
    std::swap(before, last);
    std::swap(last, row);
  }
  return last[b.size()];
}

std::string closestName(std::string_view wrong, const std::vector<std::string_view>& candidates) {
  // A short name is near too many others: none for 1 or 2 letters, one edit up to 4 letters.
  const std::size_t kMostEdits = wrong.size() <= 2 ? 0 : wrong.size() <= 4 ? 1 : 2;
  if (kMostEdits == 0) return "";
  std::string best;
  std::size_t bestDistance = kMostEdits + 1;
  for (const std::string_view c : candidates) {
    const std::size_t gap = wrong.size() > c.size() ? wrong.size() - c.size() : c.size() - wrong.size();
    if (gap > kMostEdits) continue;
    if (const std::size_t d = editDistance(wrong, c); d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

std::string didYouMean(std::string_view wrong, const std::vector<std::string_view>& candidates) {
  const std::string best = closestName(wrong, candidates);
  return best.empty() ? "" : " (did you mean " + best + "?)";
}

}  // namespace swarmbt::xml
