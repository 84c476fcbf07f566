#pragma once
// A word from a file or a command line, quoted for an error message: control bytes (terminal
// escapes among them) become '?', and a long word is cut to its first kMaxQuotedBytes bytes with
// its length said, so a message is one short, harmless line whatever the input held.

#include <cstddef>
#include <string>
#include <string_view>

namespace ringtoss {

inline constexpr std::size_t kMaxQuotedBytes = 80;

// 'word', or 'first 80 bytes...' (N bytes).
std::string QuotedWord(std::string_view word);
// The same without the quotes: word, or first 80 bytes... (N bytes).
std::string ShortWord(std::string_view word);

// The text with every control byte (< 0x20, 0x7f) as '?': for whole messages on their way to a
// terminal.
std::string WithoutControlBytes(std::string_view text);

}  // namespace ringtoss
