<?xml version="1.0"?>
<!-- Link arm's principal moments 0.01, 0.02, 0.05 kg m^2: no real body has them (0.01 + 0.02 < 0.05). -->
<robot name="inertia_triangle">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.05"/></inertial>
  </link>
</robot>
