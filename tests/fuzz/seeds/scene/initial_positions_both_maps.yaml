# expect: robot.initial_positions_deg and robot.initial_positions (line 5) exclude each other
# One mistake: radians and degrees maps together.
robot:
  urdf: models/iiwa14_wsg50.urdf
  initial_positions:
    iiwa_joint_1: 0.5
  initial_positions_deg:
    iiwa_joint_2: 30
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
