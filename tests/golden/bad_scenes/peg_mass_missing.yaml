# expect: peg.mass is required but missing from peg (game peg_into_ring throws the peg)
# One mistake: the inverted game's peg has no mass.
game: peg_into_ring
robot:
  urdf: ../../../scenes/models/iiwa14_wsg50.urdf
ring:
  major_radius: 0.10
  minor_radius: 0.03
  pose:
    xyz: [0, 0.70, 0.03]
platform:
  size: [0.3, 0.08, 0.4]
  pose:
    xyz: [0.6, 0, 0.2]
peg:
  radius: 0.015
  length: 0.12
  pose:
    xyz: [0.6, 0, 0.46]
