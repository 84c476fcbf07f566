# expect: objects[0].shape must be one of box, cylinder, sphere
# One mistake: an object of a shape the world does not know.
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
    xyz: [0, 0.76, 0.125]
objects:
  - {name: cone, shape: cone, radius: 0.1, length: 0.2, pose: {xyz: [1, 1, 0.1]}}
