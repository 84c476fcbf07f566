# expect: robot.initial_positions is missing: joint lift of slider_above_zero cannot start at its default 0 m
# One mistake: no start pose for a joint whose limits leave out 0.
robot:
  urdf: urdf/slider_above_zero.urdf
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
