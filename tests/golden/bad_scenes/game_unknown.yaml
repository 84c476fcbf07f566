# expect: game must be one of ring_over_peg, peg_into_ring
# One mistake: an unknown game.
game: ring_into_peg
robot:
  urdf: ../../../scenes/models/iiwa14_wsg50.urdf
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
    xyz: [0, 0.70, 0.125]
