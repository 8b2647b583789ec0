<?xml version="1.0"?>
<!-- Error class: a body whose merged inertia breaks the triangle inequality. 'shell' (valid)
     and 'core' (principal moments 0.01, 0.01, 0.05: no rigid body has them) share one centre
     of mass, so the merged body has 0.02, 0.02, 0.06 kg m^2. -->
<robot name="bad_merged_triangle">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="elbow" type="revolute">
    <parent link="base"/>
    <child link="shell"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <link name="shell"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="shell_to_core" type="fixed">
    <parent link="shell"/>
    <child link="core"/>
  </joint>
  <link name="core"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.05"/></inertial></link>
</robot>
