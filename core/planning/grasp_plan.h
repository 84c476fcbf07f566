#pragma once
// Grasp selection for the thrown object (the scene's game): the ring's tube, or the peg's side.
//
// The ring (ring_over_peg): an antipodal grasp across the ring's tube. The fingers pinch the tube's two flat
// faces (the pads press along the ring's axis), with the ring's centre one major radius beyond the
// pads along the fingers (core/grasp/grasp_geometry.h). The choice left is where on the tube to
// pinch (the azimuth β, in the ring's frame, of the pinched point) and which finger goes on which
// face; a pinch point is usable only where the lower pad can pass beside the platform.
//
// Frames: W world; Ring the ring as it lies (scene); H the held-ring frame, H = Ring·Rz(β)
// (flipped: ·Rx(π)), whose +x points from the centre to the pinched tube and +z along the squeeze
// direction — the frame RingPoseBetweenPads gives for the pads; L the hand link (the fingers'
// parent), in which H is fixed while the ring is held (X_LH). Every pose goes through IK on H.
//
// The peg (peg_into_ring): the pads pinch its side, its axis along the gripper's third axis
// (core/grasp/grasp_geometry.h: PegPoseBetweenPads), at its centre. The choice is the azimuth
// β about the peg's axis from which the fingers come (H = Peg·Rz(β), flipped ·Rx(π); +x of H
// points from the peg towards the wrist, as the ring's does), nearest the robot first. Its H has
// the ring's conventions (+x towards the wrist, z vertical for an upright peg), so the throw
// planners hold either object the same way.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/ik/pose_ik.h"
#include "core/model/robot_model.h"
#include "core/scene/robot_roles.h"
#include "core/scene/scene.h"

namespace ringtoss {

struct GraspOptions {
  // The pads back off this far along the fingers, away from the ring's tube (the peg: straight up,
  // the open pads straddling it on the way down).
  double pregrasp_distance_m = 0.08;
  double lift_height_m = 0.10;        // straight up after closing
  // Horizontal clearance between a pad's footprint (a circle of its half-diagonal around the pinch
  // point) and the platform's top face.
  double platform_clearance_m = 0.01;
  // Pinch azimuths tried (rad, ring frame); empty: every 15°, nearest the robot first. A dented
  // ring is pinched at its notch (β = 0) only.
  std::vector<double> azimuths_rad;
  double ik_timeout_ms = 1000.0;  // backstop; each solve makes at most 40 attempts
  std::uint64_t rng_seed = 0;
};

struct GraspPlan {
  int hand_link = -1;
  std::vector<int> finger_q_indices;  // the gripper's two fingers (the scene's robot.gripper)
  IkFrame held_in_hand;  // H, the held object's frame, in the hand link: {hand_link, X_LH}
  double azimuth_rad = 0.0;
  bool flipped = false;
  Eigen::Isometry3d X_WHeld_grasp = Eigen::Isometry3d::Identity();     // H at the grasp
  Eigen::Isometry3d X_WHeld_pregrasp = Eigen::Isometry3d::Identity();  // H backed off
  Eigen::Isometry3d X_WHeld_lift = Eigen::Isometry3d::Identity();      // H lifted
  Eigen::VectorXd q_pregrasp, q_grasp, q_lift;  // every movable joint; fingers as in q_start
  double open_width_m = 0.0;    // pad gap commanded before the approach (fully open)
  double held_width_m = 0.0;    // the object's thickness between the pads (the ring's tube 2 r, the peg's 2 r)
  double closed_width_m = 0.0;  // commanded to squeeze (fully closed; the tube stops the fingers)
  int candidates_tried = 0;
};

// The hand link and X_LH for a ring held between the pads (independent of the finger positions).
IkFrame HeldRingFrame(const RobotModel& robot, const ResolvedRoles& roles, const Eigen::Isometry3d& X_WBase,
                      const RingSpec& ring);
// The same for a peg held across its side.
IkFrame HeldPegFrame(const RobotModel& robot, const ResolvedRoles& roles, const Eigen::Isometry3d& X_WBase);
// Both with the roles inferred from the robot (robot_roles.h).
IkFrame HeldRingFrame(const RobotModel& robot, const Eigen::Isometry3d& X_WBase, const RingSpec& ring);
IkFrame HeldPegFrame(const RobotModel& robot, const Eigen::Isometry3d& X_WBase);

// Chooses the grasp for the scene's thrown object as it lies in `scene`, seeding IK from q_start. Throws PlanError
// naming the best attempt when no candidate is reachable; InputError for bad options.
GraspPlan PlanGrasp(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                    const GraspOptions& options = {});

}  // namespace ringtoss
