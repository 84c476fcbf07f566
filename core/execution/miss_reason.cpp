#include "core/execution/miss_reason.h"

#include <cmath>
#include <sstream>

#include "core/text/number_text.h"

namespace ringtoss {

std::string MissReason(const TossPlan& p, const ExecutionReport& r) {
  if (r.success()) return "";
  const std::string thrown = ThrownObjectName(r.game);
  const std::string goal = std::string(TargetObjectName(r.game)) + "-top";
  std::ostringstream why;
  const RobotContactSummary& c = r.robot_contacts;
  if (c.scene_contact) {
    why << "robot hit " << c.first_scene_body << " (" << c.first_scene_link << " at t = " << FixedText(c.first_scene_time_s)
        << " s, up to " << FixedText(c.max_scene_force_N, 1) << " N)";
  } else if (c.self_contact) {
    why << "robot hit itself (" << c.first_self_a << " and " << c.first_self_b << " at t = "
        << FixedText(c.first_self_time_s) << " s)";
  } else if (!r.released) {
    why << "the " << thrown << " never left the fingers";
  } else if (r.dropped_early) {
    why << "the " << thrown << " slipped out of the grasp at t = " << FixedText(r.release_time_s)
        << " s, before the release at " << FixedText(p.release_time_s) << " s";
  } else if (r.robot_touched_after_release) {
    why << "the robot (" << r.robot_touch_link << ") touched the " << thrown << " after the release, at t = "
        << FixedText(r.robot_touch_time_s) << " s";
  } else if (r.max_slip_m > kMissSlipThreshold_m) {
    why << "the " << thrown << " slid " << FixedText(r.max_slip_m) << " m in the grasp before the release";
  } else if (std::isnan(r.landing_error_m)) {
    why << "the " << thrown << " never came down through the " << goal << " height";
  } else {
    why << "the " << thrown << " crossed the " << goal << " height " << FixedText(r.landing_error_m)
        << " m from its centre (planned " << FixedText(p.predicted.landing_error_m) << " m)";
  }
  why << "; " << r.target_reason();
  return why.str();
}

}  // namespace ringtoss
