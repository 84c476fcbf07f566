#include "core/physics/gripper_joints.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace ringtoss {

std::optional<GripperJoints> FindGripper(const RobotModel& robot) {
  std::vector<int> prismatic;
  for (int k = 0; k < robot.num_positions(); ++k) {
    if (robot.joints()[robot.movable_joints()[k]].type == JointType::kPrismatic) prismatic.push_back(k);
  }
  if (prismatic.size() != 2) return std::nullopt;
  const Joint& a = robot.joints()[robot.movable_joints()[prismatic[0]]];
  const Joint& b = robot.joints()[robot.movable_joints()[prismatic[1]]];
  if (a.parent_link != b.parent_link) return std::nullopt;
  GripperJoints g;
  g.left = prismatic[0];
  g.right = prismatic[1];
  // Pad gap at q = 0: the inner faces of the fingers' boxes along the first finger's axis.
  const Eigen::Vector3d axis_P = (a.X_PJ.rotation() * a.axis_J).normalized();  // opening direction of a
  auto inner_face = [&](const Joint& j) {
    // The finger box's extreme point towards the centre line, measured along axis_P.
    const Eigen::Vector3d open_P = (j.X_PJ.rotation() * j.axis_J).normalized();
    double best = std::numeric_limits<double>::infinity();
    for (const CollisionShape& shape : robot.links()[j.child_link].collisions) {
      if (shape.type != ShapeType::kBox) continue;
      const Eigen::Isometry3d X_PS = j.X_PJ * shape.X_LS;
      // Support point of the box in the closing direction (-open_P).
      Eigen::Vector3d p = X_PS.translation();
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d e = X_PS.rotation().col(i) * shape.box_size_m(i) / 2;
        p += (e.dot(-open_P) > 0 ? e : -e);
      }
      best = std::min(best, p.dot(open_P));
    }
    return best;  // distance of the inner face from the centre line, along this finger's opening axis
  };
  const double face_a = inner_face(a);
  const double face_b = inner_face(b);
  if (!std::isfinite(face_a) || !std::isfinite(face_b) || axis_P.dot(b.X_PJ.rotation() * b.axis_J) > -0.99) {
    return std::nullopt;
  }
  g.closed_gap_m = face_a + face_b;
  // The pad face's width across the finger: perpendicular to the squeeze and to the finger's
  // length (the direction from the hand's origin to the pad).
  for (const CollisionShape& shape : robot.links()[a.child_link].collisions) {
    if (shape.type != ShapeType::kBox) continue;
    const Eigen::Isometry3d X_PS = a.X_PJ * shape.X_LS;
    Eigen::Vector3d along_P = X_PS.translation() - X_PS.translation().dot(axis_P) * axis_P;
    if (along_P.norm() < 1e-9) continue;
    const Eigen::Vector3d across_P = axis_P.cross(along_P).normalized();
    double width_m = 0.0;
    for (int i = 0; i < 3; ++i) width_m += std::abs(X_PS.rotation().col(i).dot(across_P)) * shape.box_size_m(i);
    g.pad_width_m = std::max(g.pad_width_m, width_m);
  }
  g.max_travel_m = std::min(a.limits.upper, b.limits.upper);
  g.effort_limit_N = std::min(a.limits.effort, b.limits.effort);
  return g;
}

}  // namespace ringtoss
