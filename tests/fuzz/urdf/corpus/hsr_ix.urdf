<?xml version="1.0"?>
<!--
  HSR-IX-like small humanoid: 52.8 cm, 5.5 kg, 26 revolute joints
  (12 leg joints: DC motors with harmonic drives; 14 upper-body joints: RC servos).
  The real robot's drawings are not available; the layout follows the published totals
  and the proportions of comparable robots (ROBOTIS OP3, NAO).

  Frames: x forward, y left, z up. Every joint frame is parallel to the pelvis frame at the
  zero pose; yaw joints turn about +z, roll joints about +x, pitch joints about +y, on both
  sides (so right-hand rules, not mirror images: a positive pitch swings a limb backwards,
  a positive knee angle bends the knee forwards, a positive roll moves a limb to the left).

  Pelvis centre = origin of the link "pelvis" (the centre of the pelvis box).

  Legs (per side, prefix l_ / r_, joint order hip_yaw, hip_roll, hip_pitch, knee,
  ankle_pitch, ankle_roll):
    hip yaw axis          0.043 m left/right of the centre line, 0.012 m below the pelvis centre
    hip point             hip roll and hip pitch axes meet the yaw axis 0.018 m lower,
                          i.e. at (0, +-0.043, -0.030) from the pelvis centre (h0 = 0.030 m)
    thigh                 hip point to knee axis        0.125 m
    shank                 knee axis to ankle point      0.125 m (ankle pitch and roll axes meet)
    ankle to sole         ankle point to the bottom of the FSR pads 0.030 m
    sole                  0.10 m x 0.06 m plate, centred under the ankle point
  Upper body: waist_yaw, waist_pitch, neck_yaw, neck_pitch, and per arm shoulder_pitch,
  shoulder_roll, upper_arm_yaw, elbow_pitch, wrist_yaw (2 + 2 + 2 x 5 = 14).

  Height 0.528 m: from the ground (bottom of the FSR pads) to the top of the head box,
  standing with all joints at zero (straight legs):
    0.030 (ankle to sole) + 2 x 0.125 (legs) + 0.030 (hip point to pelvis centre)
    + 0.025 + 0.010 (waist joints) + 0.120 (torso, waist pitch to neck yaw)
    + 0.010 (neck joints) + 0.053 (neck pitch to top of head) = 0.528 m.

  Walking-ready pose: feet flat, each ankle point straight below its hip point,
  hip_pitch = -theta, knee = 2 theta, ankle_pitch = -theta, all other joints 0, with
  cos(theta) = (Zc - h0) / (2 x 0.125) = (0.2395 - 0.030) / 0.25 = 0.838,
  theta = 33.07 deg (knee 66.14 deg), so the pelvis centre is Zc = 0.2395 m above the
  ankle points and 0.2695 m above the ground.

  Masses (kg), each link a solid box, cylinder or sphere whose inertia the link carries:
    pelvis 0.60   waist_link 0.08   torso 1.42   neck_link 0.05   head 0.25
    per arm: shoulder_link 0.06, upper_arm 0.12 (cylinder), elbow_link 0.06,
             forearm 0.10 (cylinder), hand 0.06 (sphere)                      = 0.40
    per leg: hip_yaw_link 0.10, hip_roll_link 0.15, thigh 0.30, shank 0.30,
             ankle_link 0.10, foot 0.20 (inertia of the 0.10 x 0.06 x 0.012 plate) = 1.15
    total 3.20 upper body + 2.30 legs (42 %) = 5.50
  Small joint housings (waist_link, neck_link, shoulder/elbow links, hip and ankle links,
  which sit inside their neighbours) have no collision geometry.

  Motors: legs effort 8 N m, velocity 5.5 rad/s (harmonic drives); waist 2 N m, arms
  1.5 N m, neck 1 N m, all 6 rad/s (RC servos, about 0.17 s per 60 deg).

  FSR pads: each foot link carries exactly four <collision> boxes named fsr_front_left,
  fsr_front_right, fsr_back_left, fsr_back_right (0.02 x 0.015 x 0.002 m, centres at
  x = +-0.04, y = +-0.0225, z = -0.029 in the foot frame); they are the foot's only
  collision geometry, so all ground reaction goes through them. "left" is +y of the foot
  frame on both feet (the inner pads of the right foot are its left pads).
