<?xml version="1.0"?>
<!-- Load-carrying quadruped walking vehicle of the trotting-control paper (Table 1).
     Every number and choice is documented in models/README.md. x forward, y left, z up.
     No world link: the loader adds the free-flyer (root_joint) above `torso`. -->
<robot name="quadruped_walking_vehicle">

  <link name="torso">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="150"/>
      <inertia ixx="2.3125" ixy="0" ixz="0" iyy="15.90625" iyz="0" izz="16.65625"/>
    </inertial>
    <visual name="torso_visual">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="1.1 0.35 0.25"/>
      </geometry>
    </visual>
    <collision name="torso_collision">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="1.1 0.35 0.25"/>
      </geometry>
    </collision>
  </link>

  <joint name="FL_hip_roll" type="revolute">
    <parent link="torso"/>
    <child link="FL_hip"/>
    <origin xyz="0.475 0.175 -0.09" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="250" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="FL_hip">
    <inertial>
      <origin xyz="0 0.0425 0" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.0090125" ixy="0" ixz="0" iyy="0.0108" iyz="0" izz="0.0090125"/>
    </inertial>
    <visual name="FL_hip_visual">
      <origin xyz="0 0.0425 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.085"/>
      </geometry>
    </visual>
    <collision name="FL_hip_collision">
      <origin xyz="0 0.0425 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.085"/>
      </geometry>
    </collision>
  </link>

  <joint name="FL_hip_pitch" type="revolute">
    <parent link="FL_hip"/>
    <child link="FL_thigh"/>
    <origin xyz="0 0.085 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="300" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="FL_thigh">
    <inertial>
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <mass value="4.5"/>
      <inertia ixx="0.0378375" ixy="0" ixz="0" iyy="0.0378375" iyz="0" izz="0.0036"/>
    </inertial>
    <visual name="FL_thigh_visual">
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.31"/>
      </geometry>
    </visual>
    <collision name="FL_thigh_collision">
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.31"/>
      </geometry>
    </collision>
  </link>

  <joint name="FL_knee" type="revolute">
    <parent link="FL_thigh"/>
    <child link="FL_shank"/>
    <origin xyz="0 0 -0.31" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0" effort="500" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="FL_shank">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="4.5"/>
      <inertia ixx="0.0347625" ixy="0" ixz="0" iyy="0.0347625" iyz="0" izz="0.002025"/>
    </inertial>
    <visual name="FL_shank_visual">
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.3"/>
      </geometry>
    </visual>
    <collision name="FL_shank_collision">
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.3"/>
      </geometry>
    </collision>
  </link>

  <joint name="FL_foot_fixed" type="fixed">
    <parent link="FL_shank"/>
    <child link="FL_foot"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
  </joint>

  <link name="FL_foot">
    <visual name="FL_foot_visual">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
    </visual>
    <collision name="FL_foot_collision">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
    </collision>
  </link>

  <joint name="FR_hip_roll" type="revolute">
    <parent link="torso"/>
    <child link="FR_hip"/>
    <origin xyz="0.475 -0.175 -0.09" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="250" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="FR_hip">
    <inertial>
      <origin xyz="0 -0.0425 0" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.0090125" ixy="0" ixz="0" iyy="0.0108" iyz="0" izz="0.0090125"/>
    </inertial>
    <visual name="FR_hip_visual">
      <origin xyz="0 -0.0425 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.085"/>
      </geometry>
    </visual>
    <collision name="FR_hip_collision">
      <origin xyz="0 -0.0425 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.085"/>
      </geometry>
    </collision>
  </link>

  <joint name="FR_hip_pitch" type="revolute">
    <parent link="FR_hip"/>
    <child link="FR_thigh"/>
    <origin xyz="0 -0.085 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="300" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="FR_thigh">
    <inertial>
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <mass value="4.5"/>
      <inertia ixx="0.0378375" ixy="0" ixz="0" iyy="0.0378375" iyz="0" izz="0.0036"/>
    </inertial>
    <visual name="FR_thigh_visual">
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.31"/>
      </geometry>
    </visual>
    <collision name="FR_thigh_collision">
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.31"/>
      </geometry>
    </collision>
  </link>

  <joint name="FR_knee" type="revolute">
    <parent link="FR_thigh"/>
    <child link="FR_shank"/>
    <origin xyz="0 0 -0.31" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0" effort="500" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="FR_shank">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="4.5"/>
      <inertia ixx="0.0347625" ixy="0" ixz="0" iyy="0.0347625" iyz="0" izz="0.002025"/>
    </inertial>
    <visual name="FR_shank_visual">
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.3"/>
      </geometry>
    </visual>
    <collision name="FR_shank_collision">
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.3"/>
      </geometry>
    </collision>
  </link>

  <joint name="FR_foot_fixed" type="fixed">
    <parent link="FR_shank"/>
    <child link="FR_foot"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
  </joint>

  <link name="FR_foot">
    <visual name="FR_foot_visual">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
    </visual>
    <collision name="FR_foot_collision">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
    </collision>
  </link>

  <joint name="RL_hip_roll" type="revolute">
    <parent link="torso"/>
    <child link="RL_hip"/>
    <origin xyz="-0.475 0.175 -0.09" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="250" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="RL_hip">
    <inertial>
      <origin xyz="0 0.0425 0" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.0090125" ixy="0" ixz="0" iyy="0.0108" iyz="0" izz="0.0090125"/>
    </inertial>
    <visual name="RL_hip_visual">
      <origin xyz="0 0.0425 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.085"/>
      </geometry>
    </visual>
    <collision name="RL_hip_collision">
      <origin xyz="0 0.0425 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.085"/>
      </geometry>
    </collision>
  </link>

  <joint name="RL_hip_pitch" type="revolute">
    <parent link="RL_hip"/>
    <child link="RL_thigh"/>
    <origin xyz="0 0.085 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="300" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="RL_thigh">
    <inertial>
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <mass value="4.5"/>
      <inertia ixx="0.0378375" ixy="0" ixz="0" iyy="0.0378375" iyz="0" izz="0.0036"/>
    </inertial>
    <visual name="RL_thigh_visual">
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.31"/>
      </geometry>
    </visual>
    <collision name="RL_thigh_collision">
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.31"/>
      </geometry>
    </collision>
  </link>

  <joint name="RL_knee" type="revolute">
    <parent link="RL_thigh"/>
    <child link="RL_shank"/>
    <origin xyz="0 0 -0.31" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0" effort="500" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="RL_shank">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="4.5"/>
      <inertia ixx="0.0347625" ixy="0" ixz="0" iyy="0.0347625" iyz="0" izz="0.002025"/>
    </inertial>
    <visual name="RL_shank_visual">
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.3"/>
      </geometry>
    </visual>
    <collision name="RL_shank_collision">
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.3"/>
      </geometry>
    </collision>
  </link>

  <joint name="RL_foot_fixed" type="fixed">
    <parent link="RL_shank"/>
    <child link="RL_foot"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
  </joint>

  <link name="RL_foot">
    <visual name="RL_foot_visual">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
    </visual>
    <collision name="RL_foot_collision">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
    </collision>
  </link>

  <joint name="RR_hip_roll" type="revolute">
    <parent link="torso"/>
    <child link="RR_hip"/>
    <origin xyz="-0.475 -0.175 -0.09" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="250" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="RR_hip">
    <inertial>
      <origin xyz="0 -0.0425 0" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.0090125" ixy="0" ixz="0" iyy="0.0108" iyz="0" izz="0.0090125"/>
    </inertial>
    <visual name="RR_hip_visual">
      <origin xyz="0 -0.0425 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.085"/>
      </geometry>
    </visual>
    <collision name="RR_hip_collision">
      <origin xyz="0 -0.0425 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.085"/>
      </geometry>
    </collision>
  </link>

  <joint name="RR_hip_pitch" type="revolute">
    <parent link="RR_hip"/>
    <child link="RR_thigh"/>
    <origin xyz="0 -0.085 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="300" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="RR_thigh">
    <inertial>
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <mass value="4.5"/>
      <inertia ixx="0.0378375" ixy="0" ixz="0" iyy="0.0378375" iyz="0" izz="0.0036"/>
    </inertial>
    <visual name="RR_thigh_visual">
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.31"/>
      </geometry>
    </visual>
    <collision name="RR_thigh_collision">
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.31"/>
      </geometry>
    </collision>
  </link>

  <joint name="RR_knee" type="revolute">
    <parent link="RR_thigh"/>
    <child link="RR_shank"/>
    <origin xyz="0 0 -0.31" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0" effort="500" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="RR_shank">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="4.5"/>
      <inertia ixx="0.0347625" ixy="0" ixz="0" iyy="0.0347625" iyz="0" izz="0.002025"/>
    </inertial>
    <visual name="RR_shank_visual">
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.3"/>
      </geometry>
    </visual>
    <collision name="RR_shank_collision">
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.3"/>
      </geometry>
    </collision>
  </link>

  <joint name="RR_foot_fixed" type="fixed">
    <parent link="RR_shank"/>
    <child link="RR_foot"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
  </joint>

  <link name="RR_foot">
    <visual name="RR_foot_visual">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
    </visual>
    <collision name="RR_foot_collision">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
    </collision>
  </link>

</robot>
