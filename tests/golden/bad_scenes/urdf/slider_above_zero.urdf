<?xml version="1.0"?>
<!-- Valid, but joint lift's limits [0.1, 0.3] m leave out its default position 0: a scene must give
     it a start position. -->
<robot name="slider_above_zero">
  <link name="base"/>
  <joint name="turn" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <link name="arm"/>
  <joint name="lift" type="prismatic">
    <parent link="arm"/>
    <child link="carriage"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.1" upper="0.3" velocity="1" effort="10"/>
  </joint>
  <link name="carriage"/>
</robot>
