# The air scene in thick air with the largest drag coefficients (for air_unreachable.rts): the
# ring's speed falls e-fold every 7 mm (ρ C A / m = 20 · 10 · 0.075 / 0.107 per metre), so no
# release carries it to the peg.
robot:
  urdf: ../../../scenes/models/iiwa14_wsg50.urdf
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
  mass: 0.107                   # EVA foam at 60 kg/m³ (header)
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

air:
  density: 20.0
  viscosity: 1.81e-5    # Pa·s, dynamic viscosity at 20 °C
  model: ellipsoid
  coefficients:
    blunt_drag: 10.0
    slender_drag: 10.0
    angular_drag: 1.5
    kutta_lift: 1.0
    magnus_lift: 1.0
