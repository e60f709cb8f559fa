<?xml version="1.0"?>
<robot name="solo">
 <link name="base_link">
  <inertial>
   <origin rpy="0 0 0" xyz="0 0 0" />
   <mass value="1.16115091" />
   <inertia ixx="0.00578574" ixy="0.0" ixz="0.0" iyy="0.01938108" iyz="0.0" izz="0.02476124" />
  </inertial>
  <contact>
   <lateral_friction value="1.0" />
   <restitution value="0.5" />
  </contact>
 </link>
 <link name="FL_SHOULDER">
  <inertial>
   <mass value="0.14853845" />
   <origin rpy="0 0 0" xyz="-0.07870700 0.01 0." />
   <inertia ixx="0.00003024" ixy="0.00004671" ixz="0.0" iyy="0.00041193" iyz="0.0" izz="0.00041107" />
  </inertial>
 </link>
 <link name="FL_UPPER_LEG">
  <inertial>
   <origin rpy="0 0 0" xyz="0.00001377 0.01935853 -0.07870700" />
   <mass value="0.14853845" />
   <inertia ixx="0.00041107" ixy="0.0" ixz="0.0" iyy="0.00041193" iyz="0.00004671" izz="0.00003024" />
  </inertial>
  <contact>
   <lateral_friction value="1.0" />
   <restitution value="0.5" />
  </contact>
 </link>
 <link name="FR_SHOULDER">
  <inertial>
   <mass value="0.14853845" />
   <origin rpy="0 0 0" xyz="-0.07870700 -0.01 0." />
   <inertia ixx="0.00003024" ixy="-0.00004671" ixz="0.0" iyy="0.00041193" iyz="0.0" izz="0.00041107" />
  </inertial>
 </link>
 <link name="FR_UPPER_LEG">
  <inertial>
   <origin rpy="0 0 0" xyz="-0.00001377 -0.01935853 -0.07870700" />
   <mass value="0.14853845" />
   <inertia ixx="0.00041107" ixy="0.0" ixz="0.0" iyy="0.00041193" iyz="-0.00004671" izz="0.00003024" />
  </inertial>
  <contact>
   <lateral_friction value="1.0" />
   <restitution value="0.5" />
  </contact>
 </link>
 <link name="HL_SHOULDER">
  <inertial>
   <mass value="0.14853845" />
   <origin rpy="0 0 0" xyz="0.07870700 0.01 0." />
   <inertia ixx="0.00003024" ixy="0.00004671" ixz="0.0" iyy="0.00041193" iyz="0.0" izz="0.00041107" />
  </inertial>
 </link>
 <link name="HR_SHOULDER">
  <inertial>
   <mass value="0.14853845" />
   <origin rpy="0 0 0" xyz="0.07870700 -0.01 0." />
   <inertia ixx="0.00003024" ixy="-0.00004671" ixz="0.0" iyy="0.00041193" iyz="0.0" izz="0.00041107" />
  </inertial>
 </link>
 <joint name="FL_HAA" type="revolute">
  <parent link="base_link" />
  <child link="FL_SHOULDER" />
  <limit effort="1000" lower="-10" upper="10" velocity="1000" />
  <axis xyz="1 0 0" />
  <origin rpy="0 0 0" xyz="0.1946 0.0875 0" />
  <dynamics damping="0.0" friction="0.0" />
 </joint>
 <joint name="FR_HAA" type="revolute">
  <parent link="base_link" />
  <child link="FR_SHOULDER" />
  <limit effort="1000" lower="-10" upper="10" velocity="1000" />
  <axis xyz="1 0 0" />
  <origin rpy="0 0 0" xyz="0.1946 -0.0875 0" />
  <dynamics damping="0.0" friction="0.0" />
 </joint>
 <joint name="HL_HAA" type="revolute">
  <parent link="base_link" />
  <child link="HL_SHOULDER" />
  <limit effort="1000" lower="-10" upper="10" velocity="1000" />
  <axis xyz="1 0 0" />
  <origin rpy="0 0 0" xyz="-0.1946 0.0875 0" />
  <dynamics damping="0.0" friction="0.0" />
 </joint>
 <joint name="HR_HAA" type="revolute">
  <parent link="base_link" />
  <child link="HR_SHOULDER" />
  <limit effort="1000" lower="-10" upper="10" velocity="1000" />
  <axis xyz="1 0 0" />
  <origin rpy="0 0 0" xyz="-0.1946 -0.0875 0" />
  <dynamics damping="0.0" friction="0.0" />
 </joint>
 <joint name="FL_HFE" type="revolute">
  <parent link="FL_SHOULDER" />
  <child link="FL_UPPER_LEG" />
  <limit effort="1000" lower="-10" upper="10" velocity="1000" />
  <axis xyz="0 1 0" />
  <origin rpy="0 0 0" xyz="0 0.014 0" />
  <dynamics damping="0.0" friction="0.0" />
 </joint>
 <joint name="FR_HFE" type="revolute">
  <parent link="FR_SHOULDER" />
  <child link="FR_UPPER_LEG" />
  <limit effort="1000" lower="-10" upper="10" velocity="1000" />
  <axis xyz="0 1 0" />
  <origin rpy="0 0 0" xyz="0 -0.014 0" />
  <dynamics damping="0.0" friction="0.0" />
 </joint>
</robot>
