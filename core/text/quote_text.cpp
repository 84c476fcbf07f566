#include "core/text/quote_text.h"

namespace ringtoss {
namespace {

// The first kMaxQuotedBytes bytes, not cut inside a UTF-8 sequence.
std::string_view Head(std::string_view word) {
  if (word.size() <= kMaxQuotedBytes) return word;
  std::size_t cut = kMaxQuotedBytes;
  while (cut > 0 && (static_cast<unsigned char>(word[cut]) & 0xC0) == 0x80) --cut;
  return word.substr(0, cut);
}

std::string Shortened(std::string_view word, std::string_view quote) {
  std::string text(quote);
  text += WithoutControlBytes(Head(word));
  if (word.size() <= kMaxQuotedBytes) {
    text += quote;
    return text;
  }
  text += "...";
  text += quote;
  text += " (";
  text += std::to_string(word.size());
  text += " bytes)";
  return text;
}

}  // namespace

std::string WithoutControlBytes(std::string_view text) {
  std::string clean(text);
  for (char& c : clean) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return clean;
}

std::string QuotedWord(std::string_view word) { return Shortened(word, "'"); }

std::string ShortWord(std::string_view word) { return Shortened(word, ""); }

}  // namespace ringtoss
