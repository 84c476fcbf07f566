// ik, diffik.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <ostream>
#include <string>

#include "core/errors.h"
#include "core/ik/diff_ik.h"
#include "core/ik/pose_ik.h"
#include "core/math/pose.h"
#include "shell/commands.h"
#include "shell/format.h"
#include "shell/session.h"
#include "shell/vector_args.h"

namespace ringtoss::shell {
namespace {

constexpr double kDefaultTolerance = 1e-6;   // m and rad: what 6 decimals show
constexpr double kMinTolerance = 1e-9;      // below, roundoff can stall the local solver
constexpr double kDefaultTimeoutMs = 5.0;
constexpr double kMaxTimeoutMs = 60'000.0;

// Shortest text that reads back as the value ("5", "0.5", "1e-06").
std::string Shortest(double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return ec == std::errc() ? std::string(buffer, end) : Fixed(value);
}

std::size_t NameWidth(const RobotModel& robot) {
  std::size_t width = 5;
  for (const Joint& joint : robot.joints()) width = std::max(width, joint.name.size());
  return width + 2;
}

bool IsPrismatic(const Joint& joint) { return joint.type == JointType::kPrismatic; }

// One line per movable joint: name, value, unit (and degrees for angles).
void PrintJointValues(const RobotModel& robot, const Eigen::VectorXd& values, bool rates, std::ostream& out) {
  const std::size_t width = NameWidth(robot);
  for (int i = 0; i < robot.num_positions(); ++i) {
    const Joint& joint = robot.joints()[robot.movable_joints()[i]];
    std::string unit = IsPrismatic(joint) ? "m" : "rad";
    if (rates) unit += "/s";
    out << Pad(joint.name, width) << "  " << Pad(Fixed(values(i)), 11, false) << "  " << Pad(unit, 5);
    if (!IsPrismatic(joint)) out << "  " << Pad(Fixed(RadToDeg(values(i)), 4), 10, false) << " deg" << (rates ? "/s" : "");
    out << "\n";
  }
}

void Ik(CommandContext& c) {
  SceneState& state = c.session.RequireScene();
  const RobotModel& robot = state.robot();
  const int link = robot.GetLinkIndex(c.args.word("FRAME"));
  const bool orientation = c.args.has("ROLL");
  const Eigen::Isometry3d X_WT = PoseFromArgs(c.args);

  PoseIkOptions options;
  options.position_only = !orientation;
  const double tol = c.args.has("--tol") ? c.args.number("--tol") : kDefaultTolerance;
  if (!(tol >= kMinTolerance && tol <= 1.0)) {
    throw InputError("--tol must be between " + Shortest(kMinTolerance) + " and 1 (m and rad), got " + c.args.word("--tol"));
  }
  options.tol_m = options.tol_rad = tol;
  options.timeout_ms = c.args.has("--timeout-ms") ? c.args.number("--timeout-ms") : kDefaultTimeoutMs;
  if (!(options.timeout_ms > 0.0 && options.timeout_ms <= kMaxTimeoutMs)) {
    throw InputError("--timeout-ms must be > 0 and <= " + Shortest(kMaxTimeoutMs) + ", got " + c.args.word("--timeout-ms"));
  }
  const std::string seed = c.args.has("--seed") ? c.args.word("--seed") : "current";
  options.seed = seed == "nominal" ? IkSeed::kNominal : seed == "random" ? IkSeed::kRandom : IkSeed::kCurrent;
  options.rng_seed = 0;  // the same answer every run

  const std::string& frame = robot.links()[link].name;
  PoseIkSolver solver(robot, {.link = link}, state.scene().robot.X_WBase);
  const PoseIkResult result = solver.Solve(X_WT, state.q(), options);
  if (!result.solved) {
    std::string message = "no IK solution for " + frame + " within " + Shortest(options.timeout_ms) +
                          " ms: best position error " + Fixed(result.position_error_m, 3) + " m";
    if (orientation) message += ", orientation error " + Fixed(result.orientation_error_rad, 2) + " rad";
    throw InputError(message);
  }
  std::ostream& out = c.session.out;
  out << "frame: " << frame << "\n"
      << "target: " << (orientation ? PoseText(X_WT) : "xyz_m " + FixedList(Eigen::Vector3d(X_WT.translation())) + " (position only)") << "\n"
      << "reached: " << PoseText(result.X_WF) << "\n"
      << "position_error_m: " << Fixed(result.position_error_m) << "\n";
  if (orientation) out << "orientation_error_rad: " << Fixed(result.orientation_error_rad) << "\n";
  PrintJointValues(robot, result.q, false, out);
  if (c.args.flag("--apply")) {
    state.SetPositions(result.q);
    if (c.session.world) c.session.world->SetRobotPositions(state.q());
    out << "applied\n";
  } else {
    out << "not applied (--apply sets the joints)\n";
  }
}

void DiffIk(CommandContext& c) {
  const SceneState& state = c.session.RequireScene();
  const RobotModel& robot = state.robot();
  const int link = robot.GetLinkIndex(c.args.word("FRAME"));
  const bool angular = c.args.has("WX");
  Twist V_WF = Twist::Zero();
  V_WF.head<3>() = LinearVelocityFromArgs(c.args);
  V_WF.tail<3>() = AngularVelocityFromArgs(c.args);
  DiffIkOptions options;
  options.position_only = !angular;
  const DiffIkResult result =
      SolveDiffIk(robot, {.link = link}, state.q(), V_WF, options, state.scene().robot.X_WBase);
  std::ostream& out = c.session.out;
  out << "frame: " << robot.links()[link].name << " (world frame; damped least squares, damping "
      << Shortest(options.damping) << ")\n";
  PrintJointValues(robot, result.qd, true, out);
  out << "desired: v_mps " << FixedList(Eigen::Vector3d(V_WF.head<3>())) << " w_radps "
      << (angular ? FixedList(Eigen::Vector3d(V_WF.tail<3>())) : std::string("free")) << "\n"
      << "achieved: v_mps " << FixedList(Eigen::Vector3d(result.V_WF_achieved.head<3>())) << " w_radps "
      << FixedList(Eigen::Vector3d(result.V_WF_achieved.tail<3>())) << "\n"
      << "scale: " << Fixed(result.scale) << (result.scale < 1.0 ? " (velocity limits)" : "") << "\n";
  if (result.blocked_joints > 0) out << "blocked_joints: " << result.blocked_joints << " (at a position limit)\n";
}

// FRAME, then the given arguments.
std::vector<ArgSpec> WithFrame(std::vector<ArgSpec> args) {
  args.insert(args.begin(), {.name = "FRAME", .kind = ArgKind::kFrame});
  return args;
}

}  // namespace

void RegisterIkCommands(CommandTable& table) {
  table.Add({.name = "ik",
             .args = WithFrame(PoseArgSpecs()),
             .options = {{.name = "--seed", .choices = {"current", "nominal", "random"}},
                         {.name = "--tol", .kind = ArgKind::kNumber, .value_name = "T"},
                         {.name = "--timeout-ms", .kind = ArgKind::kNumber, .value_name = "M"},
                         {.name = "--apply", .takes_value = false}},
             .summary = "inverse kinematics: joint positions that put a frame at a world pose",
             .help = "Solves for the joints between the root and FRAME (a link of the robot) so that FRAME\n"
                     "reaches X Y Z (m) and, when given, roll pitch yaw about the fixed x, y, z axes (rad, or\n"
                     "deg with 'deg'); without them only the position counts. Joint limits hold; joints off\n"
                     "the chain keep their values. NLopt (L-BFGS, analytic gradient) from the seed (--seed\n"
                     "current, the default; nominal: mid-limits; random), then random restarts until the\n"
                     "errors are within --tol T (m and rad, 1e-9 to 1, default 1e-6) or --timeout-ms M (default\n"
                     "5, at most 60000) runs out; the first solution found wins, so one near the seed is\n"
                     "preferred. Prints the solution; --apply also sets the joints. With no solution it is an\n"
                     "error naming the best attempt's errors, and the joints stay as they were.",
             .handler = Ik});
  table.Add({.name = "diffik",
             .args = WithFrame(TwistArgSpecs()),
             .summary = "differential IK: joint velocities for a frame twist, at the current joints",
             .help = "Joint velocities that move FRAME's origin at VX VY VZ (m/s) and, when given, turn it at\n"
                     "WX WY WZ (rad/s), both in world coordinates (without them the rotation is free), by\n"
                     "damped least squares on the geometric Jacobian. A joint at a position limit that\n"
                     "would move beyond it is held; then the velocities are scaled down together (the\n"
                     "direction kept) until every joint is within its velocity limit. Prints the joint\n"
                     "velocities and the twist they achieve. Changes nothing.",
             .handler = DiffIk});
}

}  // namespace ringtoss::shell
