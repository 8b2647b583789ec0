<?xml version="1.0" encoding="utf-8"?>
<!-- The parts of a ROS robot description that carry no dynamics, as public humanoid files have
     them (written for moth's tests); the loader must ignore all of them:
     - a massless root link ('base_link', no <inertial>) fixed to the real pelvis by a joint
       without <origin>, as the JVRC-1 and UR files do;
     - <visual> and <collision> meshes with package:// names that resolve nowhere, several
       <collision> elements on one link;
     - top-level <gazebo> (plugin, reference, sensor), <transmission> whose <joint> children name
       real joints, and top-level <sensor> elements with <parent> and <camera> (JVRC-1);
     - a fixed joint with a non-standard attribute (dont_collapse, Unitree G1);
     - numbers with an upper-case exponent ("2.5E-02");
     - a chain of mimic joints (finger_dist's parent is itself a mimic joint), multipliers 2 and
       -2 and an offset, as on the JVRC-1 hands. Locked: 2 DOF (hip, grip), 7.38 kg. -->
<robot name="ros_extras" xmlns:xacro="http://ros.org/wiki/xacro">
  <material name="grey">
    <color rgba="0.5 0.5 0.5 1"/>
  </material>
  <gazebo>
    <plugin filename="libgazebo_ros_control.so" name="ros_control">
      <robotNamespace>/ros_extras</robotNamespace>
    </plugin>
  </gazebo>
  <link name="base_link"/>
  <joint name="base_to_pelvis" type="fixed">
    <parent link="base_link"/>
    <child link="pelvis"/>
  </joint>
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 1.5708"/>
      <geometry>
        <mesh filename="package://nowhere_description/meshes/pelvis.dae" scale="1 -1 1"/>
      </geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <geometry>
        <mesh filename="package:///nowhere_description/meshes/pelvis_collision.STL"/>
      </geometry>
    </collision>
    <collision name="seat">
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
  </link>
  <gazebo reference="pelvis">
    <mu1>0.9</mu1>
    <sensor name="imu" type="imu">
      <update_rate>1000.0</update_rate>
    </sensor>
  </gazebo>
  <joint name="hip" type="revolute">
    <parent link="pelvis"/>
    <child link="thigh"/>
    <origin xyz="0 0.1 -0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="100" velocity="5"/>
    <dynamics damping="1.0" friction="1.0"/>
  </joint>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="2.5E-02" ixy="0" ixz="0" iyy="2.5E-02" iyz="0" izz="4E-03"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.3"/>
      </geometry>
    </collision>
  </link>
  <joint name="thigh_marker_joint" type="fixed" dont_collapse="true">
    <parent link="thigh"/>
    <child link="thigh_marker"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
  </joint>
  <link name="thigh_marker"></link>
  <transmission name="hip_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <actuator name="hip_motor">
      <mechanicalReduction>1.0</mechanicalReduction>
    </actuator>
    <joint name="hip">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
  </transmission>
  <joint name="grip" type="revolute">
    <parent link="pelvis"/>
    <child link="grip_base"/>
    <origin xyz="0.1 0 0.1" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0" effort="10" velocity="5"/>
  </joint>
  <link name="grip_base">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="3E-04" ixy="0" ixz="0" iyy="3E-04" iyz="0" izz="1E-04"/>
    </inertial>
  </link>
  <joint name="finger_prox_joint" type="revolute">
    <parent link="grip_base"/>
    <child link="finger_prox"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.6" upper="0" effort="10" velocity="10"/>
    <mimic joint="grip" multiplier="2" offset="0"/>
  </joint>
  <link name="finger_prox">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="6E-06" ixy="0" ixz="0" iyy="6E-06" iyz="0" izz="2E-06"/>
    </inertial>
  </link>
  <joint name="finger_dist_joint" type="revolute">
    <parent link="finger_prox"/>
    <child link="finger_dist"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.6" effort="10" velocity="10"/>
    <mimic joint="grip" multiplier="-2" offset="0.1"/>
  </joint>
  <link name="finger_dist">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="2E-06" ixy="0" ixz="0" iyy="2E-06" iyz="0" izz="1E-06"/>
    </inertial>
  </link>
  <sensor name="head_camera" update_rate="30.0">
    <origin xyz="0.1 0 0.2" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <camera>
      <image width="640" height="480" hfov="1.0" format="RGB8" near="0.05" far="10.0"/>
    </camera>
  </sensor>
  <sensor name="range" update_rate="100.0">
    <parent link="pelvis"/>
    <ray>
      <horizontal samples="100" resolution="1" min_angle="" max_angle=""/>
    </ray>
  </sensor>
</robot>
