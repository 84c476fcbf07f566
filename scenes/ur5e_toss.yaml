# ringtoss scene: a Universal Robots UR5e with a two-finger parallel gripper (the Robotiq 2F-85's
# numbers) picks the ring off a platform and throws it over a peg (the default scene's game;
# scenes/ring_toss.yaml documents the format).
#
# Placement (robot base at the origin; turned 180 deg about z so that the UR's zero pose, the arm
# stretched along its -x, reaches along +x): the default scene's peg; the platform and ring moved
# 0.05 m nearer the base and 0.02 m to +y. Why: with the UR's wrist offsets (0.1333 m along wrist
# 1's axis) a gripper pointing along the throw's tangent to the wrong side of the arm folds back
# into wrist_1_link. The release IK starts from the lift posture: with the fingers towards -y there
# (the 120 deg pinch point, nearest the base when the ring sits on the x axis) it found only such
# folded releases; off the axis to +y the 240 deg point (fingers towards +y) is the nearest, and
# from it IK finds an unfolded release (clockwise, 1.50 rad/s). At x 0.6 the forearm's sweep passed
# the platform 17 µm inside the 0.01 m clearance; at 0.55 it clears. The shoulder pan joint turns
# about a vertical axis at the base (velocity limit 3.14 rad/s). The planner tries ring-centre
# circles of radius 0.45 .. 0.75 m at 0.6 .. 1.0 m up, slowest joint rate first. A peg 0.70 m from
# the axis at 0.25 m top height needs, for a 0.65 m circle released at 0.70 m, v = sqrt(0.70² -
# 0.65²) / 0.303 s = 0.86 m/s, the pan joint at 1.32 rad/s: 42 % of its limit. The gripper's 85 mm
# stroke opens 12.5 mm either side of the 60 mm tube; its pads reach 20 mm around the pinch point,
# so a pinch point beside the 0.08 m beam clears it. The arm has 6 joints: no null space, so no
# elbow joint is named (wrist_1_joint or wrist_2_joint named there, at the old placement, still left
# no plan); the release posture is the one IK finds from the lift. The 20 g fingers chattered after
# the release with the explicit finger loop; implicit (core/physics/finger_loop.h) they open
# smoothly, trailing their reference by c/k = 20 ms. With that opening the planner finds no
# drop-away that keeps the fingers off the flying ring (the best: gripper_finger_left 0.3 mm into it
# 83 ms after the release; the old run touched it there, 74 ms after), so this scene plans no toss.

robot:
  urdf: models/ur5e_gripper.urdf
  base:
    xyz: [0, 0, 0]
    rpy_deg: [0, 0, 180]
  # Forearm raised 30 deg, gripper pointing down at (0.439, 0.133, 0.537) m, clear of the platform
  # and the ring; the gripper fully open.
  initial_positions_deg:
    shoulder_pan_joint: 0
    shoulder_lift_joint: -90
    elbow_joint: 60
    wrist_1_joint: -60
    wrist_2_joint: -90
    wrist_3_joint: 0
    gripper_finger_left_joint: 0.0425   # m: fully open
    gripper_finger_right_joint: 0.0425  # m
  # rad/s²: Universal Robots publish no joint acceleration limits; assumed. Fingers m/s² assumed.
  # The pan joint's 15 (the Panda's joint 1): at 10 the follow-through stops it too gently to pull
  # the open fingers off the flying ring (every drop-away within -0.95 mm of it).
  acceleration_limits:
    shoulder_pan_joint: 15
    shoulder_lift_joint: 10
    elbow_joint: 10
    wrist_1_joint: 10
    wrist_2_joint: 10
    wrist_3_joint: 10
    gripper_finger_left_joint: 5.0
    gripper_finger_right_joint: 5.0
  gripper_force_limit: 40  # N (the 2F-85 grips with 20 .. 235 N)
  tool_frame: gripper_tcp
  # Roles: the arm chain, the gripper's fingers and pads, the joint that throws (circular throw).
  arm: {base_link: base_link, tip_link: tool0}
  gripper:
    finger_joints: [gripper_finger_left_joint, gripper_finger_right_joint]
    pad_links: [gripper_finger_left, gripper_finger_right]
  throw_joints: [shoulder_pan_joint]

# The study's ring: 0.10 m / 0.03 m torus, 1 g, friction 1.
ring:
  major_radius: 0.10
  minor_radius: 0.03
  mass: 0.001
  friction: 1.0
  profile: round
  pose:
    xyz: [0.55, 0.02, 0.43]  # platform top 0.40 + minor radius 0.03
    rpy_deg: [0, 0, 0]

platform:
  size: [0.3, 0.08, 0.4]
  friction: 1.0
  pose:
    xyz: [0.55, 0.02, 0.2]  # standing on the ground; top at 0.40 m

peg:
  radius: 0.02
  length: 0.25
  friction: 1.0
  pose:
    xyz: [0, 0.70, 0.125]  # standing on the ground; top at 0.25 m

ground:
  enabled: true
  height: 0.0
  friction: 1.0

gravity: [0, 0, -9.81]
time_step: 0.001
