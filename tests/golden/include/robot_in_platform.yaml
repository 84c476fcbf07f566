# An impossible scene: a tall platform built where the gripper starts (for bad_commands/plan_start_inside_platform.rts).
robot:
  urdf: ../../../scenes/models/iiwa14_wsg50.urdf
  initial_positions_deg:
    iiwa_joint_4: -90
    iiwa_joint_6: 90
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
ring:
  major_radius: 0.10
  minor_radius: 0.03
  mass: 0.001
  pose:
    xyz: [0.4, 0, 0.93]
platform:
  size: [0.3, 0.08, 0.9]
  pose:
    xyz: [0.4, 0, 0.45]
peg:
  radius: 0.02
  length: 0.25
  pose:
    xyz: [0, 0.70, 0.125]
