<?xml version="1.0"?>
<robot name="panda">
 <link name="panda_link0">
  <inertial>
   <origin rpy="0 0 0" xyz="-0.041018 -0.00014 0.049974" />
   <mass value="0.629769" />
   <inertia ixx="0.00315" ixy="8.2904e-07" ixz="0.00015" iyy="0.00388" iyz="8.2299e-06" izz="0.004285" />
  </inertial>
 </link>
 <link name="panda_link1">
  <inertial>
   <origin rpy="0 0 0" xyz="0.003875 0.002081 -0.04762" />
   <mass value="4.970684" />
   <inertia ixx="0.70337" ixy="-0.000139" ixz="0.006772" iyy="0.70661" iyz="0.019169" izz="0.009117" />
  </inertial>
 </link>
 <link name="panda_link2">
  <inertial>
   <origin rpy="0 0 0" xyz="-0.003141 -0.02872  0.003495" />
   <mass value="0.646926" />
   <inertia ixx="0.007962" ixy="-0.003925" ixz="0.010254" iyy="0.02811" iyz="0.000704" izz="0.025995" />
  </inertial>
 </link>
 <link name="panda_link3">
  <inertial>
   <origin rpy="0 0 0" xyz="2.7518e-02 3.9252e-02 -6.6502e-02" />
   <mass value="3.228604" />
   <inertia ixx="0.037242" ixy="-0.004761" ixz="-0.011396" iyy="0.036155" iyz="-0.012805" izz="0.01083" />
  </inertial>
 </link>
 <joint name="panda_joint1" type="revolute">
  <origin rpy="0 0 0" xyz="0 0 0.333" />
  <parent link="panda_link0" />
  <child link="panda_link1" />
  <axis xyz="0 0 1" />
  <limit effort="87.0" lower="-2.8973" upper="2.8973" velocity="2.175" />
  <dynamics D="1" K="7000" damping="0.003" friction="0.0" mu_coulomb="0" mu_viscous="16" />
 </joint>
 <joint name="panda_joint2" type="revolute">
  <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0" />
  <parent link="panda_link1" />
  <child link="panda_link2" />
  <axis xyz="0 0 1" />
  <limit effort="87.0" lower="-1.7628" upper="1.7628" velocity="2.175" />
  <dynamics D="1" K="7000" damping="0.003" friction="0.0" mu_coulomb="0" mu_viscous="16" />
 </joint>
 <joint name="panda_joint3" type="revolute">
  <origin rpy="1.5707963267948966 0 0" xyz="0 -0.316 0" />
  <parent link="panda_link2" />
  <child link="panda_link3" />
  <axis xyz="0 0 1" />
  <limit effort="87.0" lower="-2.8973" upper="2.8973" velocity="2.175" />
  <dynamics D="1" K="7000" damping="0.003" friction="0.0" mu_coulomb="0" mu_viscous="16" />
 </joint>
</robot>
