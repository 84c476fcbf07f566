#include "core/text/closest_word.h"

#include <algorithm>

namespace ringtoss {

std::size_t TypoDistance(std::string_view a, std::string_view b) {
  // d[i][j]: distance between a's first i and b's first j characters; three rows suffice.
  std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      row[j] = std::min({previous[j] + 1, row[j - 1] + 1, previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) row[j] = std::min(row[j], before[j - 2] + 1);
    }
    std::swap(before, previous);
    std::swap(previous, row);
  }
  return previous[b.size()];
}

std::optional<std::string> ClosestWord(std::string_view word, const std::vector<std::string>& candidates) {
  const std::size_t near = std::max<std::size_t>(1, word.size() / 3);
  std::optional<std::string> best;
  std::size_t best_distance = near + 1;
  bool tied = false;
  for (const std::string& candidate : candidates) {
    if (candidate == word) return std::nullopt;
    // A long word cannot be near a short one: skip the table.
    const std::size_t gap = candidate.size() > word.size() ? candidate.size() - word.size() : word.size() - candidate.size();
    if (gap > near) continue;
    const std::size_t distance = TypoDistance(word, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
      tied = false;
    } else if (distance == best_distance && best && *best != candidate) {
      tied = true;
    }
  }
  // iiwa_joint_9 is as near to iiwa_joint_1 as to _2 .. _7: no guess then.
  return tied ? std::nullopt : best;
}

}  // namespace ringtoss
