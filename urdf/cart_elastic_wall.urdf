<?xml version="1.0"?>
<!--
  CartWithElasticWall: a 1-dof cart on a rail inclined at theta = 30 deg above the horizontal.
  The rail frame is the world frame rotated about y by -theta, so its x axis points up the
  incline: (cos 30, 0, sin 30). The prismatic joint "slider" moves the cart along it; the
  state is [x; xdot] (x [m] along the rail), the input is the force u [N] along the rail.
  The elastic wall is not part of the URDF: the simulator realises it as a one-sided
  spring-damper acting on the contact frame "cart_bottom" (the cart's lower end), with the
  wall plane, stiffness and damping given in models/cart_elastic_wall.toml.
  Cart: a 0.1 x 0.1 x 0.05 m box of mass 1 kg (solid-box inertia m (a^2 + b^2) / 12).
-->
<robot name="cart_elastic_wall">
  <mujoco>
    <compiler boundmass="1e-9" boundinertia="1e-12" inertiafromgeom="false" fusestatic="false"/>
  </mujoco>
  <link name="world"/>
  <link name="rail">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1e-6"/>
      <inertia ixx="1e-9" ixy="0" ixz="0" iyy="1e-9" iyz="0" izz="1e-9"/>
    </inertial>
  </link>
  <joint name="rail_fixed" type="fixed">
    <parent link="world"/>
    <child link="rail"/>
    <!-- -30 deg about y: the rail's x axis is (cos 30, 0, sin 30) in the world. -->
    <origin xyz="0 0 0" rpy="0 -0.5235987755982988 0"/>
  </joint>
  <link name="cart">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0010416666666666667" ixy="0" ixz="0" iyy="0.0010416666666666667" iyz="0" izz="0.0016666666666666668"/>
    </inertial>
    <visual>
      <geometry><box size="0.1 0.1 0.05"/></geometry>
    </visual>
  </link>
  <joint name="slider" type="prismatic">
    <parent link="rail"/>
    <child link="cart"/>
    <origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="3.0" effort="3.0" velocity="100"/>
  </joint>
  <!-- Contact frame: the cart's lower end, 0.05 m down the rail from its centre. -->
  <link name="cart_bottom">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1e-6"/>
      <inertia ixx="1e-9" ixy="0" ixz="0" iyy="1e-9" iyz="0" izz="1e-9"/>
    </inertial>
  </link>
  <joint name="cart_bottom_fixed" type="fixed">
    <parent link="cart"/>
    <child link="cart_bottom"/>
    <origin xyz="-0.05 0 0"/>
  </joint>
</robot>
