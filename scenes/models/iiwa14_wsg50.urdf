<?xml version="1.0"?>
<!--
  KUKA LBR iiwa 14 R820 with a Schunk WSG 50 parallel gripper, written for ringtoss from the
  published numbers collected in the project's robot-parameters notes (Drake's iiwa14 model,
  cross-checked against ROS-Industrial lbr_iiwa_14_r820; Drake's schunk_wsg_50_with_tip).

  Units: metres, radians, kilograms, kg·m², newtons (N·m for revolute efforts), rad/s and m/s.
  Every collision shape is a primitive (box, cylinder); cylinder axes run along the shape's z.
  Visual elements (primitives, coloured) are for drawing only; physics uses the collisions.
  Positions q (9): iiwa_joint_1 .. iiwa_joint_7, wsg_finger_left_joint, wsg_finger_right_joint.

  Check: with q = 0 the arm points straight up and iiwa_link_7's origin is at
  0.1575 + 0.2025 + 0.2045 + 0.2155 + 0.1845 + 0.2155 + 0.081 = 1.261 m above iiwa_link_0;
  iiwa_link_ee is at 1.306 m, wsg_body at 1.375 m, wsg_grasp_frame at 1.475 m.
-->
<robot name="iiwa14_wsg50">

  <!-- Colours for the visual elements (the replay's drawing): KUKA grey and orange, the WSG 50's
       dark body and metal fingers. Visuals are primitives close to the collision shapes, with a
       sphere over each pitch joint (2, 4, 6) for the iiwa's rounded housings. -->
  <material name="kuka_grey"><color rgba="0.86 0.86 0.84 1"/></material>
  <material name="kuka_orange"><color rgba="1.0 0.42 0.04 1"/></material>
  <material name="kuka_dark"><color rgba="0.3 0.3 0.32 1"/></material>
  <material name="wsg_body"><color rgba="0.22 0.23 0.25 1"/></material>
  <material name="wsg_finger"><color rgba="0.72 0.74 0.78 1"/></material>

  <!-- ===================== Arm: KUKA LBR iiwa 14 R820 ===================== -->
  <!-- Joints are revolute about their local z; limits are symmetric.
       Position limits: 170 deg (joints 1, 3, 5), 120 deg (2, 4, 6), 175 deg (7).
       Velocity limits: 85, 85, 100, 75, 130, 135, 135 deg/s.
       Acceleration limits are not a URDF field: the scene file carries them. -->

  <!-- Root link: the base flange, bolted to the world by the scene's robot.base pose. -->
  <link name="iiwa_link_0">
    <inertial>
      <origin xyz="-0.1 0 0.07" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03"/>
    </inertial>
    <collision>
      <origin xyz="-0.015 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.139" length="0.17"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.07875" rpy="0 0 0"/>
      <geometry><cylinder radius="0.12" length="0.1575"/></geometry>
      <material name="kuka_dark"/>
    </visual>
    <visual>
      <origin xyz="-0.13 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.08 0.12 0.1"/></geometry>
      <material name="kuka_dark"/>
    </visual>
  </link>

  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="iiwa_link_1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="1.4835298641951802" effort="320"/>
  </joint>

  <link name="iiwa_link_1">
    <inertial>
      <origin xyz="0 -0.03 0.12" rpy="0 0 0"/>
      <mass value="5.76"/>
      <inertia ixx="0.033" ixy="0" ixz="0" iyy="0.0333" iyz="0" izz="0.0123"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.014 0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.101" length="0.29"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.10125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.2025"/></geometry>
      <material name="kuka_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.2025" rpy="0 0 0"/>
      <geometry><sphere radius="0.1"/></geometry>
      <material name="kuka_grey"/>
    </visual>
  </link>

  <joint name="iiwa_joint_2" type="revolute">
    <parent link="iiwa_link_1"/>
    <child link="iiwa_link_2"/>
    <origin xyz="0 0 0.2025" rpy="1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="1.4835298641951802" effort="320"/>
  </joint>

  <!-- Links 2 and 4 are long along their y (the next joint sits on +y), so iyy is their smallest
       moment: 0.011 and 0.006, as in Drake's iiwa14 model. (The parameter notes' table lists
       these two links' iyy and izz the other way round.) -->
  <link name="iiwa_link_2">
    <inertial>
      <origin xyz="0.0003 0.059 0.042" rpy="0 0 0"/>
      <mass value="6.35"/>
      <inertia ixx="0.0305" ixy="0" ixz="0" iyy="0.011" iyz="0" izz="0.0304"/>
    </inertial>
    <collision>
      <origin xyz="0 0.056 0.035" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.101" length="0.29"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.10225 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.085" length="0.2045"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.095"/></geometry>
      <material name="kuka_orange"/>
    </visual>
  </link>

  <joint name="iiwa_joint_3" type="revolute">
    <parent link="iiwa_link_2"/>
    <child link="iiwa_link_3"/>
    <origin xyz="0 0.2045 0" rpy="1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="1.7453292519943295" effort="176"/>
  </joint>

  <link name="iiwa_link_3">
    <inertial>
      <origin xyz="0 0.03 0.13" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.0238" iyz="0" izz="0.0076"/>
    </inertial>
    <collision>
      <origin xyz="0 0.025 0.137" rpy="0 0 0"/>
      <geometry><cylinder radius="0.092" length="0.29"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.10775" rpy="0 0 0"/>
      <geometry><cylinder radius="0.085" length="0.2155"/></geometry>
      <material name="kuka_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.2155" rpy="0 0 0"/>
      <geometry><sphere radius="0.09"/></geometry>
      <material name="kuka_grey"/>
    </visual>
  </link>

  <joint name="iiwa_joint_4" type="revolute">
    <parent link="iiwa_link_3"/>
    <child link="iiwa_link_4"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="1.3089969389957472" effort="176"/>
  </joint>

  <link name="iiwa_link_4">
    <inertial>
      <origin xyz="0 0.067 0.034" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.017" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.0164"/>
    </inertial>
    <collision>
      <origin xyz="0 0.056 0.025" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.092" length="0.25"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.09225 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.08" length="0.1845"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.085"/></geometry>
      <material name="kuka_orange"/>
    </visual>
  </link>

  <joint name="iiwa_joint_5" type="revolute">
    <parent link="iiwa_link_4"/>
    <child link="iiwa_link_5"/>
    <origin xyz="0 0.1845 0" rpy="-1.5707963267948966 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="2.2689280275926285" effort="110"/>
  </joint>

  <link name="iiwa_link_5">
    <inertial>
      <origin xyz="0.0001 0.021 0.076" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.0087" iyz="0" izz="0.00449"/>
    </inertial>
    <collision>
      <origin xyz="0 0.03 0.13" rpy="-0.3 0 0"/>
      <geometry><cylinder radius="0.07" length="0.29"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.10775" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.2155"/></geometry>
      <material name="kuka_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.2155" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
      <material name="kuka_grey"/>
    </visual>
  </link>

  <joint name="iiwa_joint_6" type="revolute">
    <parent link="iiwa_link_5"/>
    <child link="iiwa_link_6"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="2.356194490192345" effort="40"/>
  </joint>

  <!-- Link 6 (the wrist housing): published collision is a mesh; ours is a cylinder about the
       joint 6 axis, r 0.06 m, ending 0.021 m short of link 7's origin (0.081 m along y). -->
  <link name="iiwa_link_6">
    <inertial>
      <origin xyz="0 0.0006 0.0004" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.0049" ixy="0" ixz="0" iyy="0.0047" iyz="0" izz="0.0036"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.12"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0 0.0405 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.081"/></geometry>
      <material name="kuka_orange"/>
    </visual>
  </link>

  <joint name="iiwa_joint_7" type="revolute">
    <parent link="iiwa_link_6"/>
    <child link="iiwa_link_7"/>
    <origin xyz="0 0.081 0" rpy="-1.5707963267948966 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05432619099" upper="3.05432619099" velocity="2.356194490192345" effort="40"/>
  </joint>

  <!-- Link 7 (the flange): published collision is a mesh; ours is a disc r 0.04 m spanning
       z 0 .. 0.025 m, clear of the gripper body box (which starts at z 0.0286 m). -->
  <link name="iiwa_link_7">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.025"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.025"/></geometry>
      <material name="kuka_dark"/>
    </visual>
  </link>

  <!-- Tool frame on the flange face, 0.045 m along link 7's z (same axes as link 7). -->
  <joint name="iiwa_joint_ee" type="fixed">
    <parent link="iiwa_link_7"/>
    <child link="iiwa_link_ee"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
  </joint>
  <link name="iiwa_link_ee"/>

  <!-- ===================== Gripper: Schunk WSG 50 ===================== -->
  <!-- Gripper frame G = wsg_body: +y is where the fingers point (= link 7's +z), the fingers slide
       along ±x (= link 7's ±y), +z = link 7's +x. -->
  <joint name="wsg_mount" type="fixed">
    <parent link="iiwa_link_7"/>
    <child link="wsg_body"/>
    <origin xyz="0 0 0.114" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>

  <!-- Body: box 0.146 x 0.0725 x 0.05 m at (0, -0.049133, 0), 0.99 kg. The published inertia is
       unphysical, so it is the solid box's: I = m/12 (b² + c²), ... =
       0.99/12 (0.0725² + 0.05²), 0.99/12 (0.146² + 0.05²), 0.99/12 (0.146² + 0.0725²). -->
  <link name="wsg_body">
    <inertial>
      <origin xyz="0 -0.049133 0" rpy="0 0 0"/>
      <mass value="0.99"/>
      <inertia ixx="0.000639890625" ixy="0" ixz="0" iyy="0.00196482" iyz="0" izz="0.002192210625"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.049133 0" rpy="0 0 0"/>
      <geometry><box size="0.146 0.0725 0.05"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.049133 0" rpy="0 0 0"/>
      <geometry><box size="0.146 0.0725 0.05"/></geometry>
      <material name="wsg_body"/>
    </visual>
  </link>

  <!-- Fingers: each q is that finger's distance from the centre line (x = 0 of wsg_body):
       0 = closed, 0.055 m = fully open. Both joint frames sit on the centre line; the left finger
       opens toward -x, the right toward +x (as in the published SDF, where the left finger is the
       one on -x). Effort 80 N (published). Velocity 0.42 m/s: the WSG 50 datasheet's top finger
       speed (420 mm/s), not in the published model.
       Pads: box 0.012 x 0.082 x 0.02 m, 0.05 kg, centred 0.0115 m outward of the joint frame
       (left at x = -0.0115, right at x = +0.0115) and 0.028 m along y, so the inner faces
       (0.0115 - 0.012/2 = 0.0055 m from the centre line at q = 0) face each other.
       Pad gap (inner face to inner face) = 2 q + 0.011 m: 0.011 m closed, 0.121 m fully open.
       The pads span y = -0.013 .. 0.069 m, from the body's top face (y = -0.0129 m) outward.
       Pad inertia, solid box: 0.05/12 (0.082² + 0.02²), 0.05/12 (0.012² + 0.02²),
       0.05/12 (0.012² + 0.082²). -->
  <joint name="wsg_finger_left_joint" type="prismatic">
    <parent link="wsg_body"/>
    <child link="wsg_finger_left"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.055" velocity="0.42" effort="80"/>
  </joint>

  <link name="wsg_finger_left">
    <inertial>
      <origin xyz="-0.0115 0.028 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.9683333333333338e-05" ixy="0" ixz="0" iyy="2.2666666666666664e-06" iyz="0"
               izz="2.861666666666667e-05"/>
    </inertial>
    <collision>
      <origin xyz="-0.0115 0.028 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.082 0.02"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0115 0.028 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.082 0.02"/></geometry>
      <material name="wsg_finger"/>
    </visual>
    <visual>
      <origin xyz="-0.0115 -0.0064 0" rpy="0 0 0"/>
      <geometry><box size="0.016 0.013 0.03"/></geometry>
      <material name="wsg_body"/>
    </visual>
  </link>

  <joint name="wsg_finger_right_joint" type="prismatic">
    <parent link="wsg_body"/>
    <child link="wsg_finger_right"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.055" velocity="0.42" effort="80"/>
  </joint>

  <link name="wsg_finger_right">
    <inertial>
      <origin xyz="0.0115 0.028 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.9683333333333338e-05" ixy="0" ixz="0" iyy="2.2666666666666664e-06" iyz="0"
               izz="2.861666666666667e-05"/>
    </inertial>
    <collision>
      <origin xyz="0.0115 0.028 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.082 0.02"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0115 0.028 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.082 0.02"/></geometry>
      <material name="wsg_finger"/>
    </visual>
    <visual>
      <origin xyz="0.0115 -0.0064 0" rpy="0 0 0"/>
      <geometry><box size="0.016 0.013 0.03"/></geometry>
      <material name="wsg_body"/>
    </visual>
  </link>

  <!-- Grasp frame: the published grasp point (0, 0.1, 0) in wsg_body, on the centre line and
       0.031 m beyond the pad tips (y = 0.069 m); same axes as wsg_body. -->
  <joint name="wsg_grasp_joint" type="fixed">
    <parent link="wsg_body"/>
    <child link="wsg_grasp_frame"/>
    <origin xyz="0 0.1 0" rpy="0 0 0"/>
  </joint>
  <link name="wsg_grasp_frame"/>

</robot>
