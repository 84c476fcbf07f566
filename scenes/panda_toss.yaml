# ringtoss scene: a Franka Emika Panda with the Franka Hand picks the ring off a platform and
# throws it over a peg (the default scene's game; scenes/ring_toss.yaml documents the format).
#
# Placement: the default scene's ring, platform and peg, checked against the Panda's reach; the
# base at the origin turned 60 deg about z (joint 1 at -60 deg faces +x). Joint 1's range is
# +-166 deg, narrower than the iiwa's +-170: unturned, the throw's run-up (up to half a turn back
# from the release) ran into the range's lower end; turned, the same world motion sits 60 deg
# further inside it. Joint 1 turns about a vertical axis at the base (velocity limit 2.175 rad/s,
# acceleration 15 rad/s²). The planner tries ring-centre circles of radius 0.45 .. 0.75 m at
# 0.6 .. 1.0 m up, slowest joint rate first; the Panda (0.855 m from the shoulder at 0.333 m to
# the flange) holds the ring level with the hand horizontal out to about 0.65 m. A peg 0.70 m from
# the axis at 0.25 m top height needs, for a 0.65 m circle released at 0.70 m,
# v = sqrt(0.70² - 0.65²) / 0.303 s = 0.86 m/s, joint 1 at 1.32 rad/s: 61 % of its limit.
# The hand's 80 mm stroke opens 10 mm either side of the 60 mm tube; the fingertip pads reach
# 10 mm around the pinch point (20 mm long), so a pinch point beside the 0.08 m beam clears it.
# Each finger is 15 g: the world's finger loop is taken implicit in the step (core/physics/
# finger_loop.h; the explicit one chattered at the force limit after the release and swung back
# onto the ring 8 ms later), so the released fingers open smoothly, trailing their reference by
# c/k = 20 ms, and the planner checks the follow-through with that opening from the release on.

robot:
  urdf: models/panda_hand.urdf
  base:
    xyz: [0, 0, 0]
    rpy_deg: [0, 0, 60]
  # Franka's "ready" pose: the hand pointing down at (0.307, 0, 0.487) m (its TCP), clear of the
  # platform and the ring; the hand fully open.
  initial_positions_deg:
    panda_joint1: -60  # facing +x (the base is turned 60 deg)
    panda_joint2: -45
    panda_joint3: 0
    panda_joint4: -135
    panda_joint5: 0
    panda_joint6: 90
    panda_joint7: 45
    panda_finger_joint1: 0.04  # m: fully open (panda_finger_joint2 follows it)
  # rad/s² (Franka's published limits for the Panda); the finger m/s² assumed.
  acceleration_limits:
    panda_joint1: 15
    panda_joint2: 7.5
    panda_joint3: 10
    panda_joint4: 12.5
    panda_joint5: 15
    panda_joint6: 20
    panda_joint7: 20
    panda_finger_joint1: 5.0
  gripper_force_limit: 40  # N (the hand's continuous force is 70 N)
  tool_frame: panda_tcp
  # Roles: the arm chain, the gripper's fingers and pads, the joint that throws (circular throw)
  # and the joint that swings the elbow (the redundancy: other IK branches are seeded by turning it).
  arm: {base_link: panda_link0, tip_link: panda_link8}
  gripper:
    finger_joints: [panda_finger_joint1, panda_finger_joint2]
    pad_links: [panda_leftfinger, panda_rightfinger]
  throw_joints: [panda_joint1]
  elbow_joint: panda_joint3
  # As Drake's Panda model and Franka's own self-collision model: the wrist's primitives overlap
  # where the real links cannot touch.
  allowed_collisions:
    - [panda_link5, panda_link7]
    - [panda_link6, panda_hand]

# The study's ring: 0.10 m / 0.03 m torus, 1 g, friction 1.
ring:
  major_radius: 0.10
  minor_radius: 0.03
  mass: 0.001
  friction: 1.0
  profile: round
  pose:
    xyz: [0.6, 0, 0.43]  # platform top 0.40 + minor radius 0.03
    rpy_deg: [0, 0, 0]

platform:
  size: [0.3, 0.08, 0.4]
  friction: 1.0
  pose:
    xyz: [0.6, 0, 0.2]  # standing on the ground; top at 0.40 m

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
