<?xml version="1.0"?>
<!-- relact planar2: a 2-link arm moving in the world's x-z plane (both joints turn about y),
     for fast tests. Link lengths 0.5 m and 0.4 m; at q = 0 the arm points along +x. -->
<robot name="planar2">
  <link name="base">
    <inertial><mass value="2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
    <limit lower="-2.8" upper="2.8" effort="60" velocity="3.0"/>
  </joint>
  <link name="upper">
    <inertial><origin xyz="0.25 0 0"/><mass value="1.0"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0211" iyz="0" izz="0.0211"/></inertial>
    <collision><origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.5"/></geometry></collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.8" upper="2.8" effort="25" velocity="3.0"/>
  </joint>
  <link name="fore">
    <inertial><origin xyz="0.2 0 0"/><mass value="0.5"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0068" iyz="0" izz="0.0068"/></inertial>
    <collision><origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.025" length="0.4"/></geometry></collision>
    <collision><origin xyz="0.4 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="tool" type="fixed">
    <parent link="fore"/><child link="tip"/>
    <origin xyz="0.4 0 0"/>
  </joint>
  <link name="tip"/>
</robot>
