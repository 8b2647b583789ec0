<?xml version="1.0"?>
<!-- Error class (inertia): a negative mass. -->
<robot name="bad_mass">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="hinge" type="continuous"><parent link="base"/><child link="lever"/></joint>
  <link name="lever">
    <inertial>
      <mass value="-2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
</robot>
