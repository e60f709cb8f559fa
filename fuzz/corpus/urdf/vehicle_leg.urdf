<?xml version="1.0"?>
<robot name="quadruped_walking_vehicle">
 <link name="torso">
  <inertial>
   <origin xyz="0 0 0" rpy="0 0 0" />
   <mass value="150" />
   <inertia ixx="2.3125" ixy="0" ixz="0" iyy="15.90625" iyz="0" izz="16.65625" />
  </inertial>
  <visual name="torso_visual">
   <origin xyz="0 0 0" rpy="0 0 0" />
   <geometry>
    <box size="1.1 0.35 0.25" />
   </geometry>
  </visual>
  <collision name="torso_collision">
   <origin xyz="0 0 0" rpy="0 0 0" />
   <geometry>
    <box size="1.1 0.35 0.25" />
   </geometry>
  </collision>
 </link>
 <link name="FL_hip">
  <inertial>
   <origin xyz="0 0.0425 0" rpy="0 0 0" />
   <mass value="6" />
   <inertia ixx="0.0090125" ixy="0" ixz="0" iyy="0.0108" iyz="0" izz="0.0090125" />
  </inertial>
  <visual name="FL_hip_visual">
   <origin xyz="0 0.0425 0" rpy="1.5707963267948966 0 0" />
   <geometry>
    <cylinder radius="0.06" length="0.085" />
   </geometry>
  </visual>
  <collision name="FL_hip_collision">
   <origin xyz="0 0.0425 0" rpy="1.5707963267948966 0 0" />
   <geometry>
    <cylinder radius="0.06" length="0.085" />
   </geometry>
  </collision>
 </link>
 <link name="FR_hip">
  <inertial>
   <origin xyz="0 -0.0425 0" rpy="0 0 0" />
   <mass value="6" />
   <inertia ixx="0.0090125" ixy="0" ixz="0" iyy="0.0108" iyz="0" izz="0.0090125" />
  </inertial>
  <visual name="FR_hip_visual">
   <origin xyz="0 -0.0425 0" rpy="1.5707963267948966 0 0" />
   <geometry>
    <cylinder radius="0.06" length="0.085" />
   </geometry>
  </visual>
  <collision name="FR_hip_collision">
   <origin xyz="0 -0.0425 0" rpy="1.5707963267948966 0 0" />
   <geometry>
    <cylinder radius="0.06" length="0.085" />
   </geometry>
  </collision>
 </link>
 <link name="RL_hip">
  <inertial>
   <origin xyz="0 0.0425 0" rpy="0 0 0" />
   <mass value="6" />
   <inertia ixx="0.0090125" ixy="0" ixz="0" iyy="0.0108" iyz="0" izz="0.0090125" />
  </inertial>
  <visual name="RL_hip_visual">
   <origin xyz="0 0.0425 0" rpy="1.5707963267948966 0 0" />
   <geometry>
    <cylinder radius="0.06" length="0.085" />
   </geometry>
  </visual>
  <collision name="RL_hip_collision">
   <origin xyz="0 0.0425 0" rpy="1.5707963267948966 0 0" />
   <geometry>
    <cylinder radius="0.06" length="0.085" />
   </geometry>
  </collision>
 </link>
 <joint name="FL_hip_roll" type="revolute">
  <parent link="torso" />
  <child link="FL_hip" />
  <origin xyz="0.475 0.175 -0.09" rpy="0 0 0" />
  <axis xyz="1 0 0" />
  <limit lower="-0.6" upper="0.6" effort="250" velocity="20" />
  <dynamics damping="0" friction="0" />
 </joint>
 <joint name="FR_hip_roll" type="revolute">
  <parent link="torso" />
  <child link="FR_hip" />
  <origin xyz="0.475 -0.175 -0.09" rpy="0 0 0" />
  <axis xyz="1 0 0" />
  <limit lower="-0.6" upper="0.6" effort="250" velocity="20" />
  <dynamics damping="0" friction="0" />
 </joint>
 <joint name="RL_hip_roll" type="revolute">
  <parent link="torso" />
  <child link="RL_hip" />
  <origin xyz="-0.475 0.175 -0.09" rpy="0 0 0" />
  <axis xyz="1 0 0" />
  <limit lower="-0.6" upper="0.6" effort="250" velocity="20" />
  <dynamics damping="0" friction="0" />
 </joint>
</robot>
