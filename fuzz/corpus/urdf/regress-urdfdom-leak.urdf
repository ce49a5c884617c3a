<?xml version="1.0"?>
<!-- relact arm7: a 7-DOF arm with the kinematics, joint limits, torque limits and link masses
     of the KUKA LBR iiwa 14 R820 (published data sheet: d1 = 0.36, d3 = 0.42, d5 = 0.4,
     flange 0.126 m). All joint frames are parallel to the base frame at q = 0 (the arm points
     straight up). Centres of mass and inertias are those of solid cylinders of the link
     envelopes (an approximation; KUKA does not publish them). Collision geometry: cylinders.
     Written for relact. -->
<robot name="arm7">
  <link name="link0">
    <inertial><origin xyz="-0.1 0 0.07"/><mass value="5.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03"/></inertial>
    <collision><origin xyz="0 0 0.0788"/><geometry><cylinder radius="0.1" length="0.1575"/></geometry></collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="link0"/><child link="link1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="320" velocity="1.48353"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link1">
    <inertial><origin xyz="0 0 0.10125"/><mass value="4.0"/>
      <inertia ixx="0.018569" ixy="0" ixz="0" iyy="0.018569" iyz="0" izz="0.009800"/></inertial>
    <collision><origin xyz="0 0 0.10125"/><geometry><cylinder radius="0.07" length="0.2025"/></geometry></collision>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0.2025" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="320" velocity="1.48353"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link2">
    <inertial><origin xyz="0 0 0.10225"/><mass value="4.0"/>
      <inertia ixx="0.018840" ixy="0" ixz="0" iyy="0.018840" iyz="0" izz="0.009800"/></inertial>
    <collision><origin xyz="0 0 0.10225"/><geometry><cylinder radius="0.07" length="0.2045"/></geometry></collision>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0 0 0.2045" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="176" velocity="1.74533"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link3">
    <inertial><origin xyz="0 0 0.10775"/><mass value="3.0"/>
      <inertia ixx="0.015285" ixy="0" ixz="0" iyy="0.015285" iyz="0" izz="0.007350"/></inertial>
    <collision><origin xyz="0 0 0.10775"/><geometry><cylinder radius="0.07" length="0.2155"/></geometry></collision>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0 0 0.2155" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="176" velocity="1.309"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link4">
    <inertial><origin xyz="0 0 0.09225"/><mass value="2.7"/>
      <inertia ixx="0.010511" ixy="0" ixz="0" iyy="0.010511" iyz="0" izz="0.005704"/></inertial>
    <collision><origin xyz="0 0 0.09225"/><geometry><cylinder radius="0.065" length="0.1845"/></geometry></collision>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/><child link="link0"/>
    <origin xyz="0 0 0.1845" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="110" velocity="2.26893"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link5">
    <inertial><origin xyz="0 0 0.10775"/><mass value="1.7"/>
      <inertia ixx="0.008109" ixy="0" ixz="0" iyy="0.008109" iyz="0" izz="0.003060"/></inertial>
    <collision><origin xyz="0 0 0.10775"/><geometry><cylinder radius="0.06" length="0.2155"/></geometry></collision>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/><child link="link6"/>
    <origin xyz="0 0 0.2155" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="40" velocity="2.35619"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link6">
    <inertial><origin xyz="0 0 0.04050"/><mass value="1.8"/>
      <inertia ixx="0.002604" ixy="0" ixz="0" iyy="0.002604" iyz="0" izz="0.003240"/></inertial>
    <collision><origin xyz="0 0 0.04050"/><geometry><cylinder radius="0.06" length="0.081"/></geometry></collision>
  </link>
  <joint name="joint7" type="revolute">
    <parent link="link6"/><child link="link7"/>
    <origin xyz="0 0 0.081" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.05433" upper="3.05433" effort="40" velocity="2.35619"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link7">
    <inertial><origin xyz="0 0 0.02250"/><mass value="0.3"/>
      <inertia ixx="0.000238" ixy="0" ixz="0" iyy="0.000238" iyz="0" izz="0.000375"/></inertial>
    <collision><origin xyz="0 0 0.02250"/><geometry><cylinder radius="0.05" length="0.045"/></geometry></collision>
  </link>
</robot>
