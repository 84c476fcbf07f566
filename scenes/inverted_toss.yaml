# ringtoss inverted game (the study's §V end): the iiwa 14 + WSG 50 picks a small peg off the
# platform and throws it into a ring lying on the floor.
#
# Same format as scenes/ring_toss.yaml (full reference: docs/scene-format.md), with
#   game: peg_into_ring      the peg is thrown; the ring lies static (no ring.mass),
#                            the peg is a free body and needs peg.mass (kg, > 0)
#
# Placement (robot base at the origin, facing +x)
# -----------------------------------------------
# The peg (radius 0.015 m, length 0.12 m, 20 g) stands upright on the platform beam, its centre
# 0.06 m above the top. The pads pinch its side at the centre, fingers horizontal, so its axis runs
# along the gripper's third axis. The throw is the default scene's: a circle swept by joint 1, the
# peg upright, released level. Its goal is the ring's centre at the ring's top height (0.06 m):
# the peg's centre of mass passes it, the peg's bottom then at the floor inside the hole (radius
# 0.07 m). The ring lies flat on the floor at +y, 0.70 m from the base axis.

game: peg_into_ring

robot:
  urdf: models/iiwa14_wsg50.urdf
  base:
    xyz: [0, 0, 0]
    rpy_deg: [0, 0, 0]
  # Elbow bent, gripper pointing down at (0.40, 0, 0.585) m, clear of the platform and the peg.
  initial_positions_deg:
    iiwa_joint_1: 0
    iiwa_joint_2: 0
    iiwa_joint_3: 0
    iiwa_joint_4: -90
    iiwa_joint_5: 0
    iiwa_joint_6: 90
    iiwa_joint_7: 0
    wsg_finger_left_joint: 0.055   # m: fully open
    wsg_finger_right_joint: 0.055  # m
  # rad/s² (KUKA iiwa 14, as in Drake's model); fingers m/s² (assumed: the WSG 50 model has none).
  acceleration_limits:
    iiwa_joint_1: 8.57
    iiwa_joint_2: 8.57
    iiwa_joint_3: 8.74
    iiwa_joint_4: 11.36
    iiwa_joint_5: 12.23
    iiwa_joint_6: 15.72
    iiwa_joint_7: 15.72
    wsg_finger_left_joint: 5.0
    wsg_finger_right_joint: 5.0
  gripper_force_limit: 40  # N, Drake's default for the WSG 50
  tool_frame: wsg_grasp_frame
  # Roles: the arm chain, the gripper's fingers and pads, the joint that throws (circular throw)
  # and the joint that swings the elbow (the redundancy: other IK branches are seeded by turning it).
  arm: {base_link: iiwa_link_0, tip_link: iiwa_link_7}
  gripper:
    finger_joints: [wsg_finger_left_joint, wsg_finger_right_joint]
    pad_links: [wsg_finger_left, wsg_finger_right]
  throw_joints: [iiwa_joint_1]
  elbow_joint: iiwa_joint_3
  # The planner never checks these against each other (as an SRDF's disable_collisions): link 5's
  # primitive cylinder (Drake's, r 0.07 m) is fatter near joint 6 than the real wrist housing, so
  # the flange's cylinder "enters" it at ordinary wrist angles (-2.5 mm at the default throw's
  # posture); KUKA limits joint 6 to +-120 deg so that the real ones cannot touch.
  allowed_collisions:
    - [iiwa_link_5, iiwa_link_7]

# The study's ring, lying flat on the floor (static in this game).
ring:
  major_radius: 0.10
  minor_radius: 0.03
  friction: 1.0
  profile: round
  pose:
    xyz: [0, 0.70, 0.03]  # on the ground: centre one minor radius up; top at 0.06 m
    rpy_deg: [0, 0, 0]

platform:
  size: [0.3, 0.08, 0.4]
  friction: 1.0
  pose:
    xyz: [0.6, 0, 0.2]  # standing on the ground; top at 0.40 m

peg:
  radius: 0.015
  length: 0.12
  mass: 0.02
  friction: 1.0
  pose:
    xyz: [0.6, 0, 0.46]  # standing on the platform: top 0.40 + half its length 0.06
    rpy_deg: [0, 0, 0]

ground:
  enabled: true
  height: 0.0
  friction: 1.0

gravity: [0, 0, -9.81]
time_step: 0.001
