// fk, jacobian.

#include <ostream>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "shell/commands.h"
#include "shell/format.h"
#include "shell/session.h"

namespace ringtoss::shell {
namespace {

// The frame a command names, or the scene's tool frame (else the URDF's last link).
int FrameIndex(const SceneState& state, const Args& args) {
  const RobotModel& robot = state.robot();
  if (args.has("FRAME")) return robot.GetLinkIndex(args.word("FRAME"));
  const std::string& tool = state.scene().robot.tool_frame;
  if (!tool.empty()) return robot.GetLinkIndex(tool);
  return static_cast<int>(robot.links().size()) - 1;
}

void Fk(CommandContext& c) {
  const SceneState& state = c.session.RequireScene();
  const RobotModel& robot = state.robot();
  const int link = FrameIndex(state, c.args);
  const Eigen::Isometry3d X_WF = ComputeLinkPose(robot, state.q(), link, state.scene().robot.X_WBase);
  const Eigen::Vector3d rpy = PrintableRpy(X_WF.rotation());
  Eigen::Quaterniond quat(X_WF.rotation());
  if (quat.w() < 0) quat.coeffs() *= -1.0;  // one of the two equal quaternions: w >= 0
  std::ostream& out = c.session.out;
  out << "frame: " << robot.links()[link].name << "\n"
      << "xyz_m: " << FixedList(Eigen::Vector3d(X_WF.translation())) << "\n"
      << "rpy_rad: " << FixedList(rpy) << "\n"
      << "rpy_deg: " << FixedList(Eigen::Vector3d(rpy * RadToDeg(1.0)), 4) << "\n"
      << "quat_wxyz: " << Fixed(quat.w()) << " " << Fixed(quat.x()) << " " << Fixed(quat.y()) << " "
      << Fixed(quat.z()) << "\n";
  for (int row = 0; row < 3; ++row) {
    out << (row == 0 ? "R_WF: " : "      ") << FixedList(Eigen::Vector3d(X_WF.rotation().row(row).transpose()))
        << "\n";
  }
}

void Jacobian(CommandContext& c) {
  const SceneState& state = c.session.RequireScene();
  const RobotModel& robot = state.robot();
  const int link = FrameIndex(state, c.args);
  const auto J = ComputeGeometricJacobian(robot, state.q(), link, Eigen::Vector3d::Zero(),
                                          state.scene().robot.X_WBase);
  std::ostream& out = c.session.out;
  constexpr std::size_t kColumn = 10;
  out << "frame: " << robot.links()[link].name << " (world frame; rows: linear m/s, angular rad/s per unit q̇)\n";
  out << Pad("", 4);
  for (int i = 0; i < robot.num_positions(); ++i) {
    std::string label = "q";  // appended, not "q" + ...: GCC 12 warns falsely (-Wrestrict) on that
    label += std::to_string(i + 1);
    out << " " << Pad(label, kColumn, false);
  }
  out << "\n";
  static constexpr const char* kRows[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  for (int row = 0; row < 6; ++row) {
    out << Pad(kRows[row], 4);
    for (int col = 0; col < J.cols(); ++col) out << " " << Pad(Fixed(J(row, col)), kColumn, false);
    out << "\n";
  }
  const auto names = robot.position_names();
  for (std::size_t i = 0; i < names.size(); ++i) out << "q" << i + 1 << ": " << names[i] << "\n";
}

}  // namespace

void RegisterKinematicsCommands(CommandTable& table) {
  table.Add({.name = "fk",
             .args = {{.name = "FRAME", .kind = ArgKind::kFrame, .optional = true}},
             .summary = "forward kinematics: a frame's world pose at the current joint positions",
             .help = "Prints the pose of FRAME (a link of the robot; default: the scene's tool frame) in the\n"
                     "world frame: position in m, roll-pitch-yaw (fixed x-y-z axes) in rad and deg, the\n"
                     "unit quaternion (w x y z) and the rotation matrix R_WF (rows).",
             .handler = Fk});
  table.Add({.name = "jacobian",
             .args = {{.name = "FRAME", .kind = ArgKind::kFrame, .optional = true}},
             .summary = "the 6×n geometric Jacobian of a frame, in the world frame",
             .help = "Maps joint velocities q̇ to the frame origin's linear velocity (rows vx vy vz, m/s) and\n"
                     "the frame's angular velocity (rows wx wy wz, rad/s), both in world coordinates.\n"
                     "Columns follow the joint order of 'show joints'. Default FRAME: the scene's tool frame.",
             .handler = Jacobian});
}

}  // namespace ringtoss::shell
