#pragma once
// Splits a command line into words: whitespace separates; "double" and 'single' quotes group;
// a backslash escapes the next character outside single quotes; '#' at the start of a word
// begins a comment that runs to the end of the line.

#include <string>
#include <string_view>
#include <vector>

namespace ringtoss::shell {

struct Word {
  std::string text;
  std::size_t begin = 0;  // offset of the word's first character in the line
  std::size_t end = 0;    // one past its last character
};

struct Tokenized {
  std::vector<Word> words;
  bool trailing_space = false;  // the line ends in whitespace (completion starts a new word)
  bool open_quote = false;      // the last word's quote is still open
  char quote = 0;               // which quote, when open
};

// Never throws; an unterminated quote is reported through open_quote.
Tokenized TokenizeLenient(std::string_view line);

// Throws InputError on an unterminated quote or a control character.
std::vector<std::string> Tokenize(std::string_view line);

}  // namespace ringtoss::shell
