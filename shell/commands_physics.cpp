// The physics world: step, run, run until, reset, state, contacts, follow, grip, set ring velocity,
// set friction, set timestep, set solver ..., set control, set gripper force.

#include <cmath>
#include <limits>
#include <ostream>

#include "core/analysis/launch.h"
#include "core/errors.h"
#include "core/physics/run_until.h"
#include "core/text/number_text.h"
#include "core/text/quote_text.h"
#include "core/trajectory/trajectory_csv.h"
#include "core/trajectory/trajectory_json.h"
#include "shell/commands.h"
#include "shell/format.h"
#include "shell/long_work.h"
#include "shell/session.h"
#include "shell/vector_args.h"

namespace ringtoss::shell {
namespace {

constexpr double kDefaultRunTimeout_s = 10.0;

void PrintTime(Session& session) { session.out << "t_s: " << Fixed(session.world->time_s()) << "\n"; }

// Steps a whole number of time steps for a duration (rounded to the nearest step).
long long StepsFor(const PhysicsWorld& world, double duration_s) {
  if (!std::isfinite(duration_s) || duration_s < 0 || duration_s > 3600) {
    throw InputError("SECONDS must be >= 0 and <= 3600, got " + ShortestText(duration_s));
  }
  return StepCountFor(duration_s, world.time_step_s(), "SECONDS");
}

// Ctrl-C stops the stepping after the step under way; the world keeps that last good state. At
// the prompt the command then ends normally; in a script it is an error (the script stops).
void InterruptedAt(Session& session, const std::string& what) {
  const std::string message = "interrupted (Ctrl-C) " + what + "; the state is the last step's";
  if (!session.interactive) throw Error(message);
  session.out << message << "\n";
}

// Steps n times unless interrupted; returns the steps taken.
long long StepInterruptibly(Session& session, PhysicsWorld& world, long long n, const std::string& label) {
  LongWork work(session, label);
  long long done = 0;
  while (done < n && !work.interrupted()) {
    world.Step();
    ++done;
  }
  return done;
}

void StepCommand(CommandContext& c) {
  PhysicsWorld& world = c.session.RequireWorld();
  const long long n = c.args.has("N") ? c.args.integer("N") : 1;
  if (n < 0 || n > kMaxStepsPerRun) {
    throw InputError("N must be 0.." + std::to_string(kMaxStepsPerRun) + ", got " + std::to_string(n));
  }
  const long long done = StepInterruptibly(c.session, world, n, "step");
  if (done < n) {
    InterruptedAt(c.session, "after " + std::to_string(done) + " of " + std::to_string(n) + " steps at t_s " +
                                 Fixed(world.time_s()));
  }
  PrintTime(c.session);
}

void RunCommand(CommandContext& c) {
  PhysicsWorld& world = c.session.RequireWorld();
  const long long n = StepsFor(world, c.args.number("SECONDS"));
  const double end_s = world.time_s() + static_cast<double>(n) * world.time_step_s();
  if (StepInterruptibly(c.session, world, n, "run") < n) {
    InterruptedAt(c.session, "at t_s " + Fixed(world.time_s()) + " of " + Fixed(end_s));
  }
  PrintTime(c.session);
}

void RunUntilCommand(CommandContext& c) {
  PhysicsWorld& world = c.session.RequireWorld();
  const StopCondition condition = c.args.word("CONDITION") == "rest" ? StopCondition::kRest : StopCondition::kLanded;
  const double timeout_s = c.args.has("TIMEOUT_S") ? c.args.number("TIMEOUT_S") : kDefaultRunTimeout_s;
  const double start_s = world.time_s();
  LongWork work(c.session, "run until");
  const RunResult result = RunUntil(world, condition, timeout_s, RestCriteria{}, work.control().cancel);
  if (result.interrupted) {
    InterruptedAt(c.session, "at t_s " + Fixed(result.t_s) + ", " + StopConditionName(condition) + " not reached");
    return;
  }
  c.session.out << StopConditionName(condition) << ": "
                << (result.reached ? "reached" : "not reached within " + Fixed(timeout_s) + " s") << " at t_s "
                << Fixed(result.t_s) << " (after " << Fixed(result.t_s - start_s) << " s)\n";
}

void ResetCommand(CommandContext& c) {
  c.session.ResetWorld();
  PrintTime(c.session);
}

void StateCommand(CommandContext& c) {
  PhysicsWorld& world = c.session.RequireWorld();
  const RobotModel& robot = c.session.RequireScene().robot();
  std::ostream& out = c.session.out;
  const Eigen::VectorXd q = world.q();
  const Eigen::VectorXd qd = world.qd();
  const Eigen::VectorXd& effort = world.applied_efforts();
  std::size_t width = 5;
  for (const auto& name : robot.position_names()) width = std::max(width, name.size());
  out << "t_s: " << Fixed(world.time_s()) << "\n"
      << Pad("joint", width) << "  " << Pad("q", 10, false) << "  " << Pad("qd/s", 10, false) << "  "
      << Pad("effort", 11, false) << "  units\n";
  for (int k = 0; k < robot.num_positions(); ++k) {
    const Joint& joint = robot.joints()[robot.movable_joints()[k]];
    const bool prismatic = joint.type == JointType::kPrismatic;
    out << Pad(joint.name, width) << "  " << Pad(Fixed(q(k)), 10, false) << "  " << Pad(Fixed(qd(k)), 10, false)
        << "  " << Pad(Fixed(effort(k)), 11, false) << "  " << (prismatic ? "m, m/s, N" : "rad, rad/s, N·m") << "\n";
  }
  // The ring, then every other free body (the thrown peg, the scene's free objects).
  for (const SceneBody& body : world.bodies()) {
    if (body != SceneBody::kRing && !world.is_free(body)) continue;
    const BodyState state = world.body_state(body);
    out << body.name() << ".pose: " << PoseText(state.X_WB) << "\n"
        << body.name() << ".v_mps: " << FixedList(state.v_WB) << "\n"
        << body.name() << ".w_radps: " << FixedList(state.w_WB) << "\n";
  }
  if (world.has_gripper()) {
    out << "gripper.width_m: " << Fixed(world.gripper_width_m()) << " (command " << Fixed(world.gripper_command_width_m())
        << ")\n"
        << "gripper.force_N: " << Fixed(world.gripper_force_N()) << " (limit " << Fixed(world.gripper_force_limit_N())
        << ")\n";
  }
}

std::string BodyLabel(const std::string& body, const std::string& link) { return link.empty() ? body : body + "/" + link; }

void ContactsCommand(CommandContext& c) {
  PhysicsWorld& world = c.session.RequireWorld();
  std::optional<SceneBody> filter;
  if (c.args.has("BODY")) filter = world.FindBody(c.args.word("BODY"));
  const auto contacts = world.Contacts(filter);
  std::ostream& out = c.session.out;
  out << "contacts: " << contacts.size() << " at t_s " << Fixed(world.time_s())
      << " (normal from b to a; forces = impulses / time step)\n";
  if (contacts.empty()) return;
  std::size_t width = 1;
  for (const auto& contact : contacts) {
    width = std::max({width, BodyLabel(contact.body_a, contact.link_a).size(), BodyLabel(contact.body_b, contact.link_b).size()});
  }
  out << Pad("a", width) << "  " << Pad("b", width) << "  " << Pad("point_m", 29) << "  " << Pad("normal", 20) << "  "
      << Pad("distance_m", 10, false) << "  " << Pad("normal_N", 10, false) << "  " << Pad("friction_N", 10, false)
      << "\n";
  for (const auto& contact : contacts) {
    out << Pad(BodyLabel(contact.body_a, contact.link_a), width) << "  "
        << Pad(BodyLabel(contact.body_b, contact.link_b), width) << "  " << Pad(FixedList(contact.p_W), 29) << "  "
        << Pad(FixedList(contact.normal_W, 4), 20) << "  " << Pad(Fixed(contact.distance_m), 10, false) << "  "
        << Pad(Fixed(contact.normal_force_N, 4), 10, false) << "  "
        << Pad(Fixed(contact.friction_force_W.norm(), 4), 10, false) << "\n";
  }
  double total_normal_N = 0;
  for (const auto& contact : contacts) total_normal_N += contact.normal_force_N;
  out << "total normal force_N: " << Fixed(total_normal_N, 4) << "\n";
  // Gauss-Seidel keeps friction in the Coulomb cone (|F_t| <= mu N); the direct solver bounds each
  // of its two friction directions by mu N alone (a pyramid), so its contacts can exceed the cone
  // by up to sqrt(2): say so rather than print such forces as if they were Coulomb's.
  std::size_t over = 0;
  double worst_ratio = 0.0;
  const ContactReport* worst = nullptr;
  for (const auto& contact : contacts) {
    const double limit_N = contact.friction_coefficient * contact.normal_force_N;
    const double friction_N = contact.friction_force_W.norm();
    if (friction_N > limit_N * (1.0 + 1e-6) + 1e-9) {
      ++over;
      const double ratio = limit_N > 0.0 ? friction_N / limit_N : std::numeric_limits<double>::infinity();
      if (worst == nullptr || ratio > worst_ratio) {
        worst_ratio = ratio;
        worst = &contact;
      }
    }
  }
  if (worst != nullptr) {
    out << "friction beyond the cone: " << over << " of " << contacts.size() << " contacts; the most "
        << BodyLabel(worst->body_a, worst->link_a) << " on " << BodyLabel(worst->body_b, worst->link_b) << ", "
        << Fixed(worst->friction_force_W.norm(), 4) << " N at mu N = "
        << Fixed(worst->friction_coefficient * worst->normal_force_N, 4)
        << " N (the direct solver bounds each of two friction directions by mu N: up to sqrt(2) mu N)\n";
  }
}

void SetRingVelocity(CommandContext& c) {
  PhysicsWorld& world = c.session.RequireWorld();
  BodyState state = world.body_state(SceneBody::kRing);
  state.v_WB = LinearVelocityFromArgs(c.args);
  state.w_WB = AngularVelocityFromArgs(c.args);
  world.SetBodyState(SceneBody::kRing, state);
}

void SetFriction(CommandContext& c) {
  const SceneBody body = c.session.RequireWorld().FindBody(c.args.word("BODY"));
  Session::FrictionOverride value{c.args.number("MU"), std::nullopt, std::nullopt};
  const auto& extra = c.args.words("OPTIONS");
  if (extra.size() % 2 != 0) throw InputError("expected keyword-value pairs after MU: spinning S, rolling R");
  for (std::size_t i = 0; i < extra.size(); i += 2) {
    const auto number = ParseNumber(extra[i + 1]);
    if (!number) throw InputError(ShortWord(extra[i]) + " needs a finite number, got " + QuotedWord(extra[i + 1]));
    if (extra[i] == "spinning" && !value.spinning_m) {
      value.spinning_m = *number;
    } else if (extra[i] == "rolling" && !value.rolling_m) {
      value.rolling_m = *number;
    } else {
      throw InputError("expected 'spinning S' or 'rolling R' (each at most once), got " + QuotedWord(extra[i]));
    }
  }
  c.session.RequireWorld().SetFriction(body, value.friction, value.spinning_m, value.rolling_m);
  // Spinning and rolling friction not given keep their earlier override.
  if (const auto it = c.session.friction_overrides.find(body); it != c.session.friction_overrides.end()) {
    if (!value.spinning_m) value.spinning_m = it->second.spinning_m;
    if (!value.rolling_m) value.rolling_m = it->second.rolling_m;
  }
  c.session.friction_overrides[body] = value;
}

void SetTimestep(CommandContext& c) {
  const double h = c.args.number("S");
  SimulationSettings simulation = c.session.scene ? c.session.scene->scene().simulation : SimulationSettings{};
  simulation.time_step_s = h;
  CheckSimulationSettings(simulation);
  if (c.session.world) c.session.world->SetTimeStep(h);
  if (c.session.scene) c.session.scene->SetSimulation(simulation);
  c.session.time_step_override_s = h;
}

void SetSolverIterations(CommandContext& c) {
  const long long n = c.args.integer("N");
  if (n < 1 || n > 10000) throw InputError("solver iterations must be 1..10000, got " + std::to_string(n));
  if (c.session.world) c.session.world->SetSolverIterations(static_cast<int>(n));
  c.session.physics_settings.solver_iterations = static_cast<int>(n);
}

void SetSolverThreshold(CommandContext& c) {
  const double threshold = c.args.number("T");
  if (threshold < 0) throw InputError("residual threshold must be >= 0, got " + ShortestText(threshold));
  if (c.session.world) c.session.world->SetResidualThreshold(threshold);
  c.session.physics_settings.residual_threshold = threshold;
}

void SetControl(CommandContext& c) {
  c.session.physics_settings.control =
      c.args.word("MODE") == "torque" ? ControlMode::kComputedTorque : ControlMode::kJointMotors;
  if (c.session.scene) c.session.ResetWorld();
}

void SetSolverDirect(CommandContext& c) {
  c.session.physics_settings.direct_contact_solver = c.args.word("MODE") == "on";
  if (c.session.scene) c.session.ResetWorld();
}

void SetGripperForce(CommandContext& c) { c.session.RequireWorld().SetGripperForceLimit(c.args.number("N")); }

void GripOpen(CommandContext& c) { c.session.RequireWorld().OpenGripper(); }
void GripClose(CommandContext& c) { c.session.RequireWorld().CloseGripper(); }
void GripWidth(CommandContext& c) { c.session.RequireWorld().CommandGripperWidth(c.args.number("W")); }

void Follow(CommandContext& c) {
  PhysicsWorld& world = c.session.RequireWorld();
  const auto path = c.session.ResolvePath(c.args.word("FILE"));
  const RobotModel& robot = c.session.RequireScene().robot();
  // The JSON that `export trajectory` writes, or the CSV (by the extension).
  JointTrajectory trajectory = path.extension() == ".json" ? ReadTrajectoryJson(path, robot).trajectory
                                                           : ReadTrajectoryCsv(path, robot);
  c.session.out << "following " << path.string() << ": " << trajectory.knots().size() << " knots, "
                << trajectory.num_joints() << " joints, " << Fixed(trajectory.duration_s()) << " s from t_s "
                << Fixed(world.time_s()) << "\n";
  world.FollowTrajectory(std::move(trajectory));
}

// X Y Z VX VY VZ [WX WY WZ]
std::vector<ArgSpec> LaunchArgSpecs() {
  std::vector<ArgSpec> args = {{.name = "X", .kind = ArgKind::kNumber},
                               {.name = "Y", .kind = ArgKind::kNumber},
                               {.name = "Z", .kind = ArgKind::kNumber}};
  for (ArgSpec& arg : TwistArgSpecs()) args.push_back(std::move(arg));
  return args;
}

std::string CrossingText(const std::optional<HeightCrossing>& crossing) {
  if (!crossing) return "none";
  return "t_s " + Fixed(crossing->t_s) + " p_m " + FixedList(crossing->p_W);
}

void LaunchCommand(CommandContext& c) {
  PhysicsWorld& world = c.session.RequireWorld();
  const Scene& scene = c.session.RequireScene().scene();
  BodyState start;
  start.X_WB = world.body_state(SceneBody::kRing).X_WB;
  start.X_WB.translation() = Eigen::Vector3d(c.args.number("X"), c.args.number("Y"), c.args.number("Z"));
  start.v_WB = LinearVelocityFromArgs(c.args);
  start.w_WB = AngularVelocityFromArgs(c.args);
  const double timeout_s = c.args.has("--timeout") ? c.args.number("--timeout") : kDefaultRunTimeout_s;
  const LaunchReport report = LaunchRing(world, scene, start, timeout_s);
  std::ostream& out = c.session.out;
  out << "launch.p0_m: " << FixedList(Eigen::Vector3d(start.X_WB.translation())) << "\n"
      << "launch.v0_mps: " << FixedList(start.v_WB) << "\n"
      << "launch.w0_radps: " << FixedList(start.w_WB) << "\n"
      << "peg_top_m: " << FixedList(PegTopCentre(scene.peg)) << "\n"
      << "predicted_crossing: " << CrossingText(report.predicted_crossing) << "\n"
      << "crossing: " << CrossingText(report.crossing) << "\n"
      << "predicted_landing_error_m: " << FixedOrNone(report.predicted_landing_error_m) << "\n"
      << "landing_error_m: " << FixedOrNone(report.landing_error_m) << "\n"
      << "rest: " << (report.rested ? "yes" : "no (timeout)") << " at t_s " << Fixed(report.end_time_s) << "\n"
      << "final.pose: " << PoseText(report.final_state.X_WB) << "\n"
      << "over_peg: " << (report.over_peg.over_peg ? "yes" : "no") << " (" << report.over_peg.reason << ")\n";
}

}  // namespace

void RegisterPhysicsCommands(CommandTable& table) {
  table.Add({.name = "launch ring",
             .args = LaunchArgSpecs(),
             .options = {{.name = "--timeout", .kind = ArgKind::kNumber, .value_name = "S"}},
             .summary = "throw the ring from a state, free of the gripper, and report where it lands",
             .help = std::string(
                         "Puts the ring's centre at X Y Z (m) with velocity VX VY VZ (m/s) and angular velocity\n"
                         "WX WY WZ (rad/s, default 0), keeping its orientation, and simulates until it rests\n"
                         "(or --timeout S, default 10 s). Reports the point where its centre descends through\n"
                         "the peg-top height, measured and as the integrator's exact discrete flight predicts\n"
                         "it (through the scene's air, step for step, when it is on), the landing error there\n"
                         "(distance to the peg-top centre), the final pose, and whether the ring landed over\n"
                         "the peg:\n") +
                     kOverPegDefinition,
             .handler = LaunchCommand});
  table.Add({.name = "step",
             .args = {{.name = "N", .kind = ArgKind::kInteger, .optional = true}},
             .summary = "advance the simulation N time steps (default 1)",
             .help = "Builds the physics world from the scene on first use. Prints the time afterwards.",
             .handler = StepCommand});
  table.Add({.name = "run",
             .args = {{.name = "SECONDS", .kind = ArgKind::kNumber}},
             .summary = "advance the simulation by SECONDS of simulated time",
             .help = "Steps round(SECONDS / time step) times. See also 'run until'.",
             .handler = RunCommand});
  table.Add({.name = "run until",
             .args = {{.name = "CONDITION", .kind = ArgKind::kChoice, .choices = {"rest", "landed"}},
                      {.name = "TIMEOUT_S", .kind = ArgKind::kNumber, .optional = true}},
             .summary = "advance until the ring rests or lands (default timeout 10 s)",
             .help = "rest:   the ring's speed stays below 5 mm/s and its angular speed below 0.05 rad/s\n"
                     "        for 0.2 s.\n"
                     "landed: the ring, after flying free (touching nothing), touches the peg, the platform\n"
                     "        or the ground, and not the robot.\n"
                     "Prints whether the condition was reached and the time; not reaching it is no error.",
             .handler = RunUntilCommand});
  table.Add({.name = "reset",
             .summary = "rebuild the physics world from the scene (time 0)",
             .help = "The robot starts at the scene's joint positions (as last set), the ring, peg and platform\n"
                     "at their scene poses, everything at rest. Time step, solver, control mode and friction\n"
                     "set by commands are kept. The same commands after a reset give the same numbers.",
             .handler = ResetCommand});
  table.Add({.name = "state",
             .summary = "simulation time, joint states and efforts, ring pose and velocity, gripper",
             .help = "Per joint: position, velocity and the effort the controller applied in the last step.\n"
                     "Ring: pose (centre, z along its axis), linear velocity of the centre (m/s), angular\n"
                     "velocity (rad/s), world frame; then each other free body by name (the thrown peg, the\n"
                     "scene's free objects; pose of its centre). Gripper: pad gap and its command (m),\n"
                     "squeeze force of each finger (N) and its limit.",
             .handler = StateCommand});
  table.Add({.name = "contacts",
             .args = {{.name = "BODY", .kind = ArgKind::kBody, .optional = true}},
             .summary = "contact points of the last step (optionally only those touching BODY)",
             .help = "Each contact: the two bodies (robot contacts name the link), the world point (m), the\n"
                     "unit normal from b to a, the signed distance (m, negative = penetration), the normal\n"
                     "force and the friction force magnitude (N: the solver's impulses divided by the time\n"
                     "step). BODY: robot, ring, peg, platform, ground or one of the scene's objects. Friction\n"
                     "stays within mu times the normal force (the Coulomb cone) except at contacts the direct\n"
                     "solver solves ('set solver direct'), which bound each of two friction directions alone:\n"
                     "a last line names those beyond the cone, if any.",
             .handler = ContactsCommand});
  table.Add({.name = "set ring velocity",
             .args = TwistArgSpecs(),
             .summary = "set the ring's linear (m/s) and angular (rad/s) velocity in the world",
             .help = "The angular velocity defaults to zero. Acts on the running simulation.",
             .handler = SetRingVelocity});
  table.Add({.name = "set friction",
             .args = {{.name = "BODY", .kind = ArgKind::kBody},
                      {.name = "MU", .kind = ArgKind::kNumber},
                      {.name = "OPTIONS", .optional = true, .repeated = true}},
             .summary = "set a body's sliding friction, and optionally spinning and rolling friction",
             .help = "BODY: robot, ring, peg, platform, ground or one of the scene's objects.\n"
                     "MU: the sliding friction coefficient; spinning S and rolling R are lengths in m\n"
                     "(Bullet's torsional and rolling friction). Bullet multiplies the coefficients of the\n"
                     "two bodies in contact. Kept across 'reset'; a new 'load' clears it.",
             .handler = SetFriction,
             .usage = "set friction BODY MU [spinning S] [rolling R]"});
  table.Add({.name = "set timestep",
             .args = {{.name = "S", .kind = ArgKind::kNumber}},
             .summary = "set the physics time step in seconds (1e-05 <= S <= 0.01)",
             .help = "Acts at once and is kept across 'reset' (otherwise the scene's time_step is used).",
             .handler = SetTimestep});
  table.Add({.name = "set solver iterations",
             .args = {{.name = "N", .kind = ArgKind::kInteger}},
             // The default from PhysicsSettings itself: a number typed here went stale once (50 for 200).
             .summary = "set the constraint solver's iteration cap (default " +
                        std::to_string(PhysicsSettings{}.solver_iterations) + ")",
             .help = "The solver stops earlier once its residual is below the threshold ('set solver\n"
                     "threshold', default 1e-7).",
             .handler = SetSolverIterations});
  table.Add({.name = "set solver threshold",
             .args = {{.name = "T", .kind = ArgKind::kNumber}},
             .summary = "set the solver's early-exit residual threshold (default 1e-7; 0 = never exit early)",
             .help = "Bullet's own default is 0, which runs every iteration every step.",
             .handler = SetSolverThreshold});
  table.Add({.name = "set solver direct",
             .args = {{.name = "MODE", .kind = ArgKind::kChoice, .choices = {"on", "off"}}},
             .summary = "solve robot contacts with a direct solver and pad torsional friction (rebuilds the world)",
             .help = "on: islands where the robot touches something are solved exactly by a pivoting solver,\n"
                     "    and the finger pads get the torsional friction of their contact line: the held\n"
                     "    ring neither sinks into the pads nor pivots; about 3x faster while holding\n"
                     "    (the default; Gauss-Seidel still solves a welded ideal grasp).\n"
                     "off: projected Gauss-Seidel everywhere.",
             .handler = SetSolverDirect});
  table.Add({.name = "set control",
             .args = {{.name = "MODE", .kind = ArgKind::kChoice, .choices = {"torque", "motors"}}},
             .summary = "choose how the arm tracks its reference (rebuilds the world)",
             .help = "torque: computed-torque control, τ = ID(q, q̇, q̈_ref + Kp·e + Kd·ė) with our inverse\n"
                     "        dynamics, clamped to the URDF effort limits (the default).\n"
                     "motors: Bullet joint motors with the impulse bounded by effort · time step.",
             .handler = SetControl});
  table.Add({.name = "set gripper force",
             .args = {{.name = "N", .kind = ArgKind::kNumber}},
             .summary = "set the gripper's force limit per finger (N)",
             .help = "Each finger pushes with at most this force; closing on the ring squeezes with it.",
             .handler = SetGripperForce});
  table.Add({.name = "grip open",
             .summary = "open the gripper fully",
             .help = "The fingers move apart, symmetric, force-limited.",
             .handler = GripOpen});
  table.Add({.name = "grip close",
             .summary = "close the gripper (squeezing with the force limit when it holds something)",
             .help = "The fingers close, symmetric; on the ring they squeeze with the gripper force limit.",
             .handler = GripClose});
  table.Add({.name = "grip width",
             .args = {{.name = "W", .kind = ArgKind::kNumber}},
             .summary = "move the gripper to a pad gap of W metres",
             .help = "W between the closed and the fully open gap ('state' shows the current one).",
             .handler = GripWidth});
  table.Add({.name = "follow",
             .args = {{.name = "FILE", .kind = ArgKind::kPath}},
             .summary = "follow a time-stamped joint trajectory (CSV or JSON) from now",
             .help = "Format: docs/trajectory-csv.md; FILE.json: the JSON 'export trajectory' writes. The arm\n"
                     "joints named in the file track it from the current time on; afterwards they hold its\n"
                     "last point. Run the simulation to move.",
             .handler = Follow});
}

}  // namespace ringtoss::shell
