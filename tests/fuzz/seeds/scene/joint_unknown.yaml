# expect: robot.initial_positions.iiwa_joint_8 is not a joint of iiwa14_wsg50 (movable joints of iiwa14_wsg50: iiwa_joint_1,
# One mistake: a joint the robot does not have.
robot:
  urdf: models/iiwa14_wsg50.urdf
  initial_positions:
    iiwa_joint_8: 0.5
ring:
  major_radius: 0.10
  minor_radius: 0.03
  mass: 0.001
  pose:
    xyz: [0.6, 0, 0.43]
platform:
  size: [0.3, 0.08, 0.4]
  pose:
    xyz: [0.6, 0, 0.2]
peg:
  radius: 0.02
  length: 0.25
  pose:
    xyz: [0, 0.76, 0.125]
