<?xml version="1.0"?>
<!-- Error class: an inertia that is not positive definite (ixy too large: eigenvalues
     -0.01, 0.03, 0.01 kg m^2). -->
<robot name="bad_inertia">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="hinge" type="continuous"><parent link="base"/><child link="lever"/></joint>
  <link name="lever">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0.02" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
</robot>
