#pragma once
// The extent of a finger pad of any primitive shape (box, cylinder, sphere, capsule), for the
// grasp's width, the pads' reach beside the platform and the sampling of the hand in clearance
// checks. Directions and points are in the shape's own frame S (cylinder and capsule axes along z).

#include <Eigen/Core>
#include <vector>

#include "core/model/robot_model.h"

namespace ringtoss {

// The shape's support along the unit direction u_S: the largest u_S · p over its points p (for a
// box along one of its axes, half its size there). Along one of S's axes (to 1e-9) the value is
// that axis's half-extent exactly.
double ShapeSupport(const CollisionShape& shape, const Eigen::Vector3d& u_S);

// How far the shape reaches across u_S: the largest half-extent along those of its own axes that
// are closer to perpendicular to u_S than to parallel (a box pad squeezed along x: half its
// length or height, whichever is larger).
double ShapeReachAcross(const CollisionShape& shape, const Eigen::Vector3d& u_S);

// The radius of the shape's footprint across u_S: the largest distance from the line through its
// centre along u_S to one of ShapeSamplePoints (a box squeezed along x: the half-diagonal of its
// y-z face).
double ShapeRadiusAcross(const CollisionShape& shape, const Eigen::Vector3d& u_S);

// Points on the shape's surface (and its centre) in S: a box's corners, edge and face centres; a
// cylinder's or capsule's rims (every 45°) at both ends and the middle, with the caps' tips; a
// sphere's six poles and eight diagonal points.
std::vector<Eigen::Vector3d> ShapeSamplePoints(const CollisionShape& shape);

}  // namespace ringtoss
