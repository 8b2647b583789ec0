<?xml version="1.0"?>
<!-- Bodies that rbd accepts and ODE cannot integrate: a massless intermediate link between two
     joints ('gimbal', <inertial> with mass 0) and a moving body made only of point masses
     ('bob' and 'bob_side', fixed to it; zero tensors). The mass matrix stays positive definite
     at every configuration: the two points are never both on the yaw axis ('bob_side' is off
     the pitch plane y = 0). Also a point-mass 'imu' fixed to the hub. -->
<robot name="point_masses">
  <link name="hub">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.015"/>
    </inertial>
  </link>
  <joint name="hub_to_imu" type="fixed">
    <parent link="hub"/>
    <child link="imu"/>
    <origin xyz="0.05 0.01 0.02" rpy="0 0 0"/>
  </joint>
  <link name="imu">
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="yaw" type="continuous">
    <parent link="hub"/>
    <child link="gimbal"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="gimbal">
    <inertial>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="pitch" type="revolute">
    <parent link="gimbal"/>
    <child link="bob"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 2 0"/>
    <limit lower="-1.0" upper="1.0" velocity="5" effort="10"/>
  </joint>
  <link name="bob">
    <inertial>
      <origin xyz="0.1 0 -0.5" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="bob_to_side" type="fixed">
    <parent link="bob"/>
    <child link="bob_side"/>
    <origin xyz="-0.1 0.05 -0.5" rpy="0 0 0"/>
  </joint>
  <link name="bob_side">
    <inertial>
      <mass value="0.3"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
</robot>
