# expect: invalid URDF: link 'arm' inertia is not positive definite
# One mistake: a URDF inertia with a negative principal moment.
robot:
  urdf: urdf/inertia_not_positive.urdf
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
