# expect: peg.radius must be a finite number within the range of a double, got 1e999
# One mistake: a number too large for a double.
robot:
  urdf: models/iiwa14_wsg50.urdf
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
  radius: 1e999
  length: 0.25
  pose:
    xyz: [0, 0.76, 0.125]
