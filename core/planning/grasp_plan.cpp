#include "core/planning/grasp_plan.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "core/collision/collision_model.h"
#include "core/collision/motion_clearance.h"
#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/grasp/grasp_geometry.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

// IK branches tried per candidate beyond the start's (random seeds) when the start's folds the arm.
constexpr int kBranchRetries = 8;

// Gap between the pads' inner surfaces with both fingers at `finger_q`.
double PadGapAt(const RobotModel& robot, const ResolvedRoles& roles, Eigen::VectorXd q, double finger_q) {
  for (int k : roles.finger_q_indices()) q(k) = finger_q;
  return PadGap(robot, roles, q);
}

// Horizontal distance from p to the platform's top face (0 inside it).
double DistanceToPlatformTop(const BoxSpec& platform, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_B = platform.X_WBox.inverse() * p_W;
  const Eigen::Vector2d half = 0.5 * platform.size_m.head<2>();
  const Eigen::Vector2d outside = (p_B.head<2>().cwiseAbs() - half).cwiseMax(0.0);
  return outside.norm();
}

Eigen::Isometry3d Translated(const Eigen::Isometry3d& X, const Eigen::Vector3d& d_W) {
  Eigen::Isometry3d out = X;
  out.translation() += d_W;
  return out;
}

}  // namespace

IkFrame HeldRingFrame(const RobotModel& robot, const ResolvedRoles& roles, const Eigen::Isometry3d& X_WBase,
                      const RingSpec& ring) {
  const int hand = roles.hand_link;
  const Eigen::VectorXd q = robot.nominal_positions();
  const Eigen::Isometry3d X_WHeld = RingPoseBetweenPads(robot, roles, q, X_WBase, ring);
  return IkFrame{hand, ComputeLinkPose(robot, q, hand, X_WBase).inverse() * X_WHeld};
}

IkFrame HeldPegFrame(const RobotModel& robot, const ResolvedRoles& roles, const Eigen::Isometry3d& X_WBase) {
  const int hand = roles.hand_link;
  const Eigen::VectorXd q = robot.nominal_positions();
  const Eigen::Isometry3d X_WHeld = PegPoseBetweenPads(robot, roles, q, X_WBase);
  return IkFrame{hand, ComputeLinkPose(robot, q, hand, X_WBase).inverse() * X_WHeld};
}

IkFrame HeldRingFrame(const RobotModel& robot, const Eigen::Isometry3d& X_WBase, const RingSpec& ring) {
  return HeldRingFrame(robot, ResolveRobotRoles(robot, RobotRoles{}), X_WBase, ring);
}

IkFrame HeldPegFrame(const RobotModel& robot, const Eigen::Isometry3d& X_WBase) {
  return HeldPegFrame(robot, ResolveRobotRoles(robot, RobotRoles{}), X_WBase);
}

