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

// Why a plan could not be made, as a code tools sort by (the reach map's categories) without
// reading the message's words.
enum class PlanFailure {
  kOther,
  kClearance,           // the motion would come too close to the scene or the robot itself
  kGoalTooClose,        // the goal is inside (or just outside) what the throw sweeps
  kGoalTooHigh,         // a level release must be above its goal
  kOutOfReach,          // a pose (release, grasp, straight move) IK cannot reach
  kAccelerationLimit,
  kVelocityLimit,
  kNoRoomToStop,        // the joint limits leave too little travel to stop after the release
  kPositionLimit,
  kNoTrajectory,        // the optimiser found no trajectory, or its result missed the release state
  kTimeBudget,
  kAirUnreachable,     // the air keeps the thrown body from the goal (it floats, or needs too fast a release)
  kBeyondEnvelope,     // further than the joint speed limits can throw (core/planning/throw_envelope.h)
};

// Short names: "other", "clearance", "goal too close", "goal too high", "release out of reach",
// "joint acceleration limit", "joint velocity limit", "no room to stop", "joint position limit",
// "no trajectory found", "time budget", "unreachable through air", "beyond throwing envelope".
constexpr const char* PlanFailureName(PlanFailure failure) {
  switch (failure) {
    case PlanFailure::kOther: return "other";
    case PlanFailure::kClearance: return "clearance";
    case PlanFailure::kGoalTooClose: return "goal too close";
    case PlanFailure::kGoalTooHigh: return "goal too high";
    case PlanFailure::kOutOfReach: return "release out of reach";
    case PlanFailure::kAccelerationLimit: return "joint acceleration limit";
    case PlanFailure::kVelocityLimit: return "joint velocity limit";
    case PlanFailure::kNoRoomToStop: return "no room to stop";
    case PlanFailure::kPositionLimit: return "joint position limit";
    case PlanFailure::kNoTrajectory: return "no trajectory found";
    case PlanFailure::kTimeBudget: return "time budget";
    case PlanFailure::kAirUnreachable: return "unreachable through air";
    case PlanFailure::kBeyondEnvelope: return "beyond throwing envelope";
  }
  return "other";
}

// A plan that cannot be made as asked: a pose IK cannot reach, a limit the motion would break,
// a release that is not above its goal. The message names what and by how much; failure() says
// which kind of reason it is.
class PlanError : public Error {
 public:
  PlanError(PlanFailure failure, const std::string& message) : Error(message), failure_(failure) {}
  PlanFailure failure() const { return failure_; }

 private:
  PlanFailure failure_;
};

// A candidate's refusal inside a planner: empty when the candidate passes.
struct PlanRejection {
  PlanFailure failure = PlanFailure::kOther;
  std::string reason;
  bool empty() const { return reason.empty(); }
};

}  // namespace ringtoss
