<?xml version="1.0"?>
<!-- One prismatic joint: origin yaw +90 deg turns the axis -x of the joint frame into
     world -y. Carriage mass 4 kg. -->
<robot name="slider">
  <link name="base">
    <inertial>
      <mass value="5.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/>
    </inertial>
  </link>
  <joint name="rail" type="prismatic">
    <parent link="base"/>
    <child link="carriage"/>
    <origin xyz="0.1 0 0.2" rpy="0 0 1.5707963267948966"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1" upper="1" velocity="2" effort="100"/>
  </joint>
  <link name="carriage">
    <inertial>
      <origin xyz="0.05 0.02 0" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
</robot>
