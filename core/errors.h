#pragma once
// Typed errors thrown by core. Core never prints: the shell formats these.
// what() is the complete one-line message, already prefixed with its source
// location where there is one ("scene.yaml:12: ring.minor_radius must be < ...").

#include <stdexcept>
#include <string>

namespace ringtoss {

// Base of every error core throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad user input: a file, a YAML key, a URDF, an argument, NaN, a value outside limits.
// `where` is "FILE:LINE" or "FILE" or empty; what() is "where: message" (or message).
class InputError : public Error {
 public:
  explicit InputError(const std::string& message) : Error(message), message_(message) {}
  InputError(std::string where, const std::string& message)
      : Error(where.empty() ? message : where + ": " + message),
        where_(std::move(where)),
        message_(message) {}

  const std::string& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  std::string where_;
  std::string message_;
};

// A robot description that cannot be used (parse failure, unsupported joint, bad tree).
class ModelError : public InputError {
 public:
  using InputError::InputError;
};

// A scene file that cannot be used.
class SceneError : public InputError {
 public:
  using InputError::InputError;
};

// A value outside a joint's (or another) limit.
class LimitError : public InputError {
 public:
  using InputError::InputError;
};

// A plan that cannot be made as asked: a pose IK cannot reach, a limit the motion would break,
// a release that is not above its goal. The message names what and by how much.
class PlanError : public Error {
 public:
  using Error::Error;
};

}  // namespace ringtoss
