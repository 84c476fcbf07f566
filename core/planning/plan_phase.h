#pragma once
// The phases of a toss plan, in the order the plan runs them. Trajectory knots carry phase labels
// as text (a trajectory read from a file may have any label); a plan's segments carry the enum,
// and its knots the enum's name.

namespace ringtoss {

enum class PlanPhase { kPregrasp, kGrasp, kClose, kLift, kPreThrow, kSettle, kThrow, kRelease, kFollowThrough };

// "pregrasp", "grasp", "close", "lift", "pre-throw", "settle", "throw", "release", "follow-through".
constexpr const char* PlanPhaseName(PlanPhase phase) {
  switch (phase) {
    case PlanPhase::kPregrasp: return "pregrasp";
    case PlanPhase::kGrasp: return "grasp";
    case PlanPhase::kClose: return "close";
    case PlanPhase::kLift: return "lift";
    case PlanPhase::kPreThrow: return "pre-throw";
    case PlanPhase::kSettle: return "settle";
    case PlanPhase::kThrow: return "throw";
    case PlanPhase::kRelease: return "release";
    case PlanPhase::kFollowThrough: return "follow-through";
  }
  return "?";
}

}  // namespace ringtoss
