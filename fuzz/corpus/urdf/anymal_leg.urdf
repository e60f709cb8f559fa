<?xml version="1.0"?>
<robot name="anymal">
 <link name="base">
  <collision>
   <origin rpy="0 0 0" xyz="0 0 0" />
   <geometry>
    <box size="0.58 0.14 0.18" />
   </geometry>
  </collision>
  <collision>
   <origin rpy="0 1.57079632679 0" xyz="0.2175 0.07 0" />
   <geometry>
    <cylinder length="0.145" radius="0.09" />
   </geometry>
  </collision>
  <collision>
   <origin rpy="0 1.57079632679 0" xyz="-0.2175 0.07 0" />
   <geometry>
    <cylinder length="0.145" radius="0.09" />
   </geometry>
  </collision>
  <collision>
   <origin rpy="0 1.57079632679 0" xyz="0.2175 -0.07 0" />
   <geometry>
    <cylinder length="0.145" radius="0.09" />
   </geometry>
  </collision>
  <collision>
   <origin rpy="0 1.57079632679 0" xyz="-0.2175 -0.07 0" />
   <geometry>
    <cylinder length="0.145" radius="0.09" />
   </geometry>
  </collision>
  <self_filter>
   <origin rpy="0 0 0" xyz="0 0 0" />
   <geometry>
    <box size="1.05 0.5 0.5" />
   </geometry>
  </self_filter>
 </link>
 <link name="LF_HAA">
  <inertial>
   <origin rpy="0 0 0" xyz="-0.063 7e-05 0.00046" />
   <mass value="2.04" />
   <inertia ixx="0.001053013" ixy="4.527e-05" ixz="8.855e-05" iyy="0.001805509" iyz="9.909e-05" izz="0.001765827" />
  </inertial>
 </link>
 <link name="LF_HIP">
  <inertial>
   <origin rpy="0 0 0" xyz="0 0 0" />
   <mass value="0.001" />
   <inertia ixx="0.000001" ixy="0.0" ixz="0.0" iyy="0.000001" iyz="0.0" izz="0.000001" />
  </inertial>
 </link>
 <link name="LF_hip_fixed">
  <inertial>
   <origin rpy="0 0 0" xyz="0.048 0.008 -0.003" />
   <mass value="0.74" />
   <inertia ixx="0.001393106" ixy="8.4012e-05" ixz="2.3378e-05" iyy="0.003798579" iyz="7.1319e-05" izz="0.003897509" />
  </inertial>
 </link>
 <link name="LF_HFE">
  <collision>
   <origin rpy="0 1.57079632679 0" xyz="-0.07 0 0" />
   <geometry>
    <cylinder length="0.14" radius="0.05" />
   </geometry>
  </collision>
  <inertial>
   <origin rpy="0 0 0" xyz="-0.063 7e-05 0.00046" />
   <mass value="2.04" />
   <inertia ixx="0.001053013" ixy="4.527e-05" ixz="8.855e-05" iyy="0.001805509" iyz="9.909e-05" izz="0.001765827" />
  </inertial>
 </link>
 <link name="LF_THIGH">
  <inertial>
   <origin rpy="0 0 0" xyz="0 0 0" />
   <mass value="0.001" />
   <inertia ixx="0.000001" ixy="0.0" ixz="0.0" iyy="0.000001" iyz="0.0" izz="0.000001" />
  </inertial>
 </link>
 <link name="LF_thigh_fixed">
  <collision>
   <origin rpy="1.57079632679 0 0" xyz="0 0.04 0" />
   <geometry>
    <cylinder length="0.08" radius="0.065" />
   </geometry>
  </collision>
  <collision>
   <origin rpy="0 0 0" xyz="0 0.03 -0.1413135" />
   <geometry>
    <box size="0.075 0.06 0.282627" />
   </geometry>
  </collision>
  <inertial>
   <origin rpy="0 0 0" xyz="0.0 0.018 -0.169" />
   <mass value="1.03" />
   <inertia ixx="0.018644469" ixy="5.2e-08" ixz="1.0157e-05" iyy="0.019312599" iyz="0.002520077" izz="0.002838361" />
  </inertial>
 </link>
 <link name="LF_KFE">
  <collision>
   <origin rpy="0 1.57079632679 0" xyz="-0.07 0 0" />
   <geometry>
    <cylinder length="0.14" radius="0.05" />
   </geometry>
  </collision>
  <inertial>
   <origin rpy="0 0 0" xyz="-0.063 7e-05 0.00046" />
   <mass value="2.04" />
   <inertia ixx="0.001053013" ixy="4.527e-05" ixz="8.855e-05" iyy="0.001805509" iyz="9.909e-05" izz="0.001765827" />
  </inertial>
 </link>
 <link name="LF_SHANK">
  <inertial>
   <origin rpy="0 0 0" xyz="0 0 0" />
   <mass value="0.001" />
   <inertia ixx="0.000001" ixy="0.0" ixz="0.0" iyy="0.000001" iyz="0.0" izz="0.000001" />
  </inertial>
 </link>
 <link name="LF_shank_fixed">
  <collision>
   <origin rpy="1.57079632679 0 0" xyz="0 0.02 0" />
   <geometry>
    <cylinder length="0.04" radius="0.06" />
   </geometry>
  </collision>
  <collision>
   <origin rpy="1.57079632679 0 0" xyz="0.057499 0.02 0" />
   <geometry>
    <box size="0.114998 0.0675 0.04" />
   </geometry>
  </collision>
  <inertial>
   <origin rpy="0 0 0" xyz="0.03463 0.00688 0.00098" />
   <mass value="0.33742" />
   <inertia ixx="0.00032748005" ixy="2.142561e-05" ixz="1.33942e-05" iyy="0.00110974122" iyz="7.601e-08" izz="0.00089388521" />
  </inertial>
 </link>
 <link name="LF_FOOT">
  <collision>
   <origin rpy="0 0 0" xyz="0 0 0.168985" />
   <geometry>
    <cylinder length="0.282504" radius="0.0175" />
   </geometry>
  </collision>
  <collision>
   <origin xyz="0 0 0.0225" />
   <geometry>
    <sphere radius="0.03" />
   </geometry>
  </collision>
  <inertial>
   <origin rpy="0 0 0" xyz="0.00948 -0.00948 0.1468" />
   <mass value="0.25" />
   <inertia ixx="0.00317174097" ixy="2.63048e-06" ixz="6.815581e-05" iyy="0.00317174092" iyz="6.815583e-05" izz="8.319196e-05" />
  </inertial>
 </link>
 <joint name="base_LF_HAA" type="fixed">
  <parent link="base" />
  <child link="LF_HAA" />
  <origin rpy="2.61799387799 0 0.0" xyz="0.2999 0.104 0.0" />
 </joint>
 <joint name="LF_HAA" type="revolute">
  <parent link="LF_HAA" />
  <child link="LF_HIP" />
  <origin rpy="0 0 0" xyz="0 0 0" />
  <axis xyz="1 0 0" />
  <limit effort="80.0" lower="-0.72" upper="0.49" velocity="7.5" />
  <dynamics damping="0.0" friction="0.0" />
 </joint>
 <joint name="LF_HIP_LF_hip_fixed" type="fixed">
  <parent link="LF_HIP" />
  <child link="LF_hip_fixed" />
  <origin rpy="-2.61799387799 0 0.0" xyz="0 0 0" />
 </joint>
 <joint name="LF_hip_fixed_LF_HFE" type="fixed">
  <parent link="LF_hip_fixed" />
  <child link="LF_HFE" />
  <origin rpy="0 0 1.57079632679" xyz="0.0599 0.08381 0.0" />
 </joint>
 <joint name="LF_HFE" type="revolute">
  <parent link="LF_HFE" />
  <child link="LF_THIGH" />
  <origin rpy="0 0 0" xyz="0 0 0" />
  <axis xyz="1 0 0" />
  <limit effort="80.0" lower="-9.42477796077" upper="9.42477796077" velocity="7.5" />
  <dynamics damping="0.0" friction="0.0" />
 </joint>
 <joint name="LF_THIGH_LF_thigh_fixed" type="fixed">
  <parent link="LF_THIGH" />
  <child link="LF_thigh_fixed" />
  <origin rpy="0 0 -1.57079632679" xyz="0 0 0" />
 </joint>
 <joint name="LF_thigh_fixed_LF_KFE" type="fixed">
  <parent link="LF_thigh_fixed" />
  <child link="LF_KFE" />
  <origin rpy="0 0 1.57079632679" xyz="0.0 0.1003 -0.285" />
 </joint>
 <joint name="LF_KFE" type="revolute">
  <parent link="LF_KFE" />
  <child link="LF_SHANK" />
  <origin rpy="0 0 0" xyz="0 0 0" />
  <axis xyz="1 0 0" />
  <limit effort="80.0" lower="-9.42477796077" upper="9.42477796077" velocity="7.5" />
  <dynamics damping="0.0" friction="0.0" />
 </joint>
 <joint name="LF_shank_LF_shank_fixed" type="fixed">
  <parent link="LF_SHANK" />
  <child link="LF_shank_fixed" />
  <origin rpy="0 0 -1.57079632679" xyz="0 0 0" />
 </joint>
 <joint name="LF_shank_fixed_LF_FOOT" type="fixed">
  <parent link="LF_shank_fixed" />
  <child link="LF_FOOT" />
  <origin rpy="0 0 0" xyz="0.08795 0.01305 -0.33797" />
 </joint>
</robot>
