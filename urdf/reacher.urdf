<?xml version="1.0"?>
<!--
  Reacher: a 2-link planar arm on a fixed base, moving in the horizontal x-y plane
  (joint axes along world z, so gravity does no work). State [q; qdot] in R^4, tau in R^2.

  Dimensions follow the gym/Gymnasium benchmark body `reacher.xml`: two capsules of
  radius 0.01 m from (0,0,0) to (0.1,0,0), a fingertip sphere of radius 0.01 m at 0.11 m.
  Masses and inertias are those MuJoCo derives from the geoms at density 1000 kg/m^3:
    capsule: m = 1000 * (pi r^2 L + 4/3 pi r^3) = 1000 * (pi 1e-4 0.1 + 4.18879e-6)
             = 0.03560471674 kg, COM at the segment midpoint (0.05, 0, 0);
    sphere:  m = 1000 * 4/3 pi 0.01^3 = 0.004188790205 kg.
  Inertias about the COM are MuJoCo's (body_inertia of reacher.xml, inertiafromgeom=true).
  joint0 is unlimited in gym; it is a limited revolute joint here (+-2 pi) because Pinocchio
  maps a continuous joint to nq = 2.
-->
<robot name="reacher">
  <mujoco>
    <compiler boundmass="1e-9" boundinertia="1e-12" inertiafromgeom="false" fusestatic="false"/>
  </mujoco>
  <link name="world"/>
  <link name="base">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1e-6"/>
      <inertia ixx="1e-9" ixy="0" ixz="0" iyy="1e-9" iyz="0" izz="1e-9"/>
    </inertial>
  </link>
  <joint name="base_fixed" type="fixed">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0 0 0.01"/>
  </joint>
  <link name="link0">
    <inertial>
      <origin xyz="0.05 0 0"/>
      <mass value="0.03560471674"/>
      <inertia ixx="1.738347935e-06" ixy="0" ixz="0" iyy="3.917566039e-05" iyz="0" izz="3.917566039e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.1"/></geometry>
    </visual>
  </link>
  <joint name="joint0" type="revolute">
    <parent link="base"/>
    <child link="link0"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="0.05" velocity="100"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.05 0 0"/>
      <mass value="0.03560471674"/>
      <inertia ixx="1.738347935e-06" ixy="0" ixz="0" iyy="3.917566039e-05" iyz="0" izz="3.917566039e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.1"/></geometry>
    </visual>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="link0"/>
    <child link="link1"/>
    <origin xyz="0.1 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="0.05" velocity="100"/>
  </joint>
  <!-- Contact-free end effector frame; the gym fingertip sphere's mass is kept. -->
  <link name="fingertip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.004188790205"/>
      <inertia ixx="1.675516082e-07" ixy="0" ixz="0" iyy="1.675516082e-07" iyz="0" izz="1.675516082e-07"/>
    </inertial>
  </link>
  <joint name="fingertip_fixed" type="fixed">
    <parent link="link1"/>
    <child link="fingertip"/>
    <origin xyz="0.11 0 0"/>
  </joint>
</robot>
