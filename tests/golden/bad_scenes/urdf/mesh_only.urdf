<?xml version="1.0"?>
<!-- Valid: a two-link robot whose geometry is meshes only. The loader skips the meshes (with a
     note) and never opens them; the robot has no collision shapes. -->
<robot name="mesh_only">
  <link name="base">
    <visual><geometry><mesh filename="package://nowhere/meshes/base.obj"/></geometry></visual>
    <collision><geometry><mesh filename="package://nowhere/meshes/base.obj"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><mesh filename="meshes/arm.stl" scale="0.001 0.001 0.001"/></geometry></collision>
  </link>
</robot>