GraspPlan PlanGrasp(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                    const GraspOptions& options) {
  if (!(options.pregrasp_distance_m > 0.0) || !std::isfinite(options.pregrasp_distance_m)) {
    throw InputError("grasp: pregrasp distance must be > 0 m");
  }
  if (!(options.lift_height_m >= 0.0) || !std::isfinite(options.lift_height_m)) {
    throw InputError("grasp: lift height must be >= 0 m");
  }
  if (q_start.size() != robot.num_positions() || !q_start.allFinite()) {
    throw InputError("grasp: the start configuration needs " + std::to_string(robot.num_positions()) +
                     " finite joint positions");
  }
  const ResolvedRoles roles = ResolveRobotRoles(robot, scene.robot.roles);
  const bool peg_game = scene.game == Game::kPegIntoRing;
  const char* const thrown = ThrownObjectName(scene.game);
  GraspPlan plan;
  plan.held_in_hand = peg_game ? HeldPegFrame(robot, roles, scene.robot.X_WBase)
                               : HeldRingFrame(robot, roles, scene.robot.X_WBase, scene.ring);
  plan.hand_link = plan.held_in_hand.link;
  plan.finger_q_indices = roles.finger_q_indices();
  const JointLimits& finger_limits = robot.joints()[roles.fingers[0].joint].limits;
  plan.open_width_m = PadGapAt(robot, roles, q_start, finger_limits.upper);
  plan.closed_width_m = PadGapAt(robot, roles, q_start, finger_limits.lower);
  plan.held_width_m = 2.0 * (peg_game ? scene.peg.radius_m : scene.ring.minor_radius_m);
  if (plan.held_width_m >= plan.open_width_m) {
    throw PlanError(PlanFailure::kOther, std::string(peg_game ? "the peg (" : "the ring's tube (") + ShortestText(plan.held_width_m) +
                    " m thick) does not fit between the open pads (" + ShortestText(plan.open_width_m) + " m)");
  }

  // Candidate azimuths, nearest the robot's base first (shorter reach, more of the workspace left
  // for the throw). The ring: where the lower pad can pass beside the platform; the peg: every
  // direction (the pads pinch it above the platform, checked below).
  const Eigen::Isometry3d& X_WObject = peg_game ? scene.peg.X_WCylinder : scene.ring.X_WRing;
  const double R = scene.ring.major_radius_m;
  const double pad_reach_m = PadReach(robot, roles);
  // Beside the platform any corner of the pad counts, not only its reach along its axes.
  const double pad_footprint_m = PadFootprintRadius(robot, roles);
  std::vector<double> azimuths = options.azimuths_rad;
  if (!peg_game && scene.ring.profile == RingProfile::kDented) {
    azimuths = {0.0};
  } else if (azimuths.empty()) {
    for (int k = 0; k < 24; ++k) azimuths.push_back(k * std::numbers::pi / 12.0);
  }
  struct Candidate {
    double azimuth_rad;
    double base_distance_m;
  };
  std::vector<Candidate> candidates;
  const Eigen::Vector3d p_WBase = scene.robot.X_WBase.translation();
  const Eigen::Vector3d up_W = scene.gravity_W.norm() > 0.0 ? Eigen::Vector3d(-scene.gravity_W.normalized())
                                                            : Eigen::Vector3d::UnitZ();
  if (peg_game) {
    // The pads (each reaching pad_reach_m around their centre) must pinch the peg clear of the
    // platform's top when the peg stands over it.
    const Eigen::Vector3d p_WPeg = X_WObject.translation();
    const Eigen::Vector3d p_BPeg = scene.platform.X_WBox.inverse() * p_WPeg;
    const double above_top_m = p_BPeg.z() - 0.5 * scene.platform.size_m.z();
    if (DistanceToPlatformTop(scene.platform, p_WPeg) == 0.0 && above_top_m >= 0.0 &&
        above_top_m < pad_reach_m + options.platform_clearance_m) {
      throw PlanError(PlanFailure::kOutOfReach, "the peg's centre is " + ShortestText(above_top_m) + " m above the platform's top: the pads reach " +
                      ShortestText(pad_reach_m) + " m around it and need " + ShortestText(options.platform_clearance_m) +
                      " m clearance (use a longer peg)");
    }
  }
  for (double beta : azimuths) {
    if (!std::isfinite(beta)) throw InputError("grasp: azimuths must be finite");
    if (peg_game) {
      // Where the wrist comes from: along +x of H, one pad length out.
      const Eigen::Vector3d p_WWrist = X_WObject * Eigen::Vector3d(2.0 * pad_reach_m * std::cos(beta),
                                                                   2.0 * pad_reach_m * std::sin(beta), 0.0);
      candidates.push_back({beta, (p_WWrist - p_WBase).head<2>().norm()});
      continue;
    }
    const Eigen::Vector3d p_WPinch = X_WObject * Eigen::Vector3d(R * std::cos(beta), R * std::sin(beta), 0.0);
    if (DistanceToPlatformTop(scene.platform, p_WPinch) < pad_footprint_m + options.platform_clearance_m) continue;
    candidates.push_back({beta, (p_WPinch - p_WBase).head<2>().norm()});
  }
  if (candidates.empty()) {
    throw PlanError(PlanFailure::kClearance, "no pinch point on the ring's tube leaves room for the pads beside the platform (each pad reaches " +
                    ShortestText(pad_footprint_m) + " m around the pinch point, plus " +
                    ShortestText(options.platform_clearance_m) + " m clearance)");
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.base_distance_m < b.base_distance_m - 1e-12; });

  PoseIkSolver solver(robot, plan.held_in_hand, scene.robot.X_WBase);
  PoseIkOptions ik;
  ik.timeout_ms = options.ik_timeout_ms;
  ik.max_attempts = 40;  // a fixed count, not the clock, decides: the same grasp on a busy machine
  ik.rng_seed = options.rng_seed;
  ik.seed = IkSeed::kCurrent;
  double best_error_m = std::numeric_limits<double>::infinity();
  std::string best_description = "none";
  const CollisionModel collision_model(scene, robot);
  ConfigurationQuery self_only;
  self_only.scene = false;
  self_only.thrown = false;
  for (const Candidate& c : candidates) {
    for (bool flipped : {false, true}) {
      ++plan.candidates_tried;
      Eigen::Isometry3d X_WHeld = X_WObject * Eigen::AngleAxisd(c.azimuth_rad, Eigen::Vector3d::UnitZ());
      if (flipped) X_WHeld = X_WHeld * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX());
      // The ring: the fingers point along −x of H (from the pinch towards its centre): back off
      // along +x. The peg: come down onto it from above, the open pads straddling it all the way
      // (backing off sideways, the hand's move to the pregrasp sweeps into the standing peg).
      const Eigen::Vector3d approach_W = peg_game ? up_W : Eigen::Vector3d(X_WHeld.linear().col(0));
      const Eigen::Isometry3d X_WPre = Translated(X_WHeld, options.pregrasp_distance_m * approach_W);
      const Eigen::Isometry3d X_WLift = Translated(X_WHeld, options.lift_height_m * Eigen::Vector3d::UnitZ());
      // IK seeded from the start first; where that branch folds the arm onto itself (a 6-joint
      // wrist can), from random seeds, the pregrasp's branch carried through grasp and lift.
      std::optional<PoseIkResult> pre, grasp, lift;
      for (int branch = 0; branch <= kBranchRetries && !lift; ++branch) {
        PoseIkOptions branch_ik = ik;
        if (branch > 0) {
          branch_ik.seed = IkSeed::kRandom;
          branch_ik.rng_seed = options.rng_seed + static_cast<std::uint64_t>(branch);
        }
        const PoseIkResult p = solver.Solve(X_WPre, q_start, branch_ik);
        if (!p.solved) {
          if (p.position_error_m < best_error_m) {
            best_error_m = p.position_error_m;
            best_description = "pregrasp at azimuth " + FixedText(c.azimuth_rad * 180.0 / std::numbers::pi, 1) +
                               " deg: " + ShortestText(p.position_error_m) + " m, " +
                               ShortestText(p.orientation_error_rad) + " rad off";
          }
          if (branch == 0) break;  // unreachable from the start: not a matter of the branch
          continue;
        }
        const PoseIkResult g = solver.Solve(X_WHeld, p.q, ik);
        const PoseIkResult l = g.solved ? solver.Solve(X_WLift, g.q, ik) : g;
        if (!g.solved || !l.solved) {
          const PoseIkResult& failed = g.solved ? l : g;
          if (failed.position_error_m < best_error_m) {
            best_error_m = failed.position_error_m;
            best_description = std::string(g.solved ? "lift" : "grasp") + " at azimuth " +
                               FixedText(c.azimuth_rad * 180.0 / std::numbers::pi, 1) + " deg: " +
                               ShortestText(failed.position_error_m) + " m, " +
                               ShortestText(failed.orientation_error_rad) + " rad off";
          }
          break;  // out of reach: not a matter of the branch
        }
        std::string folded;
        for (const Eigen::VectorXd* q : {&p.q, &g.q, &l.q}) {
          const ClearanceEvent e = ConfigurationClearance(collision_model, robot, *q, scene.robot.X_WBase, self_only);
          if (folded.empty() && e.found() && e.distance_m < scene.min_clearance_m) {
            folded = e.name_a + " within " + FixedText(e.distance_m) + " m of " + e.name_b;
          }
        }
        if (!folded.empty()) {
          if (best_description == "none") {
            best_description = "grasp at azimuth " + FixedText(c.azimuth_rad * 180.0 / std::numbers::pi, 1) +
                               " deg brings " + folded;
          }
          continue;
        }
        pre = p;
        grasp = g;
        lift = l;
      }
      if (!lift) continue;
      plan.azimuth_rad = c.azimuth_rad;
      plan.flipped = flipped;
      plan.X_WHeld_grasp = X_WHeld;
      plan.X_WHeld_pregrasp = X_WPre;
      plan.X_WHeld_lift = X_WLift;
      plan.q_pregrasp = pre->q;
      plan.q_grasp = grasp->q;
      plan.q_lift = lift->q;
      return plan;
    }
  }
  throw PlanError(PlanFailure::kOutOfReach, std::string("no grasp of the ") + thrown + " is reachable (" + std::to_string(plan.candidates_tried) +
                  " candidates tried; closest: " + best_description + ")");
}

}  // namespace ringtoss
