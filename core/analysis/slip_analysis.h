#pragma once
// Slip analysis of a planned toss (the study's §VI question: when does the ring slide in, or out
// of, the grasp?). Along the plan, from the end of the close to the release, the wrench the two
// finger pads must apply to keep the held object (the ring, or the peg in peg_into_ring) fixed in
// the hand — its inertial and gravity load — against what two pad contacts can give.
//
// Frame C, the pinch frame, fixed in the hand: origin midway between the pads, z along the squeeze
// (from the first finger to the second), x against the fingers' pointing (for the ring: from its
// centre towards the pinched tube, 0.1 m away), y = z × x (along the pads' contact line with the
// tube). For the ring C is the held frame H moved to the pinch.
//
// Demand (what the pads apply to the object, about C's origin, in C): F = m (a_cm − g) and
// M = I α + ω × I ω + (p_cm − p_C) × F. The lever p_cm − p_C is the ring's major radius: any force
// across it (the circular throw's centripetal pull, the run-up's push) needs a moment about the
// pinch, and the part of it about the squeeze axis (M_z) only torsional friction can give.
//
// Capacity of two contacts at z = ∓d/2 with normal forces N_1,2 = F_grip ± F_z/2 (force-limited
// fingers squeezing with F_grip each, the gear passing the difference), sliding coefficient μ and
// torsional friction s (a length, Bullet's spinning friction: |τ| <= s·N per pad, which is how the
// direct contact solver bounds its torsional rows), as the simulator gives them:
//   sliding  |F_xy| / (2 μ F_grip)            the pads' friction together against the in-plane force
//   torsion  |M_z| / (2 s F_grip)             torsional friction about the squeeze axis
//   tilt     |M_xy| / (μ d F_grip)            opposite friction forces at the two pads (a couple
//                                             over the object's thickness d) against the moment
//                                             across the squeeze axis; the pressure spread along
//                                             the contact line is left out (Bullet has one point
//                                             per pad), which is conservative
//   squeeze  |F_z| / (2 F_grip)               a pad would lift off at 1
// Combined: the demand split between the pads (friction forces from F_xy and M_xy, torsion in
// proportion to N_i) and per pad |f_i| / (μ N_i) + |τ_i| / (s N_i) <= 1. This linear interaction
// lies inside every convex limit surface with those intercepts (a real patch's ellipsoid, and the
// solver's box, which bounds force and torsion separately), and one feasible split of the load
// proves the grasp holds: the check is conservative. margin = 1 − the larger pad's value; slip is
// predicted where the margin < 0. A zero capacity against a demand above 1e-4 of the object's
// weight (or its moment over the lever) gives an infinite ratio (margin −inf).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/model/robot_model.h"
#include "core/physics/physics_world.h"
#include "core/planning/toss_plan.h"
#include "core/scene/scene.h"

