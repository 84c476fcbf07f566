# expect: robot.urdf: urdf/mass_nan.urdf:12: invalid URDF: link 'arm' could not be read
# One mistake: a URDF link whose mass urdfdom cannot read (it would return the link with mass 0).
robot:
  urdf: urdf/mass_nan.urdf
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
