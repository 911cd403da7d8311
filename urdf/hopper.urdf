<?xml version="1.0"?>
<!--
  Hopper: planar one-legged robot. Joints rootx, rootz (prismatic), rooty, thigh_joint,
  leg_joint, foot_joint (revolute about +y): nq = 6, state [q; qdot] in R^12, tau in R^3.
  q[1] (rootz) is the torso centre height [m]; at q = 0 the torso frame is the world frame.

  Geometry and masses follow gym/Gymnasium `hopper.xml` (torso centre at 1.25 m there):
    torso capsule r 0.05, half-length 0.20 (vertical, centred on the torso frame)
    thigh capsule r 0.05, half-length 0.225, hip (thigh_joint) 0.20 below the torso centre
    leg   capsule r 0.04, half-length 0.25,  knee (leg_joint) 0.45 below the hip
    foot  capsule r 0.06, half-length 0.195, horizontal, ankle (foot_joint) 0.50 below the
          knee; the foot capsule runs from x = -0.13 to x = +0.26 in the foot frame.
  Masses are MuJoCo's inertiafromgeom values at density 1000 kg/m^3,
    m = 1000 (pi r^2 2h + 4/3 pi r^3):
    torso 3.665191429, thigh 4.057890511, leg 2.781356696, foot 5.31557477 kg (15.82 total);
  inertias are MuJoCo's body_inertia of hopper.xml, about each capsule's centre.
  Joint axes are +y (gym uses -y); the ranges are gym's, negated accordingly:
    gym thigh/leg [-2.61799, 0] about -y  ==  [0, 2.61799] about +y here.
  Contact frames "heel" and "toe" sit at the bottom of the foot capsule's two end caps,
  each with a 5 mm sphere, the only collision geometry, so MuJoCo's contacts are point
  contacts at those frames.
-->
<robot name="hopper">
  <mujoco>
    <compiler boundmass="1e-9" boundinertia="1e-12" inertiafromgeom="false" fusestatic="false"/>
  </mujoco>
  <link name="world"/>
  <!-- planar root: dummy links between the three root joints (tiny inertia) -->
  <link name="x_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1e-6"/>
      <inertia ixx="1e-9" ixy="0" ixz="0" iyy="1e-9" iyz="0" izz="1e-9"/>
    </inertial>
  </link>
  <joint name="rootx" type="prismatic">
    <parent link="world"/>
    <child link="x_link"/>
    <origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1000" upper="1000" effort="0" velocity="1000"/>
  </joint>
  <link name="z_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1e-6"/>
      <inertia ixx="1e-9" ixy="0" ixz="0" iyy="1e-9" iyz="0" izz="1e-9"/>
    </inertial>
  </link>
  <joint name="rootz" type="prismatic">
    <parent link="x_link"/>
    <child link="z_link"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-100" upper="100" effort="0" velocity="1000"/>
  </joint>
  <joint name="rooty" type="revolute">
    <parent link="z_link"/>
    <child link="torso"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-100" upper="100" effort="0" velocity="1000"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="3.665191429"/>
      <inertia ixx="0.06924593807" ixy="0" ixz="0" iyy="0.06924593807" iyz="0" izz="0.004450589593"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.4"/></geometry>
    </visual>
  </link>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 -0.225"/>
      <mass value="4.057890511"/>
      <inertia ixx="0.09329875683" ixy="0" ixz="0" iyy="0.09329875683" iyz="0" izz="0.004941463445"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.45"/></geometry>
    </visual>
  </link>
  <joint name="thigh_joint" type="revolute">
    <parent link="torso"/>
    <child link="thigh"/>
    <origin xyz="0 0 -0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.61799" effort="200" velocity="1000"/>
  </joint>
  <link name="leg">
    <inertial>
      <origin xyz="0 0 -0.25"/>
      <mass value="2.781356696"/>
      <inertia ixx="0.07230254017" ixy="0" ixz="0" iyy="0.07230254017" iyz="0" izz="0.002182192145"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.5"/></geometry>
    </visual>
  </link>
  <joint name="leg_joint" type="revolute">
    <parent link="thigh"/>
    <child link="leg"/>
    <origin xyz="0 0 -0.45"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.61799" effort="200" velocity="1000"/>
  </joint>
  <link name="foot">
    <inertial>
      <origin xyz="0.065 0 0"/>
      <mass value="5.31557477"/>
      <inertia ixx="0.009242314259" ixy="0" ixz="0" iyy="0.1035230806" iyz="0" izz="0.1035230806"/>
    </inertial>
    <visual>
      <origin xyz="0.065 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.39"/></geometry>
    </visual>
  </link>
  <joint name="foot_joint" type="revolute">
    <parent link="leg"/>
    <child link="foot"/>
    <origin xyz="0 0 -0.5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.785398" upper="0.785398" effort="200" velocity="1000"/>
  </joint>
  <!-- contact frame: bottom of the foot's rear end cap -->
  <link name="heel">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1e-6"/>
      <inertia ixx="1e-9" ixy="0" ixz="0" iyy="1e-9" iyz="0" izz="1e-9"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
  </link>
  <joint name="heel_fixed" type="fixed">
    <parent link="foot"/>
    <child link="heel"/>
    <origin xyz="-0.13 0 -0.06"/>
  </joint>
  <!-- contact frame: bottom of the foot's front end cap -->
  <link name="toe">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1e-6"/>
      <inertia ixx="1e-9" ixy="0" ixz="0" iyy="1e-9" iyz="0" izz="1e-9"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
  </link>
  <joint name="toe_fixed" type="fixed">
    <parent link="foot"/>
    <child link="toe"/>
    <origin xyz="0.26 0 -0.06"/>
  </joint>
</robot>
