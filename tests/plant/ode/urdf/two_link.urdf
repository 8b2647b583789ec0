<?xml version="1.0"?>
<!-- FK test chain: base -(revolute, tilted origin and axis)- arm -(prismatic)- slider
     -(fixed)- tip -(fixed)- marker. Offsets and rotated inertial frames everywhere, so that
     the COM placement of the ODE bodies and the fixed-joint merging are exercised. -->
<robot name="two_link">
  <link name="base">
    <inertial>
      <origin xyz="0.05 -0.02 0.1" rpy="0.3 -0.2 0.5"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.0015" izz="0.025"/>
    </inertial>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0.1 0.2 0.3" rpy="0.4 0.1 -0.3"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2" upper="2" velocity="5" effort="50"/>
  </joint>
  <link name="arm">
    <inertial>
      <origin xyz="0.2 0 0.05" rpy="0 0.2 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.011"/>
    </inertial>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="arm"/>
    <child link="slider"/>
    <origin xyz="0.4 0 0" rpy="0 0 0.7"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="0.3" velocity="1" effort="100"/>
  </joint>
  <link name="slider">
    <inertial>
      <origin xyz="0.03 0.01 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.0012"/>
    </inertial>
  </link>
  <joint name="tip_joint" type="fixed">
    <parent link="slider"/>
    <child link="tip"/>
    <origin xyz="0.1 0.05 -0.02" rpy="0.2 0.3 0.1"/>
  </joint>
  <link name="tip">
    <inertial>
      <origin xyz="0.01 0 0.02" rpy="0.1 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0004"/>
    </inertial>
  </link>
  <joint name="marker_joint" type="fixed">
    <parent link="tip"/>
    <child link="marker"/>
    <origin xyz="0 0 0.05" rpy="0 -0.4 0"/>
  </joint>
  <link name="marker"/>
</robot>
