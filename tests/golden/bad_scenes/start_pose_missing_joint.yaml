# expect: robot.initial_positions has no start position for joint lift of slider_above_zero
# One mistake: the start pose leaves out a joint whose limits leave out 0.
robot:
  urdf: urdf/slider_above_zero.urdf
  initial_positions:
    turn: 0.5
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
