<?xml version="1.0"?>
<!-- Error class: an unknown joint type ('spherical' is not URDF). -->
<robot name="bad_joint_type">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="ball"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="shoulder" type="spherical"><parent link="base"/><child link="ball"/></joint>
</robot>
