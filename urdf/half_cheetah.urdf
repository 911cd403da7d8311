<?xml version="1.0"?>
<!--
  HalfCheetah: planar 9-dof robot. Joints rootx, rootz (prismatic), rooty, bthigh, bshin,
  bfoot, fthigh, fshin, ffoot (revolute about +y, as in gym): state in R^18, tau in R^6.
  q[1] (rootz) is the torso frame height [m]; at q = 0 the torso frame is the world frame.

  Geometry follows gym/Gymnasium `half_cheetah.xml` (all capsules r 0.046; link frames at
  the joints, as there). gym computes masses from the geoms at density 1000 kg/m^3
  (21.1837 kg in total) and then rescales them with settotalmass="14"; the masses here are
  those rescaled values (factor 14 / 21.18371738 = 0.6608872):
    link    density-1000 mass   gym mass (used)
    torso   9.457333238         6.250209205   (torso capsule + head capsule)
    bthigh  2.335526999         1.543514644
    bshin   2.4020031           1.587447699
    bfoot   1.657470774         1.09539749
    fthigh  2.175984358         1.438075314
    fshin   1.817013415         1.20083682
    ffoot   1.338385491         0.8845188285
  Inertias (about each body's COM, in the link frame) are MuJoCo's compiled values.
  Contact frames "bfoot_tip" and "ffoot_tip" sit at the lower tips of the foot capsules
  (capsule end + radius along its axis), each with a 5 mm sphere, the only collision
  geometry, so MuJoCo's contacts are point contacts at those frames.
-->
<robot name="half_cheetah">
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
      <origin xyz="0.1523898782 0 0.025398313"/>
      <mass value="6.250209205"/>
      <inertia ixx="0.02526229261" ixy="0" ixz="-0.07925937241" iyy="0.8971176881" iyz="0" izz="0.878354083"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.046" length="1.0"/></geometry>
    </visual>
    <visual>
      <origin xyz="0.6 0 0.1" rpy="0 0.87 0"/>
      <geometry><cylinder radius="0.046" length="0.3"/></geometry>
    </visual>
  </link>
  <link name="bthigh">
    <inertial>
      <origin xyz="0.1 0 -0.13"/>
      <mass value="1.543514644"/>
      <inertia ixx="0.01112833817" ixy="0" ixz="0.007389252671" iyy="0.01684433958" iyz="0" izz="0.007292022998"/>
    </inertial>
    <visual>
      <origin xyz="0.1 0 -0.13" rpy="0 -3.8 0"/>
      <geometry><cylinder radius="0.046" length="0.29"/></geometry>
    </visual>
  </link>
  <joint name="bthigh" type="revolute">
    <parent link="torso"/>
    <child link="bthigh"/>
    <origin xyz="-0.5 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.52" upper="1.05" effort="120" velocity="1000"/>
  </joint>
  <link name="bshin">
    <inertial>
      <origin xyz="-0.14 0 -0.07"/>
      <mass value="1.587447699"/>
      <inertia ixx="0.004892508879" ixy="0" ixz="-0.006613322779" iyy="0.01826741908" iyz="0" izz="0.01499741296"/>
    </inertial>
    <visual>
      <origin xyz="-0.14 0 -0.07" rpy="0 -2.03 0"/>
      <geometry><cylinder radius="0.046" length="0.3"/></geometry>
    </visual>
  </link>
  <joint name="bshin" type="revolute">
    <parent link="bthigh"/>
    <child link="bshin"/>
    <origin xyz="0.16 0 -0.25"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.785" upper="0.785" effort="90" velocity="1000"/>
  </joint>
  <link name="bfoot">
    <inertial>
      <origin xyz="0.03 0 -0.097"/>
      <mass value="1.09539749"/>
      <inertia ixx="0.005978872295" ixy="0" ixz="0.001349737986" iyy="0.006352423264" iyz="0" izz="0.001475464609"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0 -0.097" rpy="0 -0.27 0"/>
      <geometry><cylinder radius="0.046" length="0.188"/></geometry>
    </visual>
  </link>
  <joint name="bfoot" type="revolute">
    <parent link="bshin"/>
    <child link="bfoot"/>
    <origin xyz="-0.28 0 -0.14"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.4" upper="0.785" effort="60" velocity="1000"/>
  </joint>
  <link name="fthigh">
    <inertial>
      <origin xyz="-0.07 0 -0.12"/>
      <mass value="1.438075314"/>
      <inertia ixx="0.01070902658" ixy="0" ixz="-0.005293082082" iyy="0.01373964335" iyz="0" izz="0.004495083543"/>
    </inertial>
    <visual>
      <origin xyz="-0.07 0 -0.12" rpy="0 0.52 0"/>
      <geometry><cylinder radius="0.046" length="0.266"/></geometry>
    </visual>
  </link>
  <joint name="fthigh" type="revolute">
    <parent link="torso"/>
    <child link="fthigh"/>
    <origin xyz="0.5 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="0.7" effort="120" velocity="1000"/>
  </joint>
  <link name="fshin">
    <inertial>
      <origin xyz="0.065 0 -0.09"/>
      <mass value="1.20083682"/>
      <inertia ixx="0.005987606092" ixy="0" ixz="0.003266163288" iyy="0.008222108619" iyz="0" izz="0.003447970979"/>
    </inertial>
    <visual>
      <origin xyz="0.065 0 -0.09" rpy="0 -0.6 0"/>
      <geometry><cylinder radius="0.046" length="0.212"/></geometry>
    </visual>
  </link>
  <joint name="fshin" type="revolute">
    <parent link="fthigh"/>
    <child link="fshin"/>
    <origin xyz="-0.14 0 -0.24"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="0.87" effort="60" velocity="1000"/>
  </joint>
  <link name="ffoot">
    <inertial>
      <origin xyz="0.045 0 -0.07"/>
      <mass value="0.8845188285"/>
      <inertia ixx="0.0026841361" ixy="0" ixz="0.00123509413" iyy="0.003529109456" iyz="0" izz="0.001723777373"/>
    </inertial>
    <visual>
      <origin xyz="0.045 0 -0.07" rpy="0 -0.6 0"/>
      <geometry><cylinder radius="0.046" length="0.14"/></geometry>
    </visual>
  </link>
  <joint name="ffoot" type="revolute">
    <parent link="fshin"/>
    <child link="ffoot"/>
    <origin xyz="0.13 0 -0.18"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="30" velocity="1000"/>
  </joint>
  <!-- contact frame: lower tip of the rear foot capsule -->
  <link name="bfoot_tip">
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
  <joint name="bfoot_tip_fixed" type="fixed">
    <parent link="bfoot"/>
    <child link="bfoot_tip"/>
    <origin xyz="0.06734240113643636 0 -0.23192792549122468"/>
  </joint>
  <!-- contact frame: lower tip of the front foot capsule -->
  <link name="ffoot_tip">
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
  <joint name="ffoot_tip_fixed" type="fixed">
    <parent link="ffoot"/>
    <child link="ffoot_tip"/>
    <origin xyz="0.1104985269138241 0 -0.1657389313295227"/>
  </joint>
</robot>
