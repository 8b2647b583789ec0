<?xml version="1.0"?>
<!-- Error class: a closed kinematic loop. 'd' is the child of both 'b_to_d' and 'c_to_d'. -->
<robot name="bad_loop">
  <link name="a"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="c"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="d"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="a_to_b" type="continuous"><parent link="a"/><child link="b"/></joint>
  <joint name="a_to_c" type="continuous"><parent link="a"/><child link="c"/></joint>
  <joint name="b_to_d" type="continuous"><parent link="b"/><child link="d"/></joint>
  <joint name="c_to_d" type="continuous"><parent link="c"/><child link="d"/></joint>
</robot>
