#pragma once
// The figures of one toss, built on core/plot/chart.h: the top-down view of the throw (the study's
// Fig. 7), the side view of the flight, and the arm's joint motion against its limits.
// World frame W, SI units; lengths are drawn to scale on the geometric (equal-aspect) panels.

#include "core/execution/toss_execution.h"
#include "core/model/robot_model.h"
#include "core/planning/toss_plan.h"
#include "core/plot/chart.h"
#include "core/scene/scene.h"

namespace ringtoss::plot {

// Top-down (x, y): the robot base, the platform, the held ring's centre along the throw (and the
// throw circle for the circular strategy), the release point and velocity, the tangent line on to
// the goal, the peg to scale, the ring at release and at the predicted landing to scale, the
// predicted landing point. Panel 0.
Figure ThrowCircleFigure(const Scene& scene, const RobotModel& robot, const TossPlan& plan);

// Panel 0, side view: distance along the throw (horizontal, from the release point towards the
// goal) against height: the planned discrete flight (the simulator's), the exact parabola, the peg
// to scale, the ring's tube at release and at the crossing of the goal's height; with an execution,
// its simulated flight and crossing too. Panel 1: the same flights top-down near the goal.
Figure FlightFigure(const Scene& scene, const TossPlan& plan, const ExecutionReport* execution);

// Three panels (q, qd, qdd of every arm joint over the plan's time), each joint's limits as
// dashed lines in its colour, the throw shaded and the release instant marked.
Figure JointsFigure(const RobotModel& robot, const TossPlan& plan);

// The side-view coordinate of p: distance from p_release_W along the throw's horizontal direction.
struct ThrowDirection {
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();  // the planned release point
  Eigen::Vector3d along_W = Eigen::Vector3d::UnitX();  // unit, horizontal, towards the goal
  double Along(const Eigen::Vector3d& p_W) const { return (p_W - origin_W).dot(along_W); }
};
ThrowDirection SideViewDirection(const Scene& scene, const TossPlan& plan);

}  // namespace ringtoss::plot
