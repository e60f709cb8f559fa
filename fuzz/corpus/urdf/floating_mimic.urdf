<?xml version="1.0"?>
<robot name="tiny">
 <link name="base"><inertial><origin xyz="0 0 0.1" rpy="0.1 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  <collision><origin xyz="0 0 0"/><geometry><box size="0.2 0.1 0.05"/></geometry></collision></link>
 <link name="a"><inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  <visual><geometry><cylinder radius="0.02" length="0.2"/></geometry></visual></link>
 <link name="b"><inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  <collision><geometry><sphere radius="0.03"/></geometry></collision></link>
 <link name="c"/>
 <joint name="float" type="floating"><parent link="base"/><child link="a"/><origin xyz="0 0 0.2"/></joint>
 <joint name="wheel" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 -1 0"/><dynamics damping="0.1" friction="0.2"/></joint>
 <joint name="tip" type="fixed"><parent link="b"/><child link="c"/><origin xyz="0 0 0.1" rpy="0 1.57 0"/></joint>
 <joint name="slider" type="prismatic"><parent link="base"/><child link="x"/><axis xyz="1 1 0"/><limit lower="-1" upper="1" effort="5" velocity="1"/><mimic joint="wheel" multiplier="2"/></joint>
 <link name="x"><inertial><mass value="0.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
</robot>
