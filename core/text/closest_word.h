#pragma once
// "Did you mean": the known word nearest to a misspelt one, by edit distance with transpositions
// (optimal string alignment: plna -> plan is one edit), when it is near enough to be a typo.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ringtoss {

// Insertions, deletions, substitutions and swaps of two neighbours, each one edit.
std::size_t TypoDistance(std::string_view a, std::string_view b);

// The candidate nearest to `word` if at most max(1, size / 3) edits away; none when two are
// equally near, or when the word is itself a candidate.
std::optional<std::string> ClosestWord(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace ringtoss
