<?xml version="1.0"?>
<!--
  Universal Robots UR5e with a two-finger parallel gripper, written for ringtoss from published
  numbers:
  - Kinematics: Universal Robots' published DH parameters for the UR5e ("DH parameters for
    calculations of kinematics and dynamics"): d1 0.1625, a2 -0.425, a3 -0.3922, d4 0.1333,
    d5 0.0997, d6 0.0996 m; alpha1 pi/2, alpha4 pi/2, alpha5 -pi/2. Link i's frame here is DH
    frame i-1 turned by joint i (so each joint turns about its link's z); the next joint's origin
    is Tz(d_i) Tx(a_i) Rx(alpha_i).
  - Masses and centres of mass: the same table (3.761, 8.058, 2.846, 1.37, 1.3, 0.365 kg; centres
    of mass given there in DH frame i, moved here into link i's frame). UR publishes no inertia
    tensors: ours are solid cylinders of each link's mass and rough size.
  - Limits: +-360 deg (elbow +-180 deg), 180 deg/s on every joint, torques 150 N·m (base,
    shoulder, elbow) and 28 N·m (wrists), from the UR5e technical specifications. Acceleration
    limits are not a URDF field (scenes/ur5e_toss.yaml).
  - Gripper: the Robotiq 2F-85's published numbers (85 mm stroke, 20-235 N grip force, up to
    150 mm/s, 0.925 kg, about 163 mm long), modelled as two parallel prismatic fingers (the real
    2F-85 fingers are linkages whose pads move on arcs and stay parallel: a simplification). Body
    box 75 x 140 x 105 mm; each finger a shaft box and a pad box (22 x 8 x 40 mm) with the inner
    face on the centre line when closed, so the pad gap is 2 q (0 .. 0.085 m).
  The base link's inertial and every collision shape (primitives around the published geometry,
  not UR's meshes) are ours.
  Positions q (8): shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint,
  wrist_2_joint, wrist_3_joint, gripper_finger_left_joint, gripper_finger_right_joint.

  Check: at q = 0 the arm lies along -x: tool0 at x = -(0.425 + 0.3922) = -0.8172,
  y = -(0.1333 + 0.0996) = -0.2329, z = 0.1625 - 0.0997 = 0.0628 m.
-->
<robot name="ur5e_gripper">
  <material name="ur_blue"><color rgba="0.35 0.6 0.8 1"/></material>
  <material name="ur_grey"><color rgba="0.8 0.8 0.82 1"/></material>
  <material name="gripper_dark"><color rgba="0.2 0.2 0.22 1"/></material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.008325" ixy="0" ixz="0" iyy="0.008325" iyz="0" izz="0.01125"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.08"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.09"/></geometry>
      <material name="ur_grey"/>
    </visual>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 -0.00193 0.13689" rpy="0 0 0"/>
      <mass value="3.761"/>
      <inertia ixx="0.010437" ixy="0" ixz="0" iyy="0.010437" iyz="0" izz="0.00677"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="ur_grey"/>
    </visual>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.1625" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <!-- The upper arm runs along -x, 0.138 m out along the shoulder axis (UR's shoulder offset). -->
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="-0.2125 0 0.11336" rpy="0 0 0"/>
      <mass value="8.058"/>
      <inertia ixx="0.011749" ixy="0" ixz="0" iyy="0.127164" iyz="0" izz="0.127164"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.14"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.2125 0 0.138" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.054" length="0.3"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.14"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <visual>
      <origin xyz="-0.2125 0 0.138" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.054" length="0.3"/></geometry>
      <material name="ur_grey"/>
    </visual>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.141592653589793" effort="150"/>
  </joint>
  <!-- The forearm runs along -x, 0.007 m out along the elbow axis (0.138 - 0.131 m). -->
  <link name="forearm_link">
    <inertial>
      <origin xyz="-0.2422 0 0.0265" rpy="0 0 0"/>
      <mass value="2.846"/>
      <inertia ixx="0.0022768" ixy="0" ixz="0" iyy="0.037582" iyz="0" izz="0.037582"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.13"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.2 0 0.007" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.28"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.13"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <visual>
      <origin xyz="-0.2 0 0.007" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.28"/></geometry>
      <material name="ur_grey"/>
    </visual>
  </link>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.3922 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 -0.01634 0.1315" rpy="0 0 0"/>
      <mass value="1.37"/>
      <inertia ixx="0.0023376" ixy="0" ixz="0" iyy="0.0023376" iyz="0" izz="0.001387"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
      <material name="ur_blue"/>
    </visual>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.1333" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0.01634 0.0979" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.002218" ixy="0" ixz="0" iyy="0.002218" iyz="0" izz="0.00131625"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
      <material name="ur_blue"/>
    </visual>
  </link>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.0997" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0 0.098441" rpy="0 0 0"/>
      <mass value="0.365"/>
      <inertia ixx="0.00023345" ixy="0" ixz="0" iyy="0.00023345" iyz="0" izz="0.00036956"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.04"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.04"/></geometry>
      <material name="ur_grey"/>
    </visual>
  </link>

  <joint name="flange_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.0996" rpy="0 0 0"/>
  </joint>
  <link name="tool0"/>

  <!-- Gripper body: z along the tool axis, fingers sliding along +-y. 0.885 kg (the 2F-85's
       0.925 kg less the fingers), solid-box inertia m/12 (b² + c²), ... -->
  <joint name="gripper_mount" type="fixed">
    <parent link="tool0"/>
    <child link="gripper_body"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="gripper_body">
    <inertial>
      <origin xyz="0 0 0.0525" rpy="0 0 0"/>
      <mass value="0.885"/>
      <inertia ixx="0.0022586" ixy="0" ixz="0" iyy="0.0012279" iyz="0" izz="0.0018603"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0525" rpy="0 0 0"/>
      <geometry><box size="0.075 0.14 0.105"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.0525" rpy="0 0 0"/>
      <geometry><box size="0.075 0.14 0.105"/></geometry>
      <material name="gripper_dark"/>
    </visual>
  </link>

  <!-- Fingers: q = each finger's distance from the centre line, 0 .. 0.0425 m; 235 N, 0.15 m/s.
       Shaft box 22 x 8 x 20 mm 4 mm outward of the pad, pad box 22 x 8 x 40 mm (z 0.127 ..
       0.167 m in the body, centre 0.147 m). 0.02 kg each, solid box 22 x 8 x 60 mm. -->
  <joint name="gripper_finger_left_joint" type="prismatic">
    <parent link="gripper_body"/>
    <child link="gripper_finger_left"/>
    <origin xyz="0 0 0.105" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.0425" velocity="0.15" effort="235"/>
  </joint>
  <link name="gripper_finger_left">
    <inertial>
      <origin xyz="0 0.006 0.032" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="6.1067e-06" ixy="0" ixz="0" iyy="6.8067e-06" iyz="0" izz="9.133e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0.008 0.012" rpy="0 0 0"/>
      <geometry><box size="0.022 0.008 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.004 0.042" rpy="0 0 0"/>
      <geometry><box size="0.022 0.008 0.04"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.008 0.012" rpy="0 0 0"/>
      <geometry><box size="0.022 0.008 0.02"/></geometry>
      <material name="gripper_dark"/>
    </visual>
    <visual>
      <origin xyz="0 0.004 0.042" rpy="0 0 0"/>
      <geometry><box size="0.022 0.008 0.04"/></geometry>
      <material name="ur_grey"/>
    </visual>
  </link>

  <joint name="gripper_finger_right_joint" type="prismatic">
    <parent link="gripper_body"/>
    <child link="gripper_finger_right"/>
    <origin xyz="0 0 0.105" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.0425" velocity="0.15" effort="235"/>
  </joint>
  <link name="gripper_finger_right">
    <inertial>
      <origin xyz="0 -0.006 0.032" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="6.1067e-06" ixy="0" ixz="0" iyy="6.8067e-06" iyz="0" izz="9.133e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.008 0.012" rpy="0 0 0"/>
      <geometry><box size="0.022 0.008 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.004 0.042" rpy="0 0 0"/>
      <geometry><box size="0.022 0.008 0.04"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.008 0.012" rpy="0 0 0"/>
      <geometry><box size="0.022 0.008 0.02"/></geometry>
      <material name="gripper_dark"/>
    </visual>
    <visual>
      <origin xyz="0 -0.004 0.042" rpy="0 0 0"/>
      <geometry><box size="0.022 0.008 0.04"/></geometry>
      <material name="ur_grey"/>
    </visual>
  </link>

  <!-- Tool centre point: midway between the pads' centres. -->
  <joint name="gripper_tcp_joint" type="fixed">
    <parent link="gripper_body"/>
    <child link="gripper_tcp"/>
    <origin xyz="0 0 0.147" rpy="0 0 0"/>
  </joint>
  <link name="gripper_tcp"/>
</robot>
