<?xml version="1.0"?>
<!-- A test robot for the floating-base path: a body with one actuated leg and a foot sphere. -->
<robot name="floating_leg">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/>
    </inertial>
  </link>
  <joint name="hip" type="revolute">
    <parent link="body"/>
    <child link="leg"/>
    <origin xyz="0 0 -0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="20"/>
  </joint>
  <link name="leg">
    <inertial>
      <origin xyz="0 0 -0.1"/>
      <mass value="0.3"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0002"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.2"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="foot_fixed" type="fixed">
    <parent link="leg"/>
    <child link="foot"/>
    <origin xyz="0 0 -0.2"/>
  </joint>
  <link name="foot"/>
</robot>
