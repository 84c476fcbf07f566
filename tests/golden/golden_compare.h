#pragma once
// Compares a golden test's output with its expected text: byte for byte, except that on a line
// "KEY: v1 v2 ..." whose KEY matches a glob of the tolerance table, numbers may differ by that
// key's absolute tolerance (words must still match). Text, help and errors stay exact; the table
// (tests/golden/tolerances.txt) names the keys whose values come out of the simulation.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ringtoss::golden {

struct KeyTolerance {
  std::string key_glob;  // '*' any run of characters, '?' one character
  double absolute = 0.0;  // in the key's own unit
};

// Lines "GLOB TOLERANCE [# why]"; '#' starts a comment; blank lines are skipped. Throws
// std::runtime_error "SOURCE:LINE: message" for anything else.
std::vector<KeyTolerance> ParseTolerances(std::string_view text, const std::string& source);

// The first difference that the table does not allow, as "line N: why\n-expected\n+actual";
// nullopt when the texts match.
std::optional<std::string> FirstMismatch(std::string_view expected, std::string_view actual,
                                         const std::vector<KeyTolerance>& tolerances);

}  // namespace ringtoss::golden
