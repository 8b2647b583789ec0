<?xml version="1.0"?>
<!-- Single pendulum for the analytic checks: a 1 kg base and a 2 kg rod on a hinge about +y
     through the base origin, rod centre of mass 0.5 m below the hinge. -->
<robot name="pendulum">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/>
    </inertial>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="base"/>
    <child link="rod"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" velocity="10" effort="50"/>
  </joint>
  <link name="rod">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.167" ixy="0" ixz="0" iyy="0.167" iyz="0" izz="0.002"/>
    </inertial>
  </link>
</robot>
