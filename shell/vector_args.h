#pragma once
// Argument specs and readers shared by commands that take a position with an optional
// roll-pitch-yaw (X Y Z [ROLL PITCH YAW] [deg|rad]) or a velocity with an optional angular part
// (VX VY VZ [WX WY WZ]).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "shell/command_table.h"

namespace ringtoss::shell {

// X Y Z [ROLL PITCH YAW] [deg|rad]
std::vector<ArgSpec> PoseArgSpecs();
// X_W from those arguments: the angles are rad unless UNIT is deg; without them, no rotation.
Eigen::Isometry3d PoseFromArgs(const Args& args);

// VX VY VZ [WX WY WZ]
std::vector<ArgSpec> TwistArgSpecs();
Eigen::Vector3d LinearVelocityFromArgs(const Args& args);
// Zero when WX WY WZ are not given.
Eigen::Vector3d AngularVelocityFromArgs(const Args& args);

}  // namespace ringtoss::shell
