<?xml version="1.0"?>
<robot name="zoo">
 <link name="base">
  <inertial>
   <origin xyz="0.01 -0.02 0.05" rpy="0.1 -0.2 0.3" />
   <mass value="3.2" />
   <inertia ixx="0.041" ixy="0.002" ixz="-0.001" iyy="0.052" iyz="0.003" izz="0.063" />
  </inertial>
 </link>
 <link name="camera">
  <inertial>
   <origin xyz="0.02 0.0 0.0" rpy="0.0 0.0 0.0" />
   <mass value="0.15" />
   <inertia ixx="0.0001" ixy="0.0" ixz="0.0" iyy="0.0002" iyz="0.0" izz="0.0002" />
  </inertial>
 </link>
 <link name="torso">
  <inertial>
   <origin xyz="0.0 0.01 0.12" rpy="0.0 0.0 0.0" />
   <mass value="2.5" />
   <inertia ixx="0.03" ixy="0.0" ixz="0.001" iyy="0.028" iyz="0.0" izz="0.012" />
  </inertial>
 </link>
 <link name="thigh">
  <inertial>
   <origin xyz="0.0 0.0 -0.17" rpy="0.3 0.2 -0.1" />
   <mass value="1.4" />
   <inertia ixx="0.014" ixy="0.0" ixz="0.0" iyy="0.015" iyz="0.0" izz="0.002" />
  </inertial>
 </link>
 <link name="shin">
  <inertial>
   <origin xyz="0.01 0.0 -0.15" rpy="0.0 0.0 0.0" />
   <mass value="0.9" />
   <inertia ixx="0.008" ixy="0.0001" ixz="0.0" iyy="0.0085" iyz="0.0" izz="0.001" />
  </inertial>
 </link>
 <link name="ankle_mount">
  <inertial>
   <origin xyz="0.0 0.01 -0.02" rpy="-0.5 0.4 1.1" />
   <mass value="0.3" />
   <inertia ixx="0.0004" ixy="0.0" ixz="0.0" iyy="0.0006" iyz="0.0" izz="0.0005" />
  </inertial>
 </link>
 <link name="foot">
  <inertial>
   <origin xyz="0.03 0.0 -0.01" rpy="0.0 0.15 0.0" />
   <mass value="0.45" />
   <inertia ixx="0.0003" ixy="0.0" ixz="0.00002" iyy="0.0011" iyz="0.0" izz="0.0012" />
  </inertial>
 </link>
 <link name="sole" />
 <link name="head">
  <inertial>
   <origin xyz="0.02 0.0 0.07" rpy="0.2 0.0 0.6" />
   <mass value="0.8" />
   <inertia ixx="0.0035" ixy="0.0" ixz="0.0" iyy="0.003" iyz="0.0002" izz="0.0025" />
  </inertial>
 </link>
 <link name="upper_arm">
  <inertial>
   <origin xyz="0.0 0.12 0.0" rpy="1.2 0.0 0.0" />
   <mass value="1.1" />
   <inertia ixx="0.006" ixy="0.0" ixz="0.0" iyy="0.006" iyz="0.0" izz="0.0012" />
  </inertial>
 </link>
 <link name="forearm">
  <inertial>
   <origin xyz="0.1 0.0 0.0" rpy="0.0 -0.7 0.2" />
   <mass value="0.7" />
   <inertia ixx="0.0008" ixy="0.0" ixz="0.0" iyy="0.0031" iyz="0.0" izz="0.003" />
  </inertial>
 </link>
 <link name="hand">
  <inertial>
   <origin xyz="0.04 0.0 0.01" rpy="0.0 0.0 0.0" />
   <mass value="0.35" />
   <inertia ixx="0.0002" ixy="0.0" ixz="0.0" iyy="0.0003" iyz="0.0" izz="0.0003" />
  </inertial>
 </link>
 <link name="tool">
  <inertial>
   <origin xyz="0.0 0.0 0.03" rpy="0.3 0.0 0.0" />
   <mass value="0.2" />
   <inertia ixx="0.0001" ixy="0.0" ixz="0.0" iyy="0.0001" iyz="0.0" izz="0.00005" />
  </inertial>
 </link>
 <link name="carriage">
  <inertial>
   <origin xyz="0.0 0.0 0.02" rpy="0.0 0.0 0.0" />
   <mass value="0.6" />
   <inertia ixx="0.0007" ixy="0.0" ixz="0.0" iyy="0.0007" iyz="0.0" izz="0.001" />
  </inertial>
 </link>
 <link name="rotor">
  <inertial>
   <origin xyz="0.03 0.0 0.01" rpy="0.0 0.0 0.0" />
   <mass value="0.25" />
   <inertia ixx="0.0002" ixy="0.0" ixz="0.0" iyy="0.0002" iyz="0.0" izz="0.0003" />
  </inertial>
 </link>
 <joint name="torso_joint" type="continuous">
  <parent link="base" />
  <child link="torso" />
  <origin xyz="0.0 0.0 0.3" rpy="0.0 0.0 0.3" />
  <axis xyz="0 0 1" />
 </joint>
 <joint name="slide_joint" type="prismatic">
  <parent link="base" />
  <child link="carriage" />
  <origin xyz="0.2 0.1 0.0" rpy="0.0 0.0 0.0" />
  <axis xyz="0 2 0" />
  <limit lower="-0.5" upper="0.5" effort="100" velocity="1" />
 </joint>
 <joint name="camera_mount" type="fixed">
  <parent link="base" />
  <child link="camera" />
  <origin xyz="0.15 0.0 0.1" rpy="0.0 0.25 0.0" />
 </joint>
 <joint name="leg_joint" type="revolute">
  <parent link="torso" />
  <child link="thigh" />
  <origin xyz="0.05 -0.12 -0.1" rpy="0.4 -0.2 0.1" />
  <axis xyz="1 2 -0.5" />
  <limit lower="-1.2" upper="1.2" effort="50" velocity="5" />
 </joint>
 <joint name="neck_joint" type="revolute">
  <parent link="torso" />
  <child link="head" />
  <origin xyz="0.0 0.0 0.28" rpy="0.0 0.0 -0.4" />
  <axis xyz="0 -1 0" />
  <limit lower="-0.8" upper="0.8" effort="10" velocity="3" />
  <mimic joint="elbow_joint" multiplier="0.5" offset="0.1" />
 </joint>
 <joint name="arm_joint" type="continuous">
  <parent link="torso" />
  <child link="upper_arm" />
  <origin xyz="0.0 0.18 0.2" rpy="-0.3 0.0 0.0" />
  <axis xyz="0.2 1 0.4" />
 </joint>
 <joint name="carriage_spin" type="continuous">
  <parent link="carriage" />
  <child link="rotor" />
  <origin xyz="0.0 0.0 0.05" rpy="0.2 0.0 0.0" />
  <axis xyz="0 0 -1" />
 </joint>
 <joint name="knee_joint" type="revolute">
  <parent link="thigh" />
  <child link="shin" />
  <origin xyz="0.0 0.02 -0.35" rpy="0.0 0.5 0.0" />
  <axis xyz="0 0 -1" />
  <limit lower="-2.0" upper="0.2" effort="50" velocity="5" />
 </joint>
 <joint name="elbow_joint" type="revolute">
  <parent link="upper_arm" />
  <child link="forearm" />
  <origin xyz="0.0 0.25 0.0" rpy="0.0 0.0 0.7" />
  <axis xyz="0 1 0" />
  <limit lower="-2.5" upper="2.5" effort="30" velocity="5" />
 </joint>
 <joint name="shin_to_ankle_mount" type="fixed">
  <parent link="shin" />
  <child link="ankle_mount" />
  <origin xyz="0.0 0.0 -0.3" rpy="0.1 0.0 -0.2" />
 </joint>
 <joint name="wrist_joint" type="continuous">
  <parent link="forearm" />
  <child link="hand" />
  <origin xyz="0.22 0.0 0.0" rpy="0.0 0.0 0.0" />
  <axis xyz="1 0 0" />
 </joint>
 <joint name="ankle_joint" type="prismatic">
  <parent link="ankle_mount" />
  <child link="foot" />
  <origin xyz="0.0 0.0 -0.04" rpy="0.0 -0.3 0.0" />
  <axis xyz="0.3 -1 2" />
  <limit lower="-0.1" upper="0.1" effort="200" velocity="1" />
 </joint>
 <joint name="tool_fixed" type="fixed">
  <parent link="hand" />
  <child link="tool" />
  <origin xyz="0.09 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
 </joint>
 <joint name="sole_fixed" type="fixed">
  <parent link="foot" />
  <child link="sole" />
  <origin xyz="0.02 0.0 -0.03" rpy="0.0 0.0 0.0" />
 </joint>
</robot>