namespace ringtoss {

struct GraspContactModel {
  double grip_force_N = 40.0;          // each pad's squeeze (the gripper's force limit)
  double friction = 1.0;               // sliding coefficient of a pad's contact (combined)
  double spinning_friction_m = 0.005;  // torsional friction of a pad's contact (combined), m
  double pad_separation_m = 0.06;      // d: between the two contacts (the held object's thickness)
  double pad_width_m = 0.02;           // the pad's contact line (for the line-contact value μ·L/4)
};

// Bullet's combination of two bodies' coefficients (btManifoldResult): friction f_a·f_b, spinning
// s_a·f_b + s_b·f_a, each clamped to 10.
double CombinedFriction(const ContactCoefficients& a, const ContactCoefficients& b);
double CombinedSpinningFriction(const ContactCoefficients& a, const ContactCoefficients& b);

// What the world applies now to a pad's contact with the thrown object: its gripper force limit,
// the combined coefficients of a pad and the object, the plan's held width and the pad's width.
GraspContactModel ContactModelFromWorld(const PhysicsWorld& world, const TossPlan& plan);

// The load at one instant, split into the gravity part and the inertial part so that the same path
// run slower (time stretched by c: every inertial term scales by 1/c²) costs no recomputation.
struct GraspDemand {
  double t_s = 0.0;  // plan time
  std::string phase;
  Eigen::Vector3d inertial_force_C_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravity_force_C_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d inertial_moment_C_Nm = Eigen::Vector3d::Zero();  // about C's origin
  Eigen::Vector3d gravity_moment_C_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_C_N(double inertial_scale = 1.0) const {
    return gravity_force_C_N + inertial_scale * inertial_force_C_N;
  }
  Eigen::Vector3d moment_C_Nm(double inertial_scale = 1.0) const {
    return gravity_moment_C_Nm + inertial_scale * inertial_moment_C_Nm;
  }
};

struct GraspDemands {
  double mass_kg = 0.0;
  double gravity_mps2 = 0.0;  // |g|
  double lever_m = 0.0;       // |p_cm − p_C|
  double sample_period_s = 0.0;
  std::vector<GraspDemand> samples;
};

struct SlipAnalysisOptions {
  double sample_period_s = 0.0;  // 0: the plan's time step
};

// The demand from the end of the plan's "close" segment to its release instant, every
// sample_period_s (and at the release). The plan's q, q̇, q̈ through the hand's forward
// kinematics (core/kinematics/link_motion.h). Throws InputError for a period that is not > 0 and
// <= 1 s, or a plan without a close segment or that does not fit the robot.
GraspDemands ComputeGraspDemands(const TossPlan& plan, const RobotModel& robot, const Scene& scene,
                                 const SlipAnalysisOptions& options = {});

enum class SlipComponent { kSliding, kTorsion, kTilt, kSqueeze };
const char* SlipComponentName(SlipComponent component);  // "sliding" | "torsion" | "tilt" | "squeeze"

struct SlipSample {
  double t_s = 0.0;
  std::string phase;
  Eigen::Vector3d force_C_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_C_Nm = Eigen::Vector3d::Zero();
  // Demand over capacity of each component (file comment), and the combined check.
  double sliding = 0.0, torsion = 0.0, tilt = 0.0, squeeze = 0.0;
  double combined = 0.0;
  double margin = 1.0;  // 1 − combined
  SlipComponent critical = SlipComponent::kSliding;  // the largest of the four ratios
};

struct SlipCapacity {
  double sliding_N = 0.0;   // 2 μ F
  double torsion_Nm = 0.0;  // 2 s F
  double tilt_Nm = 0.0;     // μ d F
  double squeeze_N = 0.0;   // 2 F
};

struct SlipAnalysis {
  GraspContactModel contact;
  SlipCapacity capacity;
  double inertial_scale = 1.0;
  double sample_period_s = 0.0;
  std::vector<SlipSample> samples;
  // The smallest margin and its sample (the first, on ties).
  double min_margin = 1.0;
  int min_margin_sample = -1;
  std::optional<double> onset_time_s;  // the first sample with margin < 0 (predicted slip onset)
  int onset_sample = -1;
};

// Demand against capacity at every sample; the inertial part of the demand scaled by
// inertial_scale (1: the plan as it is). Throws InputError for negative or non-finite contact
// values, or no samples.
SlipAnalysis EvaluateSlip(const GraspDemands& demands, const GraspContactModel& contact, double inertial_scale = 1.0);

// One change at a time: the value of a contact parameter (or the inertial scale) at which the
// smallest margin reaches 0, by bisection; nullopt when none in the range searched (grip force,
// friction up to 1e6; spinning friction up to 1e3 m; acceleration scale in [0, 1e6], assuming
// the margin falls as the inertial load grows). Values above it keep the grasp (below, for the
// acceleration scale).
enum class SlipKnob { kGripForce, kFriction, kSpinningFriction, kAcceleration };
const char* SlipKnobName(SlipKnob knob);  // "grip_force_N" | "friction" | "spinning_friction_m" | "acceleration_scale"
std::optional<double> SlipThreshold(const GraspDemands& demands, const GraspContactModel& contact, SlipKnob knob);

}  // namespace ringtoss
