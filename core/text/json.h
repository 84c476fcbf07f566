#pragma once
// A small JSON reader (RFC 8259) for the files ringtoss writes and reads back: trajectories
// (follow FILE.json) and run logs. Numbers are doubles; objects keep their members' order.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ringtoss {

class JsonValue {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::kNull; }
  int line() const { return line_; }  // where the value starts in its text, 1-based

  // These throw InputError ("LINE N: expected a number, got a string") for another type.
  bool AsBool() const;
  double AsNumber() const;
  const std::string& AsString() const;
  const std::vector<JsonValue>& AsArray() const;
  // A member of an object, or null when absent (Find), or an InputError naming the key (At).
  const JsonValue* Find(std::string_view key) const;
  const JsonValue& At(std::string_view key) const;

  static const char* TypeName(Type type);

 private:
  friend class JsonParser;
  Type type_ = Type::kNull;
  int line_ = 0;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<JsonValue> items_;                            // array
  std::vector<std::pair<std::string, JsonValue>> members_;  // object
};

// Throws InputError "SOURCE:LINE: MESSAGE" for text that is not one JSON value.
JsonValue ParseJson(std::string_view text, const std::string& source_name);

}  // namespace ringtoss