-->
<robot name="hsr_ix">
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="9.700000e-04" ixy="0" ixz="0" iyy="3.700000e-04" iyz="0" izz="1.090000e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.07 0.13 0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.07 0.13 0.05"/></geometry>
    </collision>
  </link>
  <link name="waist_link">
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="2.466667e-05" ixy="0" ixz="0" iyy="2.466667e-05" iyz="0" izz="4.800000e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.01"/></geometry>
    </visual>
  </link>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="1.42"/>
      <inertia ixx="3.751167e-03" ixy="0" ixz="0" iyy="2.189167e-03" iyz="0" izz="3.076667e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.08 0.14 0.11"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.08 0.14 0.11"/></geometry>
    </collision>
  </link>
  <link name="neck_link">
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="4.166667e-06" ixy="0" ixz="0" iyy="4.166667e-06" iyz="0" izz="7.500000e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.01"/></geometry>
    </visual>
  </link>
  <link name="head">
    <inertial>
      <origin xyz="0 0 0.028" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="1.541667e-04" ixy="0" ixz="0" iyy="1.541667e-04" iyz="0" izz="2.041667e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.028" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.028" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.05"/></geometry>
    </collision>
  </link>
  <link name="l_shoulder_link">
    <inertial>
      <origin xyz="0 0.01 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="6.500000e-06" ixy="0" ixz="0" iyy="9.000000e-06" iyz="0" izz="6.500000e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0.01 0" rpy="0 0 0"/>
      <geometry><box size="0.03 0.02 0.03"/></geometry>
    </visual>
  </link>
  <link name="l_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="4.572000e-05" ixy="0" ixz="0" iyy="4.572000e-05" iyz="0" izz="1.944000e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.018" length="0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.018" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="l_elbow_link">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="6.500000e-06" ixy="0" ixz="0" iyy="6.500000e-06" iyz="0" izz="9.000000e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.02"/></geometry>
    </visual>
  </link>
  <link name="l_forearm">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.562500e-05" ixy="0" ixz="0" iyy="3.562500e-05" iyz="0" izz="1.125000e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="l_hand">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.600000e-06" ixy="0" ixz="0" iyy="9.600000e-06" iyz="0" izz="9.600000e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <link name="r_shoulder_link">
    <inertial>
      <origin xyz="0 -0.01 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="6.500000e-06" ixy="0" ixz="0" iyy="9.000000e-06" iyz="0" izz="6.500000e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.01 0" rpy="0 0 0"/>
      <geometry><box size="0.03 0.02 0.03"/></geometry>
    </visual>
  </link>
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="4.572000e-05" ixy="0" ixz="0" iyy="4.572000e-05" iyz="0" izz="1.944000e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.018" length="0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.018" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="r_elbow_link">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="6.500000e-06" ixy="0" ixz="0" iyy="6.500000e-06" iyz="0" izz="9.000000e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.02"/></geometry>
    </visual>
  </link>
  <link name="r_forearm">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.562500e-05" ixy="0" ixz="0" iyy="3.562500e-05" iyz="0" izz="1.125000e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="r_hand">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.600000e-06" ixy="0" ixz="0" iyy="9.600000e-06" iyz="0" izz="9.600000e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <link name="l_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.009" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.603333e-05" ixy="0" ixz="0" iyy="1.603333e-05" iyz="0" izz="2.666667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.009" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.018"/></geometry>
    </visual>
  </link>
  <link name="l_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="3.125000e-05" ixy="0" ixz="0" iyy="3.656250e-05" iyz="0" izz="4.531250e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.04 0.03"/></geometry>
    </visual>
  </link>
  <link name="l_thigh">
    <inertial>
      <origin xyz="0 0 -0.0625" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="3.381250e-04" ixy="0" ixz="0" iyy="3.262500e-04" iyz="0" izz="1.131250e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0625" rpy="0 0 0"/>
      <geometry><box size="0.045 0.05 0.105"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0625" rpy="0 0 0"/>
      <geometry><box size="0.045 0.05 0.105"/></geometry>
    </collision>
  </link>
  <link name="l_shank">
    <inertial>
      <origin xyz="0 0 -0.0625" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="3.381250e-04" ixy="0" ixz="0" iyy="3.262500e-04" iyz="0" izz="1.131250e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0625" rpy="0 0 0"/>
      <geometry><box size="0.045 0.05 0.105"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0625" rpy="0 0 0"/>
      <geometry><box size="0.045 0.05 0.105"/></geometry>
    </collision>
  </link>
  <link name="l_ankle_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.437500e-05" ixy="0" ixz="0" iyy="2.083333e-05" iyz="0" izz="3.020833e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.045 0.03"/></geometry>
    </visual>
  </link>
  <link name="l_foot">
    <inertial>
      <origin xyz="0 0 -0.022" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="6.240000e-05" ixy="0" ixz="0" iyy="1.690667e-04" iyz="0" izz="2.266667e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.022" rpy="0 0 0"/>
      <geometry><box size="0.1 0.06 0.012"/></geometry>
    </visual>
    <collision name="fsr_front_left">
      <origin xyz="0.04 0.0225 -0.029" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.002"/></geometry>
    </collision>
    <collision name="fsr_front_right">
      <origin xyz="0.04 -0.0225 -0.029" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.002"/></geometry>
    </collision>
    <collision name="fsr_back_left">
      <origin xyz="-0.04 0.0225 -0.029" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.002"/></geometry>
    </collision>
    <collision name="fsr_back_right">
      <origin xyz="-0.04 -0.0225 -0.029" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.002"/></geometry>
    </collision>
  </link>
  <link name="r_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.009" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.603333e-05" ixy="0" ixz="0" iyy="1.603333e-05" iyz="0" izz="2.666667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.009" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.018"/></geometry>
    </visual>
  </link>
  <link name="r_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="3.125000e-05" ixy="0" ixz="0" iyy="3.656250e-05" iyz="0" izz="4.531250e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.04 0.03"/></geometry>
    </visual>
  </link>
  <link name="r_thigh">
    <inertial>
      <origin xyz="0 0 -0.0625" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="3.381250e-04" ixy="0" ixz="0" iyy="3.262500e-04" iyz="0" izz="1.131250e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0625" rpy="0 0 0"/>
      <geometry><box size="0.045 0.05 0.105"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0625" rpy="0 0 0"/>
      <geometry><box size="0.045 0.05 0.105"/></geometry>
    </collision>
  </link>
  <link name="r_shank">
    <inertial>
      <origin xyz="0 0 -0.0625" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="3.381250e-04" ixy="0" ixz="0" iyy="3.262500e-04" iyz="0" izz="1.131250e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0625" rpy="0 0 0"/>
      <geometry><box size="0.045 0.05 0.105"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0625" rpy="0 0 0"/>
      <geometry><box size="0.045 0.05 0.105"/></geometry>
    </collision>
  </link>
  <link name="r_ankle_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.437500e-05" ixy="0" ixz="0" iyy="2.083333e-05" iyz="0" izz="3.020833e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.045 0.03"/></geometry>
    </visual>
  </link>
  <link name="r_foot">
    <inertial>
      <origin xyz="0 0 -0.022" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="6.240000e-05" ixy="0" ixz="0" iyy="1.690667e-04" iyz="0" izz="2.266667e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.022" rpy="0 0 0"/>
      <geometry><box size="0.1 0.06 0.012"/></geometry>
    </visual>
    <collision name="fsr_front_left">
      <origin xyz="0.04 0.0225 -0.029" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.002"/></geometry>
    </collision>
    <collision name="fsr_front_right">
      <origin xyz="0.04 -0.0225 -0.029" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.002"/></geometry>
    </collision>
    <collision name="fsr_back_left">
      <origin xyz="-0.04 0.0225 -0.029" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.002"/></geometry>
    </collision>
    <collision name="fsr_back_right">
      <origin xyz="-0.04 -0.0225 -0.029" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.002"/></geometry>
    </collision>
  </link>
  <joint name="waist_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="waist_link"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="2" velocity="6"/>
  </joint>
  <joint name="waist_pitch" type="revolute">
    <parent link="waist_link"/>
    <child link="torso"/>
    <origin xyz="0 0 0.01" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="1" effort="2" velocity="6"/>
  </joint>
  <joint name="neck_yaw" type="revolute">
    <parent link="torso"/>
    <child link="neck_link"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="1" velocity="6"/>
  </joint>
  <joint name="neck_pitch" type="revolute">
    <parent link="neck_link"/>
    <child link="head"/>
    <origin xyz="0 0 0.01" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="1" velocity="6"/>
  </joint>
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="torso"/>
    <child link="l_shoulder_link"/>
    <origin xyz="0 0.075 0.095" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="1.5" velocity="6"/>
  </joint>
  <joint name="l_shoulder_roll" type="revolute">
    <parent link="l_shoulder_link"/>
    <child link="l_upper_arm"/>
    <origin xyz="0 0.02 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="2.8" effort="1.5" velocity="6"/>
  </joint>
  <joint name="l_upper_arm_yaw" type="revolute">
    <parent link="l_upper_arm"/>
    <child link="l_elbow_link"/>
    <origin xyz="0 0 -0.075" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="1.5" velocity="6"/>
  </joint>
  <joint name="l_elbow_pitch" type="revolute">
    <parent link="l_elbow_link"/>
    <child link="l_forearm"/>
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="0.05" effort="1.5" velocity="6"/>
  </joint>
  <joint name="l_wrist_yaw" type="revolute">
    <parent link="l_forearm"/>
    <child link="l_hand"/>
    <origin xyz="0 0 -0.075" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="1.5" velocity="6"/>
  </joint>
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="torso"/>
    <child link="r_shoulder_link"/>
    <origin xyz="0 -0.075 0.095" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="1.5" velocity="6"/>
  </joint>
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder_link"/>
    <child link="r_upper_arm"/>
    <origin xyz="0 -0.02 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.8" upper="0.2" effort="1.5" velocity="6"/>
  </joint>
  <joint name="r_upper_arm_yaw" type="revolute">
    <parent link="r_upper_arm"/>
    <child link="r_elbow_link"/>
    <origin xyz="0 0 -0.075" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="1.5" velocity="6"/>
  </joint>
  <joint name="r_elbow_pitch" type="revolute">
    <parent link="r_elbow_link"/>
    <child link="r_forearm"/>
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="0.05" effort="1.5" velocity="6"/>
  </joint>
  <joint name="r_wrist_yaw" type="revolute">
    <parent link="r_forearm"/>
    <child link="r_hand"/>
    <origin xyz="0 0 -0.075" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="1.5" velocity="6"/>
  </joint>
  <joint name="l_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="l_hip_yaw_link"/>
    <origin xyz="0 0.043 -0.012" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="8" velocity="5.5"/>
  </joint>
  <joint name="l_hip_roll" type="revolute">
    <parent link="l_hip_yaw_link"/>
    <child link="l_hip_roll_link"/>
    <origin xyz="0 0 -0.018" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="8" velocity="5.5"/>
  </joint>
  <joint name="l_hip_pitch" type="revolute">
    <parent link="l_hip_roll_link"/>
    <child link="l_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.8" effort="8" velocity="5.5"/>
  </joint>
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/>
    <child link="l_shank"/>
    <origin xyz="0 0 -0.125" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.05" upper="2.4" effort="8" velocity="5.5"/>
  </joint>
  <joint name="l_ankle_pitch" type="revolute">
    <parent link="l_shank"/>
    <child link="l_ankle_link"/>
    <origin xyz="0 0 -0.125" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="8" velocity="5.5"/>
  </joint>
  <joint name="l_ankle_roll" type="revolute">
    <parent link="l_ankle_link"/>
    <child link="l_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="8" velocity="5.5"/>
  </joint>
  <joint name="r_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="r_hip_yaw_link"/>
    <origin xyz="0 -0.043 -0.012" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="8" velocity="5.5"/>
  </joint>
  <joint name="r_hip_roll" type="revolute">
    <parent link="r_hip_yaw_link"/>
    <child link="r_hip_roll_link"/>
    <origin xyz="0 0 -0.018" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="8" velocity="5.5"/>
  </joint>
  <joint name="r_hip_pitch" type="revolute">
    <parent link="r_hip_roll_link"/>
    <child link="r_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.8" effort="8" velocity="5.5"/>
  </joint>
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/>
    <child link="r_shank"/>
    <origin xyz="0 0 -0.125" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.05" upper="2.4" effort="8" velocity="5.5"/>
  </joint>
  <joint name="r_ankle_pitch" type="revolute">
    <parent link="r_shank"/>
    <child link="r_ankle_link"/>
    <origin xyz="0 0 -0.125" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="8" velocity="5.5"/>
  </joint>
  <joint name="r_ankle_roll" type="revolute">
    <parent link="r_ankle_link"/>
    <child link="r_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="8" velocity="5.5"/>
  </joint>
</robot>
