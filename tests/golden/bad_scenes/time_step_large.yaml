# expect: time_step must be >= 1e-05 and <= 0.01 s, got 0.5
# One mistake: an absurdly large time step.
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
time_step: 0.5
