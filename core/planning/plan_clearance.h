#pragma once
// The toss plan against the collision model: the motion the clearance check sees (the arm's
// trajectory, the fingers as the physics world moves them on the plan's gripper commands, the
// thrown object held from the end of the close to the release) and its clearance report.

#include <vector>

#include "core/collision/collision_model.h"
#include "core/collision/motion_clearance.h"
#include "core/model/robot_model.h"
#include "core/planning/toss_plan.h"
#include "core/scene/scene.h"

namespace ringtoss {

// Finger q over time for a plan's gripper commands: each command moves the fingers from where
// they are at the closing (or opening) speed, and a close between grasp and release stops on the
// held object. Times are the plan's.
std::vector<std::pair<double, double>> FingerPath(const RobotModel& robot, const TossPlan& plan,
                                                  const Eigen::VectorXd& q_start);

// The motion of `plan` (from q_start) for CheckMotionClearance, with the given threshold.
MotionToCheck TossPlanMotion(const Scene& scene, const RobotModel& robot, const TossPlan& plan,
                             const JointTrajectory& trajectory, const Eigen::VectorXd& q_start, double threshold_m);

}  // namespace ringtoss
