# expect: robot.initial_positions_deg.iiwa_joint_4 = -130 deg is outside its limits [-120, 120] deg
# One mistake: a position in degrees beyond the joint limit.
robot:
  urdf: models/iiwa14_wsg50.urdf
  initial_positions_deg:
    iiwa_joint_1: 45
    iiwa_joint_4: -130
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
