<?xml version="1.0"?>
<!-- Error class: a moving body that is a point mass on its joint's axis. The joint moves nothing
     that has inertia about its axis, so the mass matrix is singular. -->
<robot name="bad_point_mass_on_axis">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="spin" type="continuous">
    <parent link="base"/>
    <child link="weight"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="weight">
    <inertial>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
</robot>
