# ringtoss default scene: the iiwa 14 + WSG 50 picks a ring off a platform and throws it over a peg.
#
# Scene file format (full reference: docs/scene-format.md)
# -------------------------------------------------------
# World frame W: z up, metres. Key names are plain; each key has one fixed SI unit, given below.
# Only the *_deg keys take degrees. Unknown keys, duplicate keys, wrong types, NaN/.inf and
# out-of-range values are errors ("FILE:LINE: KEYPATH message"). (req) = required.
#
#   game:                    ring_over_peg | peg_into_ring              default: ring_over_peg
#                            (peg_into_ring: the peg is thrown into the static ring;
#                            then peg.mass is required and ring.mass not allowed)
#   robot: (req)
#     urdf: (req)            robot description, path relative to this file
#     base:                  pose of the URDF root link in W            default: identity
#     initial_positions:     {joint: value} rad (revolute), m (prismatic); unlisted joints 0
#     initial_positions_deg: same, revolute joints in deg (prismatic still in m);
#                            give at most one of the two maps
#     acceleration_limits:   {joint: value} rad/s² or m/s², > 0         default: unlimited
#     gripper_force_limit:   N, > 0                                     default: 40
#     tool_frame:            link used by fk/jacobian/ik                default: the URDF's last link
#     allowed_collisions:    [[link, link], ...] pairs the planner never checks (show collisions)
#     arm:                   {base_link: link, tip_link: link}: the arm is the chain between
#                            (its movable joints); default: the URDF root to the fingers' link
#     gripper:               finger_joints: [joint, joint] (req in gripper): two prismatic joints
#                            on one link, opening in opposite directions (one may <mimic> the
#                            other 1:1); pad_links: [link, link]: each finger's pad carrier (its
#                            child link or one fixed to it), the pad its collision shape nearest
#                            the other finger (box, cylinder, sphere or capsule)
#                            default: the only two prismatic joints, their child links
#     throw_joints:          [joint, ...] revolute arm joints the circular throw turns, tried in
#                            order                                      default: the arm's first
#     elbow_joint:           an arm joint turned to seed other IK branches   default: none
#                            (no role key given: all inferred; a robot without a gripper loads)
#   ring: (req)              a torus; frame at its centre, z along its axis
#     major_radius: (req)    m, > 0: ring axis to tube centre
#     minor_radius: (req)    m, > 0, < major_radius: tube radius
#     mass: (req)            kg, > 0 (ring_over_peg only)
#     friction:              sliding coefficient, >= 0                  default: 1
#     spinning_friction:     m, >= 0 (torsional, Bullet's convention)   default: 0
#     rolling_friction:      m, >= 0                                    default: 0
#     profile:               round | flat | dented                      default: round
#     pose: (req)            pose of the ring frame in W
#   platform: (req)          a static box; frame at its centre
#     size: (req)            [x, y, z] m, each > 0 (full extents)
#     friction:              >= 0                                       default: 1
#     pose: (req)
#   peg: (req)               a cylinder (static unless thrown); frame at its centre, z along its axis
#     radius: (req)          m, > 0
#     length: (req)          m, > 0
#     mass:                  kg, > 0 (peg_into_ring only, and required there)
#     friction:              >= 0                                       default: 1
#     pose: (req)
#   ground:                  the plane z = height
#     enabled:               true | false                               default: true
#     height:                m                                          default: 0
#     friction:              >= 0                                       default: 1
#   gravity:                 [x, y, z] m/s²                             default: [0, 0, -9.81]
#   time_step:               s, > 0 and <= 0.1                          default: 0.001
#   planning:
#     min_clearance:         m, >= 0, <= 1: the robot's closest approach to the scene, itself and
#                            the held object (fingers excepted)          default: 0.01
#   air:                     off without this section (the study's vacuum); docs/air.md
#     enabled:               true | false                               default: true
#     density:               kg/m³, 0..2000                             default: 1.204
#     viscosity:             Pa·s (dynamic), 0..1                       default: 1.81e-5
#     model:                 ellipsoid (MuJoCo's, per collision piece)  default: ellipsoid
#     coefficients:          {blunt_drag: 0.5, slender_drag: 0.25, angular_drag: 1.5,
#                            kutta_lift: 1.0, magnus_lift: 1.0} (defaults), each 0..10
#   objects:                 a list of extra bodies (none by default), each a map:
#     name: (req)            one word (letters, digits, _ -), unique, not robot/ring/peg/platform/ground
#     shape: (req)           box | cylinder | sphere; frame at its centre (a cylinder's z its axis)
#     size:                  box (req): [x, y, z] m, each > 0 (full extents)
#     radius, length:        cylinder (req): m, > 0; sphere: radius (req) only
#     mass:                  kg, >= 0; 0 or absent: static, else a free solid body   default: 0
#     friction:              >= 0                                       default: 1
#     pose: (req)            the physics collides it, the planner keeps clear of it (where it starts)
#
#   A pose is {xyz: [x, y, z] (req, m), and at most one of rpy: [r, p, y] (rad) or
#   rpy_deg: [r, p, y] (deg)}; rpy is URDF's roll-pitch-yaw about fixed x, y, z; default 0.
#
# Placement (robot base at the origin, facing +x)
# -----------------------------------------------
# The throw is a circle swept by joint 1 (velocity limit 1.4835 rad/s) with the ring held flat,
# fingers pinching the tube top and bottom and pointing along the throw (pushing the ring),
# released level (zero vertical velocity). With the hand level and pointing along the circle the
# iiwa reaches a ring-centre circle of radius 0.65 m at 0.70 m up (higher or wider is out of reach):
#   flight:  to the peg top at z 0.25 m: dz = 0.45 m, T = sqrt(2 dz / g) = 0.303 s;
#   peg:     0.70 m from the base axis, so the ring travels sqrt(0.70² - 0.65²) = 0.260 m along the
#            tangent: v = 0.260 / 0.303 = 0.86 m/s, joint 1 at 0.86 / 0.65 = 1.32 rad/s (89 % of
#            its limit). A farther peg needs a faster joint 1 than the iiwa has.
# The peg (radius 0.02 m) stands on the ground at +y; the ring's hole radius is 0.10 - 0.03 =
# 0.07 m. The platform is a narrow beam (0.3 x 0.08 m, top at 0.40 m) at 0.6 m in front: the ring
# lies flat on it with its centre 0.03 m (its minor radius) above the top, resting on its near and
# far sides; its left and right sides lie beside the beam (the tube's inner edge 0.03 m clear of the
# beam's side), so a finger can get under the tube there.

robot:
  urdf: models/iiwa14_wsg50.urdf
  base:
    xyz: [0, 0, 0]
    rpy_deg: [0, 0, 0]
  # Elbow bent, gripper pointing down at (0.40, 0, 0.585) m, clear of the platform and the ring.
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

# The study's ring: 0.10 m / 0.03 m torus, 1 g, friction 1.
ring:
  major_radius: 0.10
  minor_radius: 0.03
  mass: 0.001
  friction: 1.0
  spinning_friction: 0.0
  rolling_friction: 0.0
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
