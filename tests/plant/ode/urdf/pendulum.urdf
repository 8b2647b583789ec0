<?xml version="1.0"?>
<!-- One hinge about world z at 1 m height; arm COM 0.3 m out on x.
     Inertia about the axis: izz + m d^2 = 0.01 + 2 * 0.3^2 = 0.19 kg m^2. -->
<robot name="pendulum">
  <link name="base">
    <inertial>
      <mass value="5.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/>
    </inertial>
  </link>
  <joint name="pivot" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" velocity="10" effort="10"/>
  </joint>
  <link name="arm">
    <inertial>
      <origin xyz="0.3 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
</robot>
