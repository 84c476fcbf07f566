# expect: ring must be a map, got "big"
# One mistake: a section given as a scalar.
robot:
  urdf: models/iiwa14_wsg50.urdf
ring: big
platform:
  size: [0.3, 0.08, 0.4]
  pose:
    xyz: [0.6, 0, 0.2]
peg:
  radius: 0.02
  length: 0.25
  pose:
    xyz: [0, 0.76, 0.125]
