# expect: ring.mass is not used in game peg_into_ring
# One mistake: a ring mass in the inverted game, where the ring lies static.
game: peg_into_ring
robot:
  urdf: ../../../scenes/models/iiwa14_wsg50.urdf
ring:
  major_radius: 0.10
  minor_radius: 0.03
  mass: 0.001
  pose:
    xyz: [0, 0.70, 0.03]
platform:
  size: [0.3, 0.08, 0.4]
  pose:
    xyz: [0.6, 0, 0.2]
peg:
  radius: 0.015
  length: 0.12
  mass: 0.02
  pose:
    xyz: [0.6, 0, 0.46]
