<?xml version="1.0"?>
<!-- The Jacobs Rugbot (Pathak et al., SSRR 2007): 35 kg tracked base, ~0.5 m x 0.5 m footprint,
     0.33 m high body, active front flippers, and the sensors of the paper's Fig. 4.
     base_link lies on the ground below the centre of the footprint (x forward, z up), so a
     sensor's z is its height above flat ground. This file is the one source of every mount
     pose: the simulator and the perception read it (through tf), nothing repeats it. -->
<robot name="rugbot">
  <material name="rugbot_orange"><color rgba="0.95 0.45 0.05 1"/></material>
  <material name="track_black"><color rgba="0.12 0.12 0.12 1"/></material>
  <material name="sensor_blue"><color rgba="0.10 0.25 0.75 1"/></material>
  <material name="sensor_grey"><color rgba="0.55 0.55 0.55 1"/></material>

  <link name="base_link"/>

  <!-- Body between the tracks: 0.40 long (the track wheels reach 5 cm past it, so they meet a
       step first), 0.34 wide, 0.25 high, 0.08 above the ground. -->
  <link name="chassis_link">
    <visual><origin xyz="0 0 0.125"/><geometry><box size="0.40 0.34 0.25"/></geometry>
      <material name="rugbot_orange"/></visual>
    <collision><origin xyz="0 0 0.125"/><geometry><box size="0.40 0.34 0.25"/></geometry></collision>
    <inertial><origin xyz="0 0 0.1"/><mass value="27.0"/>
      <inertia ixx="0.40" iyy="0.70" izz="0.82" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="chassis_joint" type="fixed">
    <parent link="base_link"/><child link="chassis_link"/><origin xyz="0 0 0.08"/>
  </joint>

  <!-- Tracks: 0.50 long, 0.08 wide, 0.26 high (wheel radius 0.13 m, Remark 3.2). -->
  <link name="track_left_link">
    <visual><geometry><box size="0.50 0.08 0.26"/></geometry><material name="track_black"/></visual>
    <collision><geometry><box size="0.50 0.08 0.26"/></geometry></collision>
    <inertial><mass value="3.0"/><inertia ixx="0.02" iyy="0.08" izz="0.07" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="track_left_joint" type="fixed">
    <parent link="base_link"/><child link="track_left_link"/><origin xyz="0 0.21 0.13"/>
  </joint>
  <link name="track_right_link">
    <visual><geometry><box size="0.50 0.08 0.26"/></geometry><material name="track_black"/></visual>
    <collision><geometry><box size="0.50 0.08 0.26"/></geometry></collision>
    <inertial><mass value="3.0"/><inertia ixx="0.02" iyy="0.08" izz="0.07" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="track_right_joint" type="fixed">
    <parent link="base_link"/><child link="track_right_link"/><origin xyz="0 -0.21 0.13"/>
  </joint>

  <!-- Front flippers on the front axle; angle 0 points straight ahead, positive lifts the tips. -->
  <link name="flipper_left_link">
    <visual><origin xyz="0.13 0 0"/><geometry><box size="0.26 0.05 0.08"/></geometry>
      <material name="track_black"/></visual>
    <collision><origin xyz="0.13 0 0"/><geometry><box size="0.26 0.05 0.08"/></geometry></collision>
    <inertial><origin xyz="0.13 0 0"/><mass value="0.5"/>
      <inertia ixx="0.001" iyy="0.003" izz="0.003" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="flipper_left_joint" type="revolute">
    <parent link="base_link"/><child link="flipper_left_link"/><origin xyz="0.25 0.275 0.13"/>
    <axis xyz="0 -1 0"/><limit lower="-1.57" upper="1.57" effort="200" velocity="1.0"/>
  </joint>
  <link name="flipper_right_link">
    <visual><origin xyz="0.13 0 0"/><geometry><box size="0.26 0.05 0.08"/></geometry>
      <material name="track_black"/></visual>
    <collision><origin xyz="0.13 0 0"/><geometry><box size="0.26 0.05 0.08"/></geometry></collision>
    <inertial><origin xyz="0.13 0 0"/><mass value="0.5"/>
      <inertia ixx="0.001" iyy="0.003" izz="0.003" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="flipper_right_joint" type="revolute">
    <parent link="base_link"/><child link="flipper_right_link"/><origin xyz="0.25 -0.275 0.13"/>
    <axis xyz="0 -1 0"/><limit lower="-1.57" upper="1.57" effort="200" velocity="1.0"/>
    <mimic joint="flipper_left_joint"/>
  </joint>

  <!-- Sensor mast at the front of the body. -->
  <link name="mast_link">
    <visual><origin xyz="0 0 0.04"/><geometry><box size="0.06 0.06 0.08"/></geometry>
      <material name="sensor_grey"/></visual>
  </link>
  <joint name="mast_joint" type="fixed">
    <parent link="base_link"/><child link="mast_link"/><origin xyz="0.17 0 0.33"/>
  </joint>

  <!-- Front laser (LRFF): Hokuyo URG-04LX, horizontal, 0.40 m above the ground. -->
  <link name="laser_front">
    <visual><geometry><cylinder radius="0.025" length="0.04"/></geometry><material name="sensor_blue"/></visual>
  </link>
  <joint name="laser_front_joint" type="fixed">
    <parent link="base_link"/><child link="laser_front"/><origin xyz="0.20 0 0.40"/>
  </joint>

  <!-- Inclined laser (LRFD): same device, 0.40 m high (Table I h_LRF), pitched 77 deg below the
       horizontal (Fig. 10), so its centre beam 341 meets flat ground ~0.09 m ahead of it. -->
  <link name="laser_down">
    <visual><geometry><cylinder radius="0.025" length="0.04"/></geometry><material name="sensor_blue"/></visual>
  </link>
  <joint name="laser_down_joint" type="fixed">
    <parent link="base_link"/><child link="laser_down"/>
    <origin xyz="0.24 0 0.40" rpy="0 1.343903524 0"/>
  </joint>

  <!-- XSens MTi gyro at the centre of the body. -->
  <link name="imu_link"/>
  <joint name="imu_joint" type="fixed">
    <parent link="base_link"/><child link="imu_link"/><origin xyz="0 0 0.20"/>
  </joint>

  <!-- Cameras look forward, x along the optical axis (REP 103 body frames). -->
  <link name="camera_link">
    <visual><geometry><box size="0.03 0.06 0.04"/></geometry><material name="sensor_grey"/></visual>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="base_link"/><child link="camera_link"/><origin xyz="0.23 0.08 0.30"/>
  </joint>
  <link name="thermal_link">
    <visual><geometry><box size="0.04 0.05 0.05"/></geometry><material name="sensor_grey"/></visual>
  </link>
  <joint name="thermal_joint" type="fixed">
    <parent link="base_link"/><child link="thermal_link"/><origin xyz="0.23 -0.08 0.30"/>
  </joint>
  <link name="swissranger_link">
    <visual><geometry><box size="0.04 0.06 0.06"/></geometry><material name="sensor_grey"/></visual>
  </link>
  <joint name="swissranger_joint" type="fixed">
    <parent link="base_link"/><child link="swissranger_link"/><origin xyz="0.24 0 0.27" rpy="0 0.17 0"/>
  </joint>
  <link name="stereo_link">
    <visual><geometry><box size="0.04 0.14 0.04"/></geometry><material name="sensor_grey"/></visual>
  </link>
  <joint name="stereo_joint" type="fixed">
    <parent link="base_link"/><child link="stereo_link"/><origin xyz="0.17 0 0.45" rpy="0 0.17 0"/>
  </joint>
  <link name="co2_link"/>
  <joint name="co2_joint" type="fixed">
    <parent link="base_link"/><child link="co2_link"/><origin xyz="0.10 0.12 0.33"/>
  </joint>
</robot>
