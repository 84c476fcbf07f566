#include "core/execution/miss_reason.h"

#include <cmath>
#include <sstream>

#include "core/text/number_text.h"

namespace ringtoss {
namespace {

constexpr MissCode kAllCodes[] = {MissCode::kNone,          MissCode::kRobotHitScene,   MissCode::kRobotHitItself,
                                  MissCode::kNeverReleased, MissCode::kDroppedEarly,    MissCode::kTouchedAfterRelease,
                                  MissCode::kSlidInGrasp,   MissCode::kNeverCameDown,   MissCode::kOffTarget};

}  // namespace

const char* MissCodeName(MissCode code) {
  switch (code) {
    case MissCode::kNone: return "none";
    case MissCode::kRobotHitScene: return "robot_hit_scene";
    case MissCode::kRobotHitItself: return "robot_hit_itself";
    case MissCode::kNeverReleased: return "never_released";
    case MissCode::kDroppedEarly: return "dropped_early";
    case MissCode::kTouchedAfterRelease: return "touched_after_release";
    case MissCode::kSlidInGrasp: return "slid_in_grasp";
    case MissCode::kNeverCameDown: return "never_came_down";
    case MissCode::kOffTarget: return "off_target";
  }
  return "?";
}

std::span<const MissCode> AllMissCodes() { return kAllCodes; }

Miss ClassifyMiss(const TossPlan& p, const ExecutionReport& r) {
  if (r.success()) return {};
  const std::string thrown = ThrownObjectName(r.game);
  const std::string goal = std::string(TargetObjectName(r.game)) + "-top";
  std::ostringstream why;
  MissCode code = MissCode::kOffTarget;
  const RobotContactSummary& c = r.robot_contacts;
  if (c.scene_contact) {
    code = MissCode::kRobotHitScene;
    why << "robot hit " << c.first_scene_body << " (" << c.first_scene_link << " at t = " << FixedText(c.first_scene_time_s)
        << " s, up to " << FixedText(c.max_scene_force_N, 1) << " N)";
  } else if (c.self_contact) {
    code = MissCode::kRobotHitItself;
    why << "robot hit itself (" << c.first_self_a << " and " << c.first_self_b << " at t = "
        << FixedText(c.first_self_time_s) << " s)";
  } else if (!r.released) {
    code = MissCode::kNeverReleased;
    why << "the " << thrown << " never left the fingers";
  } else if (r.dropped_early) {
    code = MissCode::kDroppedEarly;
    why << "the " << thrown << " slipped out of the grasp at t = " << FixedText(r.release_time_s)
        << " s, before the release at " << FixedText(p.release_time_s) << " s";
  } else if (r.robot_touched_after_release) {
    code = MissCode::kTouchedAfterRelease;
    why << "the robot (" << r.robot_touch_link << ") touched the " << thrown << " after the release, at t = "
        << FixedText(r.robot_touch_time_s) << " s";
  } else if (r.max_slip_m > kMissSlipThreshold_m) {
    code = MissCode::kSlidInGrasp;
    why << "the " << thrown << " slid " << FixedText(r.max_slip_m) << " m in the grasp before the release";
  } else if (std::isnan(r.landing_error_m)) {
    code = MissCode::kNeverCameDown;
    why << "the " << thrown << " never came down through the " << goal << " height";
  } else {
    why << "the " << thrown << " crossed the " << goal << " height " << FixedText(r.landing_error_m)
        << " m from its centre (planned " << FixedText(p.predicted.landing_error_m) << " m)";
  }
  why << "; " << r.target_reason();
  return {code, why.str()};
}

std::string MissReason(const TossPlan& plan, const ExecutionReport& report) { return ClassifyMiss(plan, report).text; }

}  // namespace ringtoss
