<?xml version="1.0"?>
<!-- A massless leaf chain: 'forearm' is moved by 'elbow' and has no <inertial>, nor has the
     link fixed to it. Refused with massless_joints: error; locked by default. -->
<robot name="bad_missing_inertial">
  <link name="upper_arm"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <link name="forearm"/>
  <joint name="forearm_to_marker" type="fixed">
    <parent link="forearm"/>
    <child link="marker"/>
  </joint>
  <link name="marker"/>
</robot>
