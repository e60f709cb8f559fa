<?xml version="1.0"?>
<robot name="ur5">
 <link name="base_link">
  <inertial>
   <mass value="4.0" />
   <origin rpy="0 0 0" xyz="0.0 0.0 0.0" />
   <inertia ixx="0.00443333156" ixy="0.0" ixz="0.0" iyy="0.00443333156" iyz="0.0" izz="0.0072" />
  </inertial>
 </link>
 <link name="shoulder_link">
  <inertial>
   <mass value="3.7" />
   <origin rpy="0 0 0" xyz="0.0 0.0 0.0" />
   <inertia ixx="0.010267495893" ixy="0.0" ixz="0.0" iyy="0.010267495893" iyz="0.0" izz="0.00666" />
  </inertial>
 </link>
 <link name="upper_arm_link">
  <inertial>
   <mass value="8.393" />
   <origin rpy="0 0 0" xyz="0.0 0.0 0.28" />
   <inertia ixx="0.22689067591" ixy="0.0" ixz="0.0" iyy="0.22689067591" iyz="0.0" izz="0.0151074" />
  </inertial>
 </link>
 <link name="base">
  <inertial>
   <mass value="0" />
   <origin rpy="0 0 0" xyz="0 0 0" />
   <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
  </inertial>
 </link>
 <link name="world" />
 <joint name="world_joint" type="fixed">
  <parent link="world" />
  <child link="base_link" />
  <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.0" />
 </joint>
 <joint name="shoulder_pan_joint" type="revolute">
  <parent link="base_link" />
  <child link="shoulder_link" />
  <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.089159" />
  <axis xyz="0 0 1" />
  <limit effort="150.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.15" />
  <dynamics damping="0.0" friction="0.0" />
 </joint>
 <joint name="base_link-base_fixed_joint" type="fixed">
  <origin rpy="0 0 -3.14159265359" xyz="0 0 0" />
  <parent link="base_link" />
  <child link="base" />
 </joint>
 <joint name="shoulder_lift_joint" type="revolute">
  <parent link="shoulder_link" />
  <child link="upper_arm_link" />
  <origin rpy="0.0 1.57079632679 0.0" xyz="0.0 0.13585 0.0" />
  <axis xyz="0 1 0" />
  <limit effort="150.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.15" />
  <dynamics damping="0.0" friction="0.0" />
 </joint>
</robot>
