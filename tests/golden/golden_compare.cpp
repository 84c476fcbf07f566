#include "golden_compare.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace ringtoss::golden {
namespace {

std::vector<std::string_view> SplitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    lines.push_back(text.substr(0, end));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

std::vector<std::string_view> SplitWords(std::string_view text) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && text[i] == ' ') ++i;
    const std::size_t start = i;
    while (i < text.size() && text[i] != ' ') ++i;
    if (i > start) words.push_back(text.substr(start, i - start));
  }
  return words;
}

bool GlobMatch(std::string_view glob, std::string_view text) {
  if (glob.empty()) return text.empty();
  if (glob[0] == '*') {
    for (std::size_t skip = 0; skip <= text.size(); ++skip) {
      if (GlobMatch(glob.substr(1), text.substr(skip))) return true;
    }
    return false;
  }
  return !text.empty() && (glob[0] == '?' || glob[0] == text[0]) && GlobMatch(glob.substr(1), text.substr(1));
}

std::optional<double> Number(std::string_view word) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (error != std::errc() || end != word.data() + word.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::string Text(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// "KEY: rest" with a key of letters, digits, '_', '.', '-'; nullopt for other lines.
std::optional<std::string_view> KeyOf(std::string_view line) {
  const std::size_t colon = line.find(": ");
  if (colon == 0 || colon == std::string_view::npos) return std::nullopt;
  for (const char c : line.substr(0, colon)) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '.' || c == '-';
    if (!ok) return std::nullopt;
  }
  return line.substr(0, colon);
}

const KeyTolerance* ToleranceOf(std::string_view key, const std::vector<KeyTolerance>& tolerances) {
  for (const KeyTolerance& t : tolerances) {
    if (GlobMatch(t.key_glob, key)) return &t;
  }
  return nullptr;
}

// Why two different lines do not match under the table; empty when they do.
std::string LineMismatch(std::string_view expected, std::string_view actual,
                         const std::vector<KeyTolerance>& tolerances) {
  const std::optional<std::string_view> key = KeyOf(expected);
  if (!key || KeyOf(actual) != key) return "text differs";
  const KeyTolerance* tolerance = ToleranceOf(*key, tolerances);
  if (!tolerance) return "key " + std::string(*key) + " is compared exactly (not in the tolerance table)";
  const std::vector<std::string_view> want = SplitWords(expected.substr(key->size() + 2));
  const std::vector<std::string_view> got = SplitWords(actual.substr(key->size() + 2));
  if (want.size() != got.size()) return "a different number of words";
  for (std::size_t i = 0; i < want.size(); ++i) {
    if (want[i] == got[i]) continue;
    const std::optional<double> a = Number(want[i]), b = Number(got[i]);
    if (!a || !b) return "word " + std::to_string(i + 1) + " differs";
    // The relative slack absorbs the decimal-to-binary rounding of both texts.
    if (!(std::abs(*a - *b) <= tolerance->absolute * (1.0 + 1e-9))) {
      return "word " + std::to_string(i + 1) + " differs by more than the tolerance " + Text(tolerance->absolute) +
             " of " + tolerance->key_glob;
    }
  }
  return "";
}

}  // namespace

std::vector<KeyTolerance> ParseTolerances(std::string_view text, const std::string& source) {
  std::vector<KeyTolerance> tolerances;
  const std::vector<std::string_view> lines = SplitLines(text);
  for (std::size_t n = 0; n < lines.size(); ++n) {
    std::string_view line = lines[n];
    line = line.substr(0, line.find('#'));
    const std::vector<std::string_view> words = SplitWords(line);
    if (words.empty()) continue;
    const std::string where = source + ":" + std::to_string(n + 1) + ": ";
    if (words.size() != 2) throw std::runtime_error(where + "expected \"KEY_GLOB TOLERANCE [# why]\"");
    const std::optional<double> absolute = Number(words[1]);
    if (!absolute || *absolute < 0.0) {
      throw std::runtime_error(where + "tolerance must be a number >= 0, got " + std::string(words[1]));
    }
    tolerances.push_back({std::string(words[0]), *absolute});
  }
  return tolerances;
}

std::optional<std::string> FirstMismatch(std::string_view expected, std::string_view actual,
                                         const std::vector<KeyTolerance>& tolerances) {
  if (expected == actual) return std::nullopt;
  const std::vector<std::string_view> want = SplitLines(expected), got = SplitLines(actual);
  const bool final_newlines_differ = expected.ends_with('\n') != actual.ends_with('\n');
  for (std::size_t n = 0; n < want.size() || n < got.size(); ++n) {
    const std::string_view a = n < want.size() ? want[n] : "", b = n < got.size() ? got[n] : "";
    if (n >= want.size() || n >= got.size()) {
      return "line " + std::to_string(n + 1) + ": " + (n >= want.size() ? "extra line" : "missing line") + "\n-" +
             std::string(a) + "\n+" + std::string(b);
    }
    if (a == b) continue;
    const std::string why = LineMismatch(a, b, tolerances);
    if (!why.empty()) return "line " + std::to_string(n + 1) + ": " + why + "\n-" + std::string(a) + "\n+" + std::string(b);
  }
  if (final_newlines_differ) return std::string("the final newline differs");
  return std::nullopt;
}

}  // namespace ringtoss::golden
