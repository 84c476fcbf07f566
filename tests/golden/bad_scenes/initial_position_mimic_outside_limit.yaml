# expect: robot.initial_positions.finger_a = 0.035 puts joint finger_c
# One mistake: a leader's start position that puts its follower outside the follower's limits.
robot:
  urdf: ../include/mimic_hand.urdf
  initial_positions:
    finger_a: 0.035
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
