# expect: robot.initial_positions.finger_b sets joint finger_b, which follows finger_a
# One mistake: a start position for a joint that mimics another.
robot:
  urdf: ../include/mimic_hand.urdf
  initial_positions:
    finger_b: 0.02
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
