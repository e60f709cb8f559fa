<mujoco model="quadruped_walking_vehicle">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0005" integrator="Euler" gravity="0 0 -9.81"/>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 1" pos="0 0 0" contype="0" conaffinity="1" friction="0.8 0.005 0.0001"/>
    <body name="torso" pos="0 0 0" quat="1 0 0 0">
      <freejoint name="root_joint"/>
      <inertial pos="0 0 0" mass="150" fullinertia="2.3125 15.90625 16.65625 0 0 0"/>
      <geom name="torso_1" type="box" size="0.55 0.175 0.125" pos="0 0 0" quat="1 0 0 0" contype="1" conaffinity="0" friction="0.5 0.005 0.0001"/>
      <body name="FL_hip" pos="0.475 0.175 -0.09" quat="1 0 0 0">
        <joint name="FL_hip_roll" type="hinge" axis="1 0 0"/>
        <inertial pos="0 0.0425 0" mass="6" fullinertia="0.009012499999999998 0.0108 0.009012499999999998 0 0 0"/>
        <geom name="FL_hip_3" type="cylinder" size="0.06 0.0425" pos="0 0.0425 0" quat="0.7071067811865476 0.7071067811865475 0 0" contype="0" conaffinity="0" group="1" friction="0.8 0.005 0.0001"/>
        <body name="FL_thigh" pos="0 0.085 0" quat="1 0 0 0">
          <joint name="FL_hip_pitch" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 -0.155" mass="4.5" fullinertia="0.037837499999999996 0.037837499999999996 0.0036 0 0 0"/>
          <geom name="FL_thigh_5" type="cylinder" size="0.04 0.155" pos="0 0 -0.155" quat="1 0 0 0" contype="0" conaffinity="0" group="1" friction="0.8 0.005 0.0001"/>
          <body name="FL_shank" pos="0 0 -0.31" quat="1 0 0 0">
            <joint name="FL_knee" type="hinge" axis="0 1 0"/>
            <inertial pos="0 0 -0.15" mass="4.5" fullinertia="0.03476249999999999 0.03476249999999999 0.002025 0 0 0"/>
            <geom name="FL_shank_7" type="cylinder" size="0.03 0.15" pos="0 0 -0.15" quat="1 0 0 0" contype="0" conaffinity="0" group="1" friction="0.8 0.005 0.0001"/>
            <geom name="FL_foot_9" type="sphere" size="0.03" pos="0 0 -0.3" quat="1 0 0 0" contype="1" conaffinity="0" friction="0.8 0.005 0.0001"/>
            <geom name="FL_shank_sphere0" type="sphere" size="0.04" pos="0 0 0" quat="1 0 0 0" contype="1" conaffinity="0" friction="0.8 0.005 0.0001"/>
          </body>
        </body>
      </body>
      <body name="FR_hip" pos="0.475 -0.175 -0.09" quat="1 0 0 0">
        <joint name="FR_hip_roll" type="hinge" axis="1 0 0"/>
        <inertial pos="0 -0.0425 0" mass="6" fullinertia="0.009012499999999998 0.0108 0.009012499999999998 0 0 0"/>
        <geom name="FR_hip_11" type="cylinder" size="0.06 0.0425" pos="0 -0.0425 0" quat="0.7071067811865476 0.7071067811865475 0 0" contype="0" conaffinity="0" group="1" friction="0.8 0.005 0.0001"/>
        <body name="FR_thigh" pos="0 -0.085 0" quat="1 0 0 0">
          <joint name="FR_hip_pitch" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 -0.155" mass="4.5" fullinertia="0.037837499999999996 0.037837499999999996 0.0036 0 0 0"/>
          <geom name="FR_thigh_13" type="cylinder" size="0.04 0.155" pos="0 0 -0.155" quat="1 0 0 0" contype="0" conaffinity="0" group="1" friction="0.8 0.005 0.0001"/>
          <body name="FR_shank" pos="0 0 -0.31" quat="1 0 0 0">
            <joint name="FR_knee" type="hinge" axis="0 1 0"/>
            <inertial pos="0 0 -0.15" mass="4.5" fullinertia="0.03476249999999999 0.03476249999999999 0.002025 0 0 0"/>
            <geom name="FR_shank_15" type="cylinder" size="0.03 0.15" pos="0 0 -0.15" quat="1 0 0 0" contype="0" conaffinity="0" group="1" friction="0.8 0.005 0.0001"/>
            <geom name="FR_foot_17" type="sphere" size="0.03" pos="0 0 -0.3" quat="1 0 0 0" contype="1" conaffinity="0" friction="0.8 0.005 0.0001"/>
            <geom name="FR_shank_sphere1" type="sphere" size="0.04" pos="0 0 0" quat="1 0 0 0" contype="1" conaffinity="0" friction="0.8 0.005 0.0001"/>
          </body>
        </body>
      </body>
      <body name="RL_hip" pos="-0.475 0.175 -0.09" quat="1 0 0 0">
        <joint name="RL_hip_roll" type="hinge" axis="1 0 0"/>
        <inertial pos="0 0.0425 0" mass="6" fullinertia="0.009012499999999998 0.0108 0.009012499999999998 0 0 0"/>
        <geom name="RL_hip_19" type="cylinder" size="0.06 0.0425" pos="0 0.0425 0" quat="0.7071067811865476 0.7071067811865475 0 0" contype="0" conaffinity="0" group="1" friction="0.8 0.005 0.0001"/>
        <body name="RL_thigh" pos="0 0.085 0" quat="1 0 0 0">
          <joint name="RL_hip_pitch" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 -0.155" mass="4.5" fullinertia="0.037837499999999996 0.037837499999999996 0.0036 0 0 0"/>
          <geom name="RL_thigh_21" type="cylinder" size="0.04 0.155" pos="0 0 -0.155" quat="1 0 0 0" contype="0" conaffinity="0" group="1" friction="0.8 0.005 0.0001"/>
          <body name="RL_shank" pos="0 0 -0.31" quat="1 0 0 0">
            <joint name="RL_knee" type="hinge" axis="0 1 0"/>
            <inertial pos="0 0 -0.15" mass="4.5" fullinertia="0.03476249999999999 0.03476249999999999 0.002025 0 0 0"/>
            <geom name="RL_shank_23" type="cylinder" size="0.03 0.15" pos="0 0 -0.15" quat="1 0 0 0" contype="0" conaffinity="0" group="1" friction="0.8 0.005 0.0001"/>
            <geom name="RL_foot_25" type="sphere" size="0.03" pos="0 0 -0.3" quat="1 0 0 0" contype="1" conaffinity="0" friction="0.8 0.005 0.0001"/>
            <geom name="RL_shank_sphere2" type="sphere" size="0.04" pos="0 0 0" quat="1 0 0 0" contype="1" conaffinity="0" friction="0.8 0.005 0.0001"/>
          </body>
        </body>
      </body>
      <body name="RR_hip" pos="-0.475 -0.175 -0.09" quat="1 0 0 0">
        <joint name="RR_hip_roll" type="hinge" axis="1 0 0"/>
        <inertial pos="0 -0.0425 0" mass="6" fullinertia="0.009012499999999998 0.0108 0.009012499999999998 0 0 0"/>
        <geom name="RR_hip_27" type="cylinder" size="0.06 0.0425" pos="0 -0.0425 0" quat="0.7071067811865476 0.7071067811865475 0 0" contype="0" conaffinity="0" group="1" friction="0.8 0.005 0.0001"/>
        <body name="RR_thigh" pos="0 -0.085 0" quat="1 0 0 0">
          <joint name="RR_hip_pitch" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 -0.155" mass="4.5" fullinertia="0.037837499999999996 0.037837499999999996 0.0036 0 0 0"/>
          <geom name="RR_thigh_29" type="cylinder" size="0.04 0.155" pos="0 0 -0.155" quat="1 0 0 0" contype="0" conaffinity="0" group="1" friction="0.8 0.005 0.0001"/>
          <body name="RR_shank" pos="0 0 -0.31" quat="1 0 0 0">
            <joint name="RR_knee" type="hinge" axis="0 1 0"/>
            <inertial pos="0 0 -0.15" mass="4.5" fullinertia="0.03476249999999999 0.03476249999999999 0.002025 0 0 0"/>
            <geom name="RR_shank_31" type="cylinder" size="0.03 0.15" pos="0 0 -0.15" quat="1 0 0 0" contype="0" conaffinity="0" group="1" friction="0.8 0.005 0.0001"/>
            <geom name="RR_foot_33" type="sphere" size="0.03" pos="0 0 -0.3" quat="1 0 0 0" contype="1" conaffinity="0" friction="0.8 0.005 0.0001"/>
            <geom name="RR_shank_sphere3" type="sphere" size="0.04" pos="0 0 0" quat="1 0 0 0" contype="1" conaffinity="0" friction="0.8 0.005 0.0001"/>
          </body>
        </body>
      </body>
    </body>
    <body name="load" pos="0 0 0.912">
      <freejoint name="load_joint"/>
      <inertial pos="0 0 0" mass="60" diaginertia="0.65 2 2.25"/>
      <geom name="load" type="box" size="0.3 0.15 0.1" contype="1" conaffinity="1" friction="0.5 0.005 0.0001"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="FL_hip_roll" joint="FL_hip_roll" gear="1" forcerange="-250 250"/>
    <motor name="FL_hip_pitch" joint="FL_hip_pitch" gear="1" forcerange="-300 300"/>
    <motor name="FL_knee" joint="FL_knee" gear="1" forcerange="-500 500"/>
    <motor name="FR_hip_roll" joint="FR_hip_roll" gear="1" forcerange="-250 250"/>
    <motor name="FR_hip_pitch" joint="FR_hip_pitch" gear="1" forcerange="-300 300"/>
    <motor name="FR_knee" joint="FR_knee" gear="1" forcerange="-500 500"/>
    <motor name="RL_hip_roll" joint="RL_hip_roll" gear="1" forcerange="-250 250"/>
    <motor name="RL_hip_pitch" joint="RL_hip_pitch" gear="1" forcerange="-300 300"/>
    <motor name="RL_knee" joint="RL_knee" gear="1" forcerange="-500 500"/>
    <motor name="RR_hip_roll" joint="RR_hip_roll" gear="1" forcerange="-250 250"/>
    <motor name="RR_hip_pitch" joint="RR_hip_pitch" gear="1" forcerange="-300 300"/>
    <motor name="RR_knee" joint="RR_knee" gear="1" forcerange="-500 500"/>
  </actuator>
  <keyframe>
    <key name="initial" qpos="0 0 0.687 1 0 0 0 0 0.3712672204085335 -0.7555451505893918 0 0.3712672204085335 -0.7555451505893918 0 0.3712672204085335 -0.7555451505893918 0 0.3712672204085335 -0.7555451505893918 0 0 0.912 1 0 0 0"/>
  </keyframe>
</mujoco>
