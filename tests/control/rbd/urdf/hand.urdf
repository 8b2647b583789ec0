<?xml version="1.0"?>
<!-- A forearm and hand with the features of public humanoid files (written for moth's tests):
     - a point mass (mass > 0, all-zero tensor) on a link fixed to the palm ('palm_sensor'), and
       a frame with a declared mass 0 and zero tensor ('palm_camera');
     - a massless finger chain: 'thumb_prox' and 'thumb_dist' carry <inertial> with mass 0,
       'thumb_tip' none; with massless_joints: lock, 'thumb_1' and 'thumb_2' are held at 0;
     - mimic joints: 'finger_2' follows 'finger_1' (multiplier 0.8, offset 0.1 rad) and
       'grip_right' follows 'grip_left' (multiplier -1); locked at their offsets by default;
     - non-unit axes: "0 2 0", "1 1 0", "0 0 2" (normalised by the loader). -->
<robot name="hand">
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.006" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="wrist_pitch" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 2 0"/>
    <limit lower="-1.2" upper="1.2" velocity="3" effort="20"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="palm_to_sensor" type="fixed">
    <parent link="palm"/>
    <child link="palm_sensor"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="palm_sensor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="palm_to_camera" type="fixed">
    <parent link="palm_sensor"/>
    <child link="palm_camera"/>
    <origin xyz="0 0 0" rpy="-1.5708 0 -1.5708"/>
  </joint>
  <link name="palm_camera">
    <inertial>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="finger_1" type="revolute">
    <parent link="palm"/>
    <child link="finger_prox"/>
    <origin xyz="0.03 0 -0.1" rpy="0 0 0"/>
    <axis xyz="1 1 0"/>
    <limit lower="0" upper="1.5" velocity="5" effort="2"/>
  </joint>
  <link name="finger_prox">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="5e-6" ixy="0" ixz="0" iyy="5e-6" iyz="0" izz="1e-6"/>
    </inertial>
  </link>
  <joint name="finger_2" type="revolute">
    <parent link="finger_prox"/>
    <child link="finger_dist"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="1 1 0"/>
    <limit lower="0" upper="1.5" velocity="5" effort="2"/>
    <mimic joint="finger_1" multiplier="0.8" offset="0.1"/>
  </joint>
  <link name="finger_dist">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="3e-6" ixy="0" ixz="0" iyy="3e-6" iyz="0" izz="1e-6"/>
    </inertial>
  </link>
  <joint name="grip_left" type="prismatic">
    <parent link="palm"/>
    <child link="jaw_left"/>
    <origin xyz="0 0.02 -0.1" rpy="0 0 0"/>
    <axis xyz="0 0 2"/>
    <limit lower="-0.02" upper="0.02" velocity="0.1" effort="30"/>
  </joint>
  <link name="jaw_left">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="4e-6" ixy="0" ixz="0" iyy="4e-6" iyz="0" izz="2e-6"/>
    </inertial>
  </link>
  <joint name="grip_right" type="prismatic">
    <parent link="palm"/>
    <child link="jaw_right"/>
    <origin xyz="0 -0.02 -0.1" rpy="0 0 0"/>
    <axis xyz="0 0 2"/>
    <limit lower="-0.02" upper="0.02" velocity="0.1" effort="30"/>
    <mimic joint="grip_left" multiplier="-1"/>
  </joint>
  <link name="jaw_right">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="4e-6" ixy="0" ixz="0" iyy="4e-6" iyz="0" izz="2e-6"/>
    </inertial>
  </link>
  <joint name="thumb_1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_prox"/>
    <origin xyz="-0.03 0 -0.06" rpy="0 0.4 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="1.0" velocity="5" effort="2"/>
  </joint>
  <link name="thumb_prox">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="thumb_2" type="revolute">
    <parent link="thumb_prox"/>
    <child link="thumb_dist"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.2" velocity="5" effort="2"/>
  </joint>
  <link name="thumb_dist">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="thumb_dist_to_tip" type="fixed">
    <parent link="thumb_dist"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 -0.025" rpy="0 0 0"/>
  </joint>
  <link name="thumb_tip"/>
</robot>
