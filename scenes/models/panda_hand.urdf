<?xml version="1.0"?>
<!--
  Franka Emika Panda (FE-3) with the Franka Hand, written for ringtoss from published numbers:
  - Kinematics and limits: Franka's "Robot and interface specifications" / control parameters
    documentation (modified DH: d1 0.333, d3 0.316, a4 0.0825, a5 -0.0825, d5 0.384, a7 0.088,
    flange d 0.107; the hand turned -45 deg about the flange axis, fingers 0.0584 m from the
    flange side of the hand, TCP 0.1034 m). Position limits (rad): +-2.8973, +-1.7628, +-2.8973,
    [-3.0718, -0.0698], +-2.8973, [-0.0175, 3.7525], +-2.8973. Velocity 2.175 rad/s (joints 1-4),
    2.61 rad/s (5-7); torque 87 N·m (1-4), 12 N·m (5-7). Acceleration limits (15, 7.5, 10, 12.5,
    15, 20, 20 rad/s²) are not a URDF field: scenes/panda_toss.yaml carries them.
  - Link masses, centres of mass and inertias: Gaz, Cognetti, Oliva, Robuffo Giordano, De Luca,
    "Dynamic identification of the Franka Emika Panda robot with retrieval of feasible parameters
    using penalty-based optimization", IEEE RA-L 4(4), 2019 (link frames as below).
  - Hand: 0.73 kg, two fingers of 0.015 kg, each sliding 0 .. 0.04 m (80 mm stroke), 70 N
    continuous grasp force (Franka Hand datasheet); the second finger is a <mimic> of the first.
  Collision shapes are our own primitives (cylinders and boxes) around the published link
  geometry, not Franka's meshes; the hand is a box, each finger a shaft box and a fingertip pad
  box (20 x 8 x 20 mm) whose inner face is on the centre line when closed, so the pad gap is
  2 q (0 closed, 0.08 m open). The fingertip pads are a simplification of the real rubber tips.
  Positions q (9): panda_joint1 .. panda_joint7, panda_finger_joint1, panda_finger_joint2 (mimic).

  panda_link0's inertial is ours (the base never moves).

  Check: at q = 0 (outside joint 4's limits; forward kinematics only) the flange points down at
  x = 0.088, z = 0.333 + 0.316 + 0.384 - 0.107 = 0.926 m, and panda_tcp is 0.1034 m below it.
-->
<robot name="panda_hand">
  <material name="panda_white"><color rgba="0.95 0.95 0.95 1"/></material>
  <material name="panda_dark"><color rgba="0.25 0.25 0.27 1"/></material>

  <link name="panda_link0">
    <inertial>
      <origin xyz="-0.041 0 0.05" rpy="0 0 0"/>
      <mass value="2.92"/>
      <inertia ixx="0.0078" ixy="0" ixz="0" iyy="0.0111" iyz="0" izz="0.0125"/>
    </inertial>
    <collision>
      <origin xyz="-0.04 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.14"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.04 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.14"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link1">
    <inertial>
      <origin xyz="0.003875 0.002081 -0.175" rpy="0 0 0"/>
      <mass value="4.970684"/>
      <inertia ixx="0.70337" ixy="-0.000139" ixz="0.006772" iyy="0.70661" iyz="0.019169" izz="0.009117"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.22"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.22"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="-0.003141 -0.02872 0.003495" rpy="0 0 0"/>
      <mass value="0.646926"/>
      <inertia ixx="0.007962" ixy="-0.003925" ixz="0.010254" iyy="0.02811" iyz="0.000704" izz="0.025995"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.08 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.08 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0.027518 0.039252 -0.066502" rpy="0 0 0"/>
      <mass value="3.228604"/>
      <inertia ixx="0.037242" ixy="-0.004761" ixz="-0.011396" iyy="0.036155" iyz="-0.012805" izz="0.01083"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.055" length="0.12"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.055" length="0.12"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.05317 0.104419 0.027454" rpy="0 0 0"/>
      <mass value="3.587895"/>
      <inertia ixx="0.025853" ixy="0.007796" ixz="-0.001332" iyy="0.019552" iyz="0.008641" izz="0.028323"/>
    </inertial>
    <collision>
      <origin xyz="-0.0825 0.13 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0825 0.13 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="-0.011953 0.041065 -0.038437" rpy="0 0 0"/>
      <mass value="1.225946"/>
      <inertia ixx="0.035549" ixy="-0.002117" ixz="-0.004037" iyy="0.029474" iyz="0.000229" izz="0.008627"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.04 -0.02" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.08"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0 0.04 -0.02" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.08"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="0.060149 -0.014117 -0.010517" rpy="0 0 0"/>
      <mass value="1.666555"/>
      <inertia ixx="0.001964" ixy="0.000109" ixz="-0.001158" iyy="0.004354" iyz="0.000341" izz="0.005433"/>
    </inertial>
    <collision>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.08"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.08"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0.010517 -0.004252 0.061597" rpy="0 0 0"/>
      <mass value="0.735522"/>
      <inertia ixx="0.012516" ixy="-0.000428" ixz="-0.001196" iyy="0.010027" iyz="-0.000741" izz="0.004815"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.08"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.08"/></geometry>
      <material name="panda_dark"/>
    </visual>
  </link>

  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="panda_link8"/>

  <!-- The hand: z along the flange axis (away from the arm), fingers sliding along +-y. Box
       0.06 x 0.2 x 0.06 m (z 0 .. 0.06), 0.73 kg; inertia the solid box's: m/12 (b² + c²) ... -->
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <link name="panda_hand">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.73"/>
      <inertia ixx="0.0026523333" ixy="0" ixz="0" iyy="0.000438" iyz="0" izz="0.0026523333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.06 0.2 0.06"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.06 0.2 0.06"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <!-- Fingers: q = each finger's distance from the centre line, 0 (closed) .. 0.04 m. Shaft box
       20 x 8 x 32 mm, 4 mm outward of the pad; fingertip pad box 20 x 8 x 20 mm at the tip
       (z 0.0924 .. 0.1124 m in the hand, centre 0.1024 m ~ the TCP), inner face on the centre
       line at q = 0. Finger inertia: solid box of 0.015 kg, 20 x 8 x 54 mm. -->
  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_leftfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="70"/>
  </joint>
  <link name="panda_leftfinger">
    <inertial>
      <origin xyz="0 0.006 0.027" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3.725e-06" ixy="0" ixz="0" iyy="4.145e-06" iyz="0" izz="5.8e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0.008 0.018" rpy="0 0 0"/>
      <geometry><box size="0.02 0.008 0.032"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.004 0.044" rpy="0 0 0"/>
      <geometry><box size="0.02 0.008 0.02"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.008 0.018" rpy="0 0 0"/>
      <geometry><box size="0.02 0.008 0.032"/></geometry>
      <material name="panda_dark"/>
    </visual>
    <visual>
      <origin xyz="0 0.004 0.044" rpy="0 0 0"/>
      <geometry><box size="0.02 0.008 0.02"/></geometry>
      <material name="panda_dark"/>
    </visual>
  </link>

  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_rightfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="70"/>
    <mimic joint="panda_finger_joint1" multiplier="1" offset="0"/>
  </joint>
  <link name="panda_rightfinger">
    <inertial>
      <origin xyz="0 -0.006 0.027" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3.725e-06" ixy="0" ixz="0" iyy="4.145e-06" iyz="0" izz="5.8e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.008 0.018" rpy="0 0 0"/>
      <geometry><box size="0.02 0.008 0.032"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.004 0.044" rpy="0 0 0"/>
      <geometry><box size="0.02 0.008 0.02"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.008 0.018" rpy="0 0 0"/>
      <geometry><box size="0.02 0.008 0.032"/></geometry>
      <material name="panda_dark"/>
    </visual>
    <visual>
      <origin xyz="0 -0.004 0.044" rpy="0 0 0"/>
      <geometry><box size="0.02 0.008 0.02"/></geometry>
      <material name="panda_dark"/>
    </visual>
  </link>

  <!-- Tool centre point: between the fingertips, 0.1034 m from the flange (Franka's TCP). -->
  <joint name="panda_tcp_joint" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
  <link name="panda_tcp"/>
</robot>
