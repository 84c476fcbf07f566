# The default scene (scenes/ring_toss.yaml, comments stripped) with two extra objects (for objects.rts):
# a free 2.5 kg crate dropped from 0.5 m beside the robot, and a static pillar across the throw.
robot:
  urdf: ../../../scenes/models/iiwa14_wsg50.urdf
  base:
    xyz: [0, 0, 0]
    rpy_deg: [0, 0, 0]
  initial_positions_deg:
    iiwa_joint_1: 0
    iiwa_joint_2: 0
    iiwa_joint_3: 0
    iiwa_joint_4: -90
    iiwa_joint_5: 0
    iiwa_joint_6: 90
    iiwa_joint_7: 0
    wsg_finger_left_joint: 0.055
    wsg_finger_right_joint: 0.055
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
  gripper_force_limit: 40
  tool_frame: wsg_grasp_frame
  arm: {base_link: iiwa_link_0, tip_link: iiwa_link_7}
  gripper:
    finger_joints: [wsg_finger_left_joint, wsg_finger_right_joint]
    pad_links: [wsg_finger_left, wsg_finger_right]
  throw_joints: [iiwa_joint_1]
  elbow_joint: iiwa_joint_3
  allowed_collisions:
    - [iiwa_link_5, iiwa_link_7]
ring:
  major_radius: 0.10
  minor_radius: 0.03
  mass: 0.001
  friction: 1.0
  spinning_friction: 0.0
  rolling_friction: 0.0
  profile: round
  pose:
    xyz: [0.6, 0, 0.43]
    rpy_deg: [0, 0, 0]
platform:
  size: [0.3, 0.08, 0.4]
  friction: 1.0
  pose:
    xyz: [0.6, 0, 0.2]
peg:
  radius: 0.02
  length: 0.25
  friction: 1.0
  pose:
    xyz: [0, 0.70, 0.125]
ground:
  enabled: true
  height: 0.0
  friction: 1.0
gravity: [0, 0, -9.81]
time_step: 0.001
objects:
  - {name: crate, shape: box, size: [0.2, 0.3, 0.4], mass: 2.5, friction: 0.6, pose: {xyz: [1.0, -0.5, 0.5]}}
  - {name: pillar, shape: cylinder, radius: 0.05, length: 0.6, pose: {xyz: [-0.65, 0.0, 0.7]}}
