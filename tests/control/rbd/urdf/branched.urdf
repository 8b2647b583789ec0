<?xml version="1.0"?>
<!-- A branched tree of every supported kind: revolute, continuous and prismatic joints,
     fixed joints with and without mass (merged into their parent body), a moving link whose
     mass sits on a link fixed to it, oblique axes, rotated joint and inertial origins and
     off-diagonal inertias. -->
<robot name="branched">
  <link name="torso">
    <inertial>
      <origin xyz="0.02 -0.01 0.05" rpy="0.1 0.2 -0.1"/>
      <mass value="5.0"/>
      <inertia ixx="0.08" ixy="0.004" ixz="-0.002" iyy="0.06" iyz="0.003" izz="0.05"/>
    </inertial>
  </link>
  <joint name="torso_to_imu" type="fixed">
    <parent link="torso"/>
    <child link="imu"/>
    <origin xyz="0.05 0.02 0.1" rpy="0 0.3 0"/>
  </joint>
  <link name="imu">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="torso_to_marker" type="fixed">
    <parent link="torso"/>
    <child link="marker"/>
    <origin xyz="-0.1 0 0.2" rpy="0.5 -0.4 0.3"/>
  </joint>
  <link name="marker"/>
  <joint name="a_hip" type="revolute">
    <parent link="torso"/>
    <child link="thigh"/>
    <origin xyz="0.1 -0.1 -0.15" rpy="0.1 -0.2 0.3"/>
    <axis xyz="0.6 0 0.8"/>
    <limit lower="-1.5" upper="1.2" velocity="6" effort="80"/>
  </joint>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0.01 -0.15" rpy="0 0 0.2"/>
      <mass value="1.2"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.011" iyz="-0.0005" izz="0.003"/>
    </inertial>
  </link>
  <joint name="a_slide" type="prismatic">
    <parent link="thigh"/>
    <child link="slider"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 0.6 -0.8"/>
    <limit lower="-0.1" upper="0.2" velocity="1" effort="200"/>
  </joint>
  <link name="slider">
    <inertial>
      <origin xyz="0.01 0 -0.05" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.002" ixy="0" ixz="0.0002" iyy="0.002" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="slider_tip_joint" type="fixed">
    <parent link="slider"/>
    <child link="slider_tip"/>
    <origin xyz="0 0 -0.12" rpy="0.2 0 0"/>
  </joint>
  <link name="slider_tip">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="a_wheel" type="continuous">
    <parent link="slider_tip"/>
    <child link="wheel"/>
    <origin xyz="0.03 0 -0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit velocity="20" effort="5"/>
  </joint>
  <link name="wheel">
    <inertial>
      <origin xyz="0 0.005 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0006"/>
    </inertial>
  </link>
  <joint name="b_neck" type="continuous">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0 0 0.3" rpy="0 0 0.4"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0.02 0 0.08" rpy="0.3 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.003"/>
    </inertial>
  </link>
  <joint name="b_eye" type="revolute">
    <parent link="head"/>
    <child link="eye"/>
    <origin xyz="0.08 0.03 0.1" rpy="0 0.5 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" velocity="10" effort="1"/>
  </joint>
  <link name="eye">
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/>
    </inertial>
  </link>
  <joint name="c_arm" type="revolute">
    <parent link="torso"/>
    <child link="arm"/>
    <origin xyz="-0.05 0.15 0.2" rpy="-0.3 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="5" effort="40"/>
  </joint>
  <link name="arm"/>
  <joint name="c_arm_weight_joint" type="fixed">
    <parent link="arm"/>
    <child link="arm_weight"/>
    <origin xyz="0 0.05 -0.2" rpy="0 0 0.7"/>
  </joint>
  <link name="arm_weight">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.001"/>
    </inertial>
  </link>
</robot>
