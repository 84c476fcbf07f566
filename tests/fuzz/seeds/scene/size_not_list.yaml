# expect: platform.size must be a list of 3 sizes [x, y, z], got "0.3"
# One mistake: a number where a list belongs.
robot:
  urdf: models/iiwa14_wsg50.urdf
ring:
  major_radius: 0.10
  minor_radius: 0.03
  mass: 0.001
  pose:
    xyz: [0.6, 0, 0.43]
platform:
  size: 0.3
  pose:
    xyz: [0.6, 0, 0.2]
peg:
  radius: 0.02
  length: 0.25
  pose:
    xyz: [0, 0.76, 0.125]
