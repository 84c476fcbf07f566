#include "core/text/json.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/errors.h"

namespace ringtoss {
namespace {

constexpr int kMaxDepth = 64;

[[noreturn]] void TypeFail(const JsonValue& v, JsonValue::Type wanted) {
  throw InputError("line " + std::to_string(v.line()) + ": expected " + JsonValue::TypeName(wanted) + ", got " +
                   JsonValue::TypeName(v.type()));
}

}  // namespace

const char* JsonValue::TypeName(Type type) {
  switch (type) {
    case Type::kNull:
      return "null";
    case Type::kBool:
      return "a boolean";
    case Type::kNumber:
      return "a number";
    case Type::kString:
      return "a string";
    case Type::kArray:
      return "an array";
    case Type::kObject:
      return "an object";
  }
  return "?";
}

bool JsonValue::AsBool() const {
  if (type_ != Type::kBool) TypeFail(*this, Type::kBool);
  return bool_;
}
double JsonValue::AsNumber() const {
  if (type_ != Type::kNumber) TypeFail(*this, Type::kNumber);
  return number_;
}
const std::string& JsonValue::AsString() const {
  if (type_ != Type::kString) TypeFail(*this, Type::kString);
  return string_;
}
const std::vector<JsonValue>& JsonValue::AsArray() const {
  if (type_ != Type::kArray) TypeFail(*this, Type::kArray);
  return items_;
}
const JsonValue* JsonValue::Find(std::string_view key) const {
  if (type_ != Type::kObject) TypeFail(*this, Type::kObject);
  for (const auto& [k, v] : members_) {
    if (k == key) return &v;
  }
  return nullptr;
}
const JsonValue& JsonValue::At(std::string_view key) const {
  const JsonValue* v = Find(key);
  if (!v) throw InputError("line " + std::to_string(line_) + ": the object has no \"" + std::string(key) + "\" member");
  return *v;
}

class JsonParser {
 public:
  JsonParser(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  JsonValue ParseDocument() {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // a UTF-8 byte order mark
    JsonValue v = Parse(0);
    SkipSpace();
    if (pos_ != text_.size()) Fail("unexpected text after the JSON value");
    return v;
  }

 private:
  [[noreturn]] void Fail(const std::string& message) const {
    throw InputError(source_ + ":" + std::to_string(line_), message);
  }
  void SkipSpace() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
      } else if (c != ' ' && c != '\t' && c != '\r') {
        break;
      }
      ++pos_;
    }
  }
  bool Consume(std::string_view word) {
    if (text_.substr(pos_, word.size()) != word) return false;
    pos_ += word.size();
    return true;
  }

  JsonValue Parse(int depth) {
    if (depth > kMaxDepth) Fail("JSON nested more than " + std::to_string(kMaxDepth) + " deep");
    SkipSpace();
    if (pos_ >= text_.size()) Fail("unexpected end of the JSON text");
    JsonValue v;
    v.line_ = line_;
    const char c = text_[pos_];
    if (c == '{') {
      v.type_ = JsonValue::Type::kObject;
      ++pos_;
      SkipSpace();
      if (Consume("}")) return v;
      while (true) {
        SkipSpace();
        if (pos_ >= text_.size() || text_[pos_] != '"') Fail("expected a member name in quotes");
        std::string key = ParseString();
        SkipSpace();
        if (!Consume(":")) Fail("expected ':' after the member name \"" + key + "\"");
        v.members_.emplace_back(std::move(key), Parse(depth + 1));
        SkipSpace();
        if (Consume("}")) return v;
        if (!Consume(",")) Fail("expected ',' or '}' in an object");
      }
    }
    if (c == '[') {
      v.type_ = JsonValue::Type::kArray;
      ++pos_;
      SkipSpace();
      if (Consume("]")) return v;
      while (true) {
        v.items_.push_back(Parse(depth + 1));
        SkipSpace();
        if (Consume("]")) return v;
        if (!Consume(",")) Fail("expected ',' or ']' in an array");
      }
    }
    if (c == '"') {
      v.type_ = JsonValue::Type::kString;
      v.string_ = ParseString();
      return v;
    }
    if (Consume("true") || Consume("false")) {
      v.type_ = JsonValue::Type::kBool;
      v.bool_ = text_[pos_ - 1] == 'e' && text_[pos_ - 2] == 'u';  // "true", not "false"
      return v;
    }
    if (Consume("null")) return v;
    v.type_ = JsonValue::Type::kNumber;
    v.number_ = ParseNumber();
    return v;
  }

  double ParseNumber() {
    // JSON's grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
    const std::size_t start = pos_;
    auto digits = [&] {
      const std::size_t from = pos_;
      while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') ++pos_;
      return pos_ > from;
    };
    Consume("-");
    if (Consume("0")) {
    } else if (!digits()) {
      pos_ = start;
      Fail("expected a JSON value");
    }
    if (Consume(".") && !digits()) Fail("expected digits after the decimal point");
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      ++pos_;
      if (!Consume("+")) Consume("-");
      if (!digits()) Fail("expected digits in the exponent");
    }
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text_.data() + start, text_.data() + pos_, value);
    if (ec != std::errc() || end != text_.data() + pos_ || !std::isfinite(value)) {
      Fail("number out of the range of a double: " + std::string(text_.substr(start, pos_ - start)));
    }
    return value;
  }

  std::string ParseString() {
    ++pos_;  // the opening quote
    std::string out;
    while (true) {
      if (pos_ >= text_.size()) Fail("unterminated string");
      const char c = text_[pos_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) Fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= text_.size()) Fail("unterminated string");
      const char e = text_[pos_++];
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned code = 0;
          const auto [end, ec] =
              std::from_chars(text_.data() + pos_, text_.data() + std::min(pos_ + 4, text_.size()), code, 16);
          if (ec != std::errc() || end != text_.data() + pos_ + 4) Fail("expected 4 hex digits after \\u");
          pos_ += 4;
          // UTF-8 of the code unit (surrogate pairs are not joined: names here are ASCII).
          if (code < 0x80) {
            out += static_cast<char>(code);
          } else if (code < 0x800) {
            out += static_cast<char>(0xC0 | (code >> 6));
            out += static_cast<char>(0x80 | (code & 0x3F));
          } else {
            out += static_cast<char>(0xE0 | (code >> 12));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
          }
          break;
        }
        default:
          Fail(std::string("unknown escape \\") + e + " in a string");
      }
    }
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

JsonValue ParseJson(std::string_view text, const std::string& source_name) {
  return JsonParser(text, source_name).ParseDocument();
}

}  // namespace ringtoss
