#include "shell/tokenizer.h"

#include "core/errors.h"

namespace ringtoss::shell {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

}  // namespace

Tokenized TokenizeLenient(std::string_view line) {
  Tokenized result;
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && IsSpace(line[i])) ++i;
    if (i >= n) break;
    if (line[i] == '#') {
      i = n;
      break;
    }
    Word word;
    word.begin = i;
    bool in_word = true;
    while (i < n && in_word) {
      const char c = line[i];
      if (IsSpace(c)) {
        in_word = false;
      } else if (c == '"' || c == '\'') {
        const char quote = c;
        ++i;
        bool closed = false;
        while (i < n) {
          if (line[i] == quote) {
            closed = true;
            ++i;
            break;
          }
          if (quote == '"' && line[i] == '\\' && i + 1 < n) ++i;
          word.text += line[i++];
        }
        if (!closed) {
          result.open_quote = true;
          result.quote = quote;
        }
      } else if (c == '\\' && i + 1 < n) {
        word.text += line[i + 1];
        i += 2;
      } else {
        word.text += c;
        ++i;
      }
    }
    word.end = i;
    result.words.push_back(std::move(word));
  }
  result.trailing_space = !line.empty() && IsSpace(line.back()) && !result.open_quote;
  return result;
}

std::vector<std::string> Tokenize(std::string_view line) {
  for (const char c : line) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t' && c != '\r' && c != '\n') || u == 0x7f) {
      throw InputError("control character in command (byte " + std::to_string(u) + ")");
    }
  }
  Tokenized tokens = TokenizeLenient(line);
  if (tokens.open_quote) {
    throw InputError(std::string("unterminated ") + (tokens.quote == '"' ? "double" : "single") + " quote");
  }
  std::vector<std::string> words;
  words.reserve(tokens.words.size());
  for (auto& word : tokens.words) words.push_back(std::move(word.text));
  return words;
}

}  // namespace ringtoss::shell
