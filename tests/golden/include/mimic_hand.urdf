<?xml version="1.0"?>
<!-- A wrist and a two-finger hand whose finger_b mimics finger_a (a Panda-like hand), a third
     finger_c that follows finger_a with a gear (0.5 x + 0.01, limited to 0.02 m), and a
     contact point given as a radius-0 sphere (Drake's idiom). Written for the golden tests. -->
<robot name="mimic_hand">
  <link name="base">
    <inertial><mass value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="base"/>
    <child link="palm"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="2" effort="20"/>
  </joint>
  <link name="palm">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><geometry><box size="0.04 0.2 0.04"/></geometry></collision>
    <collision><origin xyz="0 0 0.05"/><geometry><sphere radius="0"/></geometry></collision>
  </link>
  <joint name="finger_a" type="prismatic">
    <parent link="palm"/>
    <child link="finger_a_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="20"/>
  </joint>
  <link name="finger_a_link">
    <inertial><mass value="0.02"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <collision><geometry><box size="0.02 0.01 0.05"/></geometry></collision>
  </link>
  <joint name="finger_b" type="prismatic">
    <parent link="palm"/>
    <child link="finger_b_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="20"/>
    <mimic joint="finger_a"/>
  </joint>
  <link name="finger_b_link">
    <inertial><mass value="0.02"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <collision><geometry><box size="0.02 0.01 0.05"/></geometry></collision>
  </link>
  <joint name="finger_c" type="prismatic">
    <parent link="palm"/>
    <child link="finger_c_link"/>
    <origin xyz="0.02 0 0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.02" velocity="0.2" effort="20"/>
    <mimic joint="finger_a" multiplier="0.5" offset="0.01"/>
  </joint>
  <link name="finger_c_link">
    <inertial><mass value="0.02"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
  </link>
</robot>
