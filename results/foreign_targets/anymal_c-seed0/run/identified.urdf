<?xml version='1.0' encoding='UTF-8'?>
<robot name="anymal">
  <link name="base">
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/base.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.58 0.14 0.18"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
    <collision>
      <geometry>
        <cylinder radius="0.09" length="0.145"/>
      </geometry>
      <origin xyz="0.2175 0.07 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
    <collision>
      <geometry>
        <cylinder radius="0.09" length="0.145"/>
      </geometry>
      <origin xyz="-0.2175 0.07 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
    <collision>
      <geometry>
        <cylinder radius="0.09" length="0.145"/>
      </geometry>
      <origin xyz="0.2175 -0.07 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
    <collision>
      <geometry>
        <cylinder radius="0.09" length="0.145"/>
      </geometry>
      <origin xyz="-0.2175 -0.07 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
  </link>
  <link name="base_inertia">
    <inertial>
      <origin xyz="-0.018 -0.002 0.024" rpy="0.0 -0.0 0.0"/>
      <mass value="6.146684690885889"/>
      <inertia ixx="0.017721662522174855" ixy="0.0038326683264708486" ixz="0.001482605637561909" iyy="0.36639826811775783" iyz="6.812822506228922e-05" izz="0.367988688699136"/>
    </inertial>
  </link>
  <link name="top_shell">
    <inertial>
      <origin xyz="-0.00777 -0.00013 0.06523" rpy="0.0 -0.0 0.0"/>
      <mass value="0.5275361017250185"/>
      <inertia ixx="0.006567424230565893" ixy="1.2328172933951126e-05" ixz="0.0005333656423808167" iyy="0.02556072857924788" iyz="3.7158694626001576e-07" izz="0.03114146168323358"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/top_shell.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="bottom_shell">
    <inertial>
      <origin xyz="-0.00333 1e-05 -0.07705" rpy="0.0 -0.0 0.0"/>
      <mass value="1.1360796198197962"/>
      <inertia ixx="0.009161283589605653" ixy="5.346706817374868e-06" ixz="8.930396873842618e-05" iyy="0.06060133442078391" iyz="2.2763083999902386e-07" izz="0.06770571670591488"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/bottom_shell.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="remote">
    <inertial>
      <origin xyz="-0.171 0.002 0.096" rpy="0.0 -0.0 0.0"/>
      <mass value="0.32225145390018917"/>
      <inertia ixx="0.0005220888469218129" ixy="4.491960027235316e-05" ixz="1.0899152714422493e-05" iyy="0.001150932625979788" iyz="7.310425379709994e-07" izz="0.0012252470515458265"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/remote.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="handle">
    <inertial>
      <origin xyz="0.37801 0.0 0.1372" rpy="0.0 -0.0 0.0"/>
      <mass value="0.3101991309768835"/>
      <inertia ixx="0.0015072704200558575" ixy="0.0" ixz="6.19607945696501e-05" iyy="0.0007071749870015678" iyz="9.878953215824316e-10" izz="0.001150679724777463"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/handle.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="face_front">
    <inertial>
      <origin xyz="0.042 -0.001 0.004" rpy="0.0 -0.0 0.0"/>
      <mass value="0.7211635847551751"/>
      <inertia ixx="0.005175199298490263" ixy="1.7395848717745038e-05" ixz="7.129344167263934e-05" iyy="0.0026111041486838816" iyz="1.931137774629337e-05" izz="0.004273573911655661"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/face.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.11 0.14 0.18"/>
      </geometry>
      <origin xyz="0.055 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
    <collision>
      <geometry>
        <cylinder radius="0.09" length="0.11"/>
      </geometry>
      <origin xyz="0.055 0.07 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
    <collision>
      <geometry>
        <cylinder radius="0.09" length="0.11"/>
      </geometry>
      <origin xyz="0.055 -0.07 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
  </link>
  <link name="depth_camera_front_camera">
    <inertial>
      <origin xyz="-0.021 -0.002 0.025" rpy="0.0 -0.0 0.0"/>
      <mass value="0.1584880464414695"/>
      <inertia ixx="0.0006293397025094096" ixy="0.00047870344808387727" ixz="0.0004190760622638049" iyy="0.000918151887669355" iyz="5.075806162290533e-06" izz="0.00047870344808387727"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/depth_camera.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="depth_camera_front_camera_parent">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="depth_camera_front_depth_optical_frame">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="depth_camera_front_color_frame">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="depth_camera_front_color_optical_frame">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="wide_angle_camera_front_camera">
    <inertial>
      <origin xyz="-0.053 -0.001 0.025" rpy="0.0 -0.0 0.0"/>
      <mass value="0.2835259572941578"/>
      <inertia ixx="0.0005524626764791863" ixy="1.6670733551703533e-05" ixz="0.00041863150936909273" iyy="0.0009350468734590578" iyz="1.30738066858219e-07" izz="0.00048708376409686106"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/wide_angle_camera.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="wide_angle_camera_front_camera_parent">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="face_rear">
    <inertial>
      <origin xyz="0.042 -0.001 0.004" rpy="0.0 -0.0 0.0"/>
      <mass value="0.7211635847551751"/>
      <inertia ixx="0.005175199298490263" ixy="1.7395848717745038e-05" ixz="7.129344167263934e-05" iyy="0.0026111041486838816" iyz="1.931137774629337e-05" izz="0.004273573911655661"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/face.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.11 0.14 0.18"/>
      </geometry>
      <origin xyz="0.055 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
    <collision>
      <geometry>
        <cylinder radius="0.09" length="0.11"/>
      </geometry>
      <origin xyz="0.055 0.07 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
    <collision>
      <geometry>
        <cylinder radius="0.09" length="0.11"/>
      </geometry>
      <origin xyz="0.055 -0.07 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
  </link>
  <link name="depth_camera_rear_camera">
    <inertial>
      <origin xyz="-0.021 -0.002 0.025" rpy="0.0 -0.0 0.0"/>
      <mass value="0.1584880464414695"/>
      <inertia ixx="0.0006293397025094096" ixy="0.00047870344808387727" ixz="0.0004190760622638049" iyy="0.000918151887669355" iyz="5.075806162290533e-06" izz="0.00047870344808387727"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/depth_camera.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="depth_camera_rear_camera_parent">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="depth_camera_rear_depth_optical_frame">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="depth_camera_rear_color_frame">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="depth_camera_rear_color_optical_frame">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="wide_angle_camera_rear_camera">
    <inertial>
      <origin xyz="-0.053 -0.001 0.025" rpy="0.0 -0.0 0.0"/>
      <mass value="0.2835259572941578"/>
      <inertia ixx="0.0005524626764791863" ixy="1.6670733551703533e-05" ixz="0.00041863150936909273" iyy="0.0009350468734590578" iyz="1.30738066858219e-07" izz="0.00048708376409686106"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/wide_angle_camera.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="wide_angle_camera_rear_camera_parent">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="battery">
    <inertial>
      <origin xyz="-0.00067 -0.00023 -0.03362" rpy="0.0 -0.0 0.0"/>
      <mass value="5.467259683467572"/>
      <inertia ixx="0.007404026426365566" ixy="0.00016484299922405138" ixz="7.732879056078288e-05" iyy="0.0713595232749639" iyz="1.4117221724477263e-06" izz="0.07392141645549324"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/battery.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="docking_hatch_cover">
    <inertial>
      <origin xyz="-0.003 0.0 0.005" rpy="0.0 -0.0 0.0"/>
      <mass value="0.06421319590285805"/>
      <inertia ixx="0.0006251697963570101" ixy="0.0" ixz="3.408238859459389e-07" iyy="0.0010962773173132402" iyz="0.0" izz="0.0016980241155955308"/>
    </inertial>
  </link>
  <link name="imu_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.009878953215824316"/>
      <inertia ixx="5.565143644911071e-07" ixy="0.0" ixz="0.0" iyy="9.483795087191342e-07" iyz="0.0" izz="5.565143644911071e-07"/>
    </inertial>
    <visual>
      <geometry>
        <box size="0.024 0.024 0.01"/>
      </geometry>
      <origin xyz="0.0 0.0 0.005" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.024 0.024 0.01"/>
      </geometry>
      <origin xyz="0.0 0.0 0.005" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="depth_camera_left_camera">
    <inertial>
      <origin xyz="-0.021 -0.002 0.025" rpy="0.0 -0.0 0.0"/>
      <mass value="0.1584880464414695"/>
      <inertia ixx="0.0006293397025094096" ixy="0.00047870344808387727" ixz="0.0004190760622638049" iyy="0.000918151887669355" iyz="5.075806162290533e-06" izz="0.00047870344808387727"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/depth_camera.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="depth_camera_left_camera_parent">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="depth_camera_left_depth_optical_frame">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="depth_camera_left_color_frame">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="depth_camera_left_color_optical_frame">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="depth_camera_right_camera">
    <inertial>
      <origin xyz="-0.021 -0.002 0.025" rpy="0.0 -0.0 0.0"/>
      <mass value="0.1584880464414695"/>
      <inertia ixx="0.0006293397025094096" ixy="0.00047870344808387727" ixz="0.0004190760622638049" iyy="0.000918151887669355" iyz="5.075806162290533e-06" izz="0.00047870344808387727"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/depth_camera.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="depth_camera_right_camera_parent">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="depth_camera_right_depth_optical_frame">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="depth_camera_right_color_frame">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="depth_camera_right_color_optical_frame">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="lidar_cage">
    <inertial>
      <origin xyz="0.002 0.0 0.099" rpy="0.0 -0.0 0.0"/>
      <mass value="0.5384029502624252"/>
      <inertia ixx="0.0031180485603258356" ixy="0.0" ixz="1.0858945374834089e-05" iyy="0.002328682658359253" iyz="0.0" izz="0.0013103986887896242"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/lidar_cage.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.07" length="0.12"/>
      </geometry>
      <origin xyz="0.0 0.0 0.06" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="lidar">
    <inertial>
      <origin xyz="-0.012 0.001 -0.008" rpy="0.0 -0.0 0.0"/>
      <mass value="0.6865872484997899"/>
      <inertia ixx="0.0008365151819797476" ixy="6.872293804588185e-05" ixz="0.00026782830063421306" iyy="0.0013510288475756663" iyz="5.827001764821814e-05" izz="0.001347166176868279"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/lidar.dae"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="LF_HAA">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0.0 -0.0 0.0"/>
      <mass value="2.0153064560281604"/>
      <inertia ixx="0.001040266616265481" ixy="4.472202120803667e-05" ixz="8.747813072612431e-05" iyy="0.0017836538941749744" iyz="9.789054741560315e-05" izz="0.0017444522320239403"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/drive.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="LF_HIP">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0009133376630914593"/>
      <inertia ixx="9.133376630914592e-07" ixy="0.0" ixz="0.0" iyy="9.133376630914592e-07" iyz="0.0" izz="9.133376630914592e-07"/>
    </inertial>
  </link>
  <link name="LF_hip_fixed">
    <inertial>
      <origin xyz="0.048 0.008 -0.003" rpy="0.0 -0.0 0.0"/>
      <mass value="0.6758698706876798"/>
      <inertia ixx="0.0012723761784786906" ixy="7.673132375163967e-05" ixz="2.1352007887752132e-05" iyy="0.003469385266928292" iyz="6.513832879401979e-05" izz="0.0035597417619379302"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/hip_l.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="LF_HFE">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0.0 -0.0 0.0"/>
      <mass value="1.863208832706577"/>
      <inertia ixx="0.0009617564326249268" ixy="4.134679600815036e-05" ixz="8.087605006674871e-05" iyy="0.0016490393707505975" iyz="9.05026290357327e-05" izz="0.0016127963056038021"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/drive.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.05" length="0.14"/>
      </geometry>
      <origin xyz="-0.07 0.0 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
  </link>
  <link name="LF_THIGH">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0009560468865652145"/>
      <inertia ixx="9.560468865652144e-07" ixy="0.0" ixz="0.0" iyy="9.560468865652144e-07" iyz="0.0" izz="9.560468865652144e-07"/>
    </inertial>
  </link>
  <link name="LF_thigh_fixed">
    <inertial>
      <origin xyz="0.0 0.018 -0.169" rpy="0.0 -0.0 0.0"/>
      <mass value="0.9847282931621709"/>
      <inertia ixx="0.017824986539111656" ixy="4.971443810139115e-08" ixz="9.710568226842883e-06" iyy="0.018463750145432473" iyz="0.002409311769754606" izz="0.0027136061969981287"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/thigh.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.065" length="0.08"/>
      </geometry>
      <origin xyz="0.0 0.04 0.0" rpy="1.57079632679 -0.0 0.0"/>
    </collision>
    <collision>
      <geometry>
        <box size="0.075 0.06 0.282627"/>
      </geometry>
      <origin xyz="0.0 0.03 -0.1413135" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LF_KFE">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0.0 -0.0 0.0"/>
      <mass value="1.9503356485930374"/>
      <inertia ixx="0.0010067298001626961" ixy="4.328024255480725e-05" ixz="8.465795180534973e-05" iyy="0.0017261512581154739" iyz="9.47346859897471e-05" izz="0.0016882134055627928"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/drive.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.05" length="0.14"/>
      </geometry>
      <origin xyz="-0.07 0.0 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
  </link>
  <link name="LF_SHANK">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0010188362367914146"/>
      <inertia ixx="1.0188362367914145e-06" ixy="0.0" ixz="0.0" iyy="1.0188362367914145e-06" iyz="0.0" izz="1.0188362367914145e-06"/>
    </inertial>
  </link>
  <link name="LF_shank_fixed">
    <inertial>
      <origin xyz="0.03463 0.00688 0.00098" rpy="0.0 -0.0 0.0"/>
      <mass value="0.3437757230181591"/>
      <inertia ixx="0.0003336485417662643" ixy="2.1829187863360502e-05" ixz="1.3646496322831564e-05" iyy="0.0011306445683971133" iyz="7.744174235851542e-08" izz="0.0009107226434799034"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/shank_l.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.06" length="0.04"/>
      </geometry>
      <origin xyz="0.0 0.02 0.0" rpy="1.57079632679 -0.0 0.0"/>
    </collision>
    <collision>
      <geometry>
        <box size="0.114998 0.0675 0.04"/>
      </geometry>
      <origin xyz="0.057499 0.02 0.0" rpy="1.57079632679 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LF_FOOT">
    <inertial>
      <origin xyz="0.00948 -0.00948 0.1468" rpy="0.0 -0.0 0.0"/>
      <mass value="0.25470905919785364"/>
      <inertia ixx="0.003231484633951951" ixy="2.68002834415508e-06" ixz="6.943960897587066e-05" iyy="0.003231484583010139" iyz="6.94396293525954e-05" izz="8.475898345770189e-05"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/foot.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 -0.785398163397"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.0175" length="0.282504"/>
      </geometry>
      <origin xyz="0.0 0.0 0.168985" rpy="0.0 -0.0 0.0"/>
    </collision>
    <collision>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0225" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RF_HAA">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0.0 -0.0 0.0"/>
      <mass value="2.0153064560281604"/>
      <inertia ixx="0.001040266616265481" ixy="4.472202120803667e-05" ixz="8.747813072612431e-05" iyy="0.0017836538941749744" iyz="9.789054741560315e-05" izz="0.0017444522320239403"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/drive.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="RF_HIP">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0009401150718900122"/>
      <inertia ixx="9.401150718900122e-07" ixy="0.0" ixz="0.0" iyy="9.401150718900122e-07" iyz="0.0" izz="9.401150718900122e-07"/>
    </inertial>
  </link>
  <link name="RF_hip_fixed">
    <inertial>
      <origin xyz="0.048 -0.008 -0.003" rpy="0.0 -0.0 0.0"/>
      <mass value="0.695685153198609"/>
      <inertia ixx="0.0013096799473404073" ixy="-7.89809474196237e-05" ixz="2.1978010150644704e-05" iyy="0.0035711013696648904" iyz="-6.704806681212379e-05" izz="0.0036641069537269697"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/hip_r.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="RF_HFE">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0.0 -0.0 0.0"/>
      <mass value="1.917834746655625"/>
      <inertia ixx="0.0009899533921961174" ixy="4.255900930446085e-05" ixz="8.324718961586058e-05" iyy="0.001697386223333064" iyz="9.31560024735813e-05" izz="0.0016600805770503246"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/drive.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.05" length="0.14"/>
      </geometry>
      <origin xyz="-0.07 0.0 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
  </link>
  <link name="RF_THIGH">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0009568080686434204"/>
      <inertia ixx="9.568080686434203e-07" ixy="0.0" ixz="0.0" iyy="9.568080686434203e-07" iyz="0.0" izz="9.568080686434203e-07"/>
    </inertial>
  </link>
  <link name="RF_thigh_fixed">
    <inertial>
      <origin xyz="0.0 -0.018 -0.169" rpy="0.0 -0.0 0.0"/>
      <mass value="0.985512310702723"/>
      <inertia ixx="0.017839178374772124" ixy="-4.975401956945786e-08" ixz="9.71829955321122e-06" iyy="0.01847845054967485" iyz="-0.002411230007202705" izz="0.0027157667065228074"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/thigh.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 3.1415926535895866"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.065" length="0.08"/>
      </geometry>
      <origin xyz="0.0 -0.04 0.0" rpy="1.57079632679 -0.0 0.0"/>
    </collision>
    <collision>
      <geometry>
        <box size="0.075 0.06 0.282627"/>
      </geometry>
      <origin xyz="0.0 -0.03 -0.1413135" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RF_KFE">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0.0 -0.0 0.0"/>
      <mass value="1.9518884600325777"/>
      <inertia ixx="0.001007531334786414" ixy="4.331470126748764e-05" ixz="8.472535447837488e-05" iyy="0.0017275255792083134" iyz="9.481011152187653e-05" izz="0.001689557521428405"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/drive.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.05" length="0.14"/>
      </geometry>
      <origin xyz="-0.07 0.0 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
  </link>
  <link name="RF_SHANK">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0009928292890796335"/>
      <inertia ixx="9.928292890796333e-07" ixy="0.0" ixz="0.0" iyy="9.928292890796333e-07" iyz="0.0" izz="9.928292890796333e-07"/>
    </inertial>
  </link>
  <link name="RF_shank_fixed">
    <inertial>
      <origin xyz="0.03463 -0.00688 0.00098" rpy="0.0 -0.0 0.0"/>
      <mass value="0.3350004587212499"/>
      <inertia ixx="0.00032513178522926284" ixy="-2.1271973144397486e-05" ixz="1.3298154063790426e-05" iyy="0.0011017835865149651" iyz="-7.546495426294294e-08" izz="0.0008874754175630988"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/shank_r.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.06" length="0.04"/>
      </geometry>
      <origin xyz="0.0 -0.02 0.0" rpy="1.57079632679 -0.0 0.0"/>
    </collision>
    <collision>
      <geometry>
        <box size="0.114998 0.0675 0.04"/>
      </geometry>
      <origin xyz="0.057499 -0.02 0.0" rpy="1.57079632679 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RF_FOOT">
    <inertial>
      <origin xyz="0.00948 0.00948 0.1468" rpy="0.0 -0.0 0.0"/>
      <mass value="0.24820732226990835"/>
      <inertia ixx="0.003148997332389847" ixy="-2.611617588338194e-06" ixz="6.766708438894657e-05" iyy="0.003148997282748382" iyz="-6.766710424553236e-05" izz="8.25954145039413e-05"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/foot.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.785398163397"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.0175" length="0.282504"/>
      </geometry>
      <origin xyz="0.0 0.0 0.168985" rpy="0.0 -0.0 0.0"/>
    </collision>
    <collision>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0225" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LH_HAA">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0.0 -0.0 0.0"/>
      <mass value="2.0153064560281604"/>
      <inertia ixx="0.001040266616265481" ixy="4.472202120803667e-05" ixz="8.747813072612431e-05" iyy="0.0017836538941749744" iyz="9.789054741560315e-05" izz="0.0017444522320239403"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/drive.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="LH_HIP">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0009566154462032673"/>
      <inertia ixx="9.566154462032674e-07" ixy="0.0" ixz="0.0" iyy="9.566154462032674e-07" iyz="0.0" izz="9.566154462032674e-07"/>
    </inertial>
  </link>
  <link name="LH_hip_fixed">
    <inertial>
      <origin xyz="-0.048 0.008 -0.003" rpy="0.0 -0.0 0.0"/>
      <mass value="0.7078954301904178"/>
      <inertia ixx="0.001332666717798449" ixy="-8.036717686642889e-05" ixz="-2.236375590133998e-05" iyy="0.0036337793450233608" iyz="6.822485700777082e-05" izz="0.0037284173111162503"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/hip_r.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 3.1415926535895866"/>
    </visual>
  </link>
  <link name="LH_HFE">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0.0 -0.0 0.0"/>
      <mass value="1.9514955102546654"/>
      <inertia ixx="0.0010073285008528412" ixy="4.3305981249621914e-05" ixz="8.470829776129932e-05" iyy="0.001727177797659015" iyz="9.479102456428176e-05" izz="0.001689217383522777"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/drive.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.05" length="0.14"/>
      </geometry>
      <origin xyz="-0.07 0.0 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
  </link>
  <link name="LH_THIGH">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0009620351068112349"/>
      <inertia ixx="9.620351068112347e-07" ixy="0.0" ixz="0.0" iyy="9.620351068112347e-07" iyz="0.0" izz="9.620351068112347e-07"/>
    </inertial>
  </link>
  <link name="LH_thigh_fixed">
    <inertial>
      <origin xyz="0.0 0.018 -0.169" rpy="0.0 -0.0 0.0"/>
      <mass value="0.9908961600155719"/>
      <inertia ixx="0.017936633725853756" ixy="-5.002582555418421e-08" ixz="-9.771390579881712e-06" iyy="0.018579398241767547" iyz="0.002424402545867536" izz="0.0027306029278038437"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/thigh.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.065" length="0.08"/>
      </geometry>
      <origin xyz="0.0 0.04 0.0" rpy="1.57079632679 -0.0 0.0"/>
    </collision>
    <collision>
      <geometry>
        <box size="0.075 0.06 0.282627"/>
      </geometry>
      <origin xyz="0.0 0.03 -0.1413135" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LH_KFE">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0.0 -0.0 0.0"/>
      <mass value="1.9625516178949192"/>
      <inertia ixx="0.0010130354739286188" ixy="4.35513292853446e-05" ixz="8.518820870813484e-05" iyy="0.0017369630436636458" iyz="9.532805873392525e-05" izz="0.0016987875665551624"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/drive.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.05" length="0.14"/>
      </geometry>
      <origin xyz="-0.07 0.0 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
  </link>
  <link name="LH_SHANK">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.000991790011129143"/>
      <inertia ixx="9.91790011129143e-07" ixy="0.0" ixz="0.0" iyy="9.91790011129143e-07" iyz="0.0" izz="9.91790011129143e-07"/>
    </inertial>
  </link>
  <link name="LH_shank_fixed">
    <inertial>
      <origin xyz="-0.03463 0.00688 0.00098" rpy="0.0 -0.0 0.0"/>
      <mass value="0.3346497855551954"/>
      <inertia ixx="0.00032479144243407234" ixy="-2.1249705980348677e-05" ixz="-1.3284233767065967e-05" iyy="0.0011006302569342688" iyz="7.538595874592616e-08" izz="0.0008865464223740764"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/shank_r.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 3.1415926535895866"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.06" length="0.04"/>
      </geometry>
      <origin xyz="0.0 0.02 0.0" rpy="1.57079632679 -0.0 0.0"/>
    </collision>
    <collision>
      <geometry>
        <box size="0.114998 0.0675 0.04"/>
      </geometry>
      <origin xyz="-0.057499 0.02 0.0" rpy="1.57079632679 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LH_FOOT">
    <inertial>
      <origin xyz="-0.00948 -0.00948 0.1468" rpy="0.0 -0.0 0.0"/>
      <mass value="0.24794750278228575"/>
      <inertia ixx="0.003145701011935059" ixy="-2.608883788474988e-06" ixz="-6.759625155841576e-05" iyy="0.0031457009623455582" iyz="6.759627139421599e-05" izz="8.250895493425521e-05"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/foot.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 -2.35619449019"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.0175" length="0.282504"/>
      </geometry>
      <origin xyz="0.0 0.0 0.168985" rpy="0.0 -0.0 0.0"/>
    </collision>
    <collision>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0225" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RH_HAA">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0.0 -0.0 0.0"/>
      <mass value="2.0153064560281604"/>
      <inertia ixx="0.001040266616265481" ixy="4.472202120803667e-05" ixz="8.747813072612431e-05" iyy="0.0017836538941749744" iyz="9.789054741560315e-05" izz="0.0017444522320239403"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/drive.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="RH_HIP">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0009681182962875004"/>
      <inertia ixx="9.681182962875003e-07" ixy="0.0" ixz="0.0" iyy="9.681182962875003e-07" iyz="0.0" izz="9.681182962875003e-07"/>
    </inertial>
  </link>
  <link name="RH_hip_fixed">
    <inertial>
      <origin xyz="-0.048 -0.008 -0.003" rpy="0.0 -0.0 0.0"/>
      <mass value="0.7164075392527502"/>
      <inertia ixx="0.0013486914072678945" ixy="8.133355430770548e-05" ixz="-2.2632669530609183e-05" iyy="0.0036774738297934767" iyz="-6.904522877292824e-05" izz="0.003773249772845199"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/hip_l.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 3.1415926535895866"/>
    </visual>
  </link>
  <link name="RH_HFE">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0.0 -0.0 0.0"/>
      <mass value="1.9749613244265007"/>
      <inertia ixx="0.0010194411515285896" ixy="4.3826715272935137e-05" ixz="8.572687513625815e-05" iyy="0.0017479462970117485" iyz="9.593084197912841e-05" izz="0.0017095294267784678"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/drive.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.05" length="0.14"/>
      </geometry>
      <origin xyz="-0.07 0.0 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
  </link>
  <link name="RH_THIGH">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0009589921061086321"/>
      <inertia ixx="9.58992106108632e-07" ixy="0.0" ixz="0.0" iyy="9.58992106108632e-07" iyz="0.0" izz="9.58992106108632e-07"/>
    </inertial>
  </link>
  <link name="RH_thigh_fixed">
    <inertial>
      <origin xyz="0.0 -0.018 -0.169" rpy="0.0 -0.0 0.0"/>
      <mass value="0.987761869291891"/>
      <inertia ixx="0.0178798985935871" ixy="4.986758951764887e-08" ixz="-9.740482821745375e-06" iyy="0.01852062998944146" iyz="-0.002416733949785923" izz="0.0027219657932866033"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/thigh.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 3.1415926535895866"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.065" length="0.08"/>
      </geometry>
      <origin xyz="0.0 -0.04 0.0" rpy="1.57079632679 -0.0 0.0"/>
    </collision>
    <collision>
      <geometry>
        <box size="0.075 0.06 0.282627"/>
      </geometry>
      <origin xyz="0.0 -0.03 -0.1413135" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RH_KFE">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0.0 -0.0 0.0"/>
      <mass value="1.9563438964616093"/>
      <inertia ixx="0.001009831154629769" ixy="4.341357264353777e-05" ixz="8.491875099591937e-05" iyy="0.0017314688785080902" iyz="9.502652779430435e-05" izz="0.0016934141537534874"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/drive.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.05" length="0.14"/>
      </geometry>
      <origin xyz="-0.07 0.0 0.0" rpy="0.0 1.57079632679 0.0"/>
    </collision>
  </link>
  <link name="RH_SHANK">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0009906475426879186"/>
      <inertia ixx="9.906475426879184e-07" ixy="0.0" ixz="0.0" iyy="9.906475426879184e-07" iyz="0.0" izz="9.906475426879184e-07"/>
    </inertial>
  </link>
  <link name="RH_shank_fixed">
    <inertial>
      <origin xyz="-0.03463 -0.00688 0.00098" rpy="0.0 -0.0 0.0"/>
      <mass value="0.3342642938537575"/>
      <inertia ixx="0.0003244173068118167" ixy="2.1225227897089696e-05" ixz="-1.3268931316270518e-05" iyy="0.0010993624126124928" iyz="-7.529911971970869e-08" izz="0.0008855251867315741"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/shank_l.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 3.1415926535895866"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.06" length="0.04"/>
      </geometry>
      <origin xyz="0.0 -0.02 0.0" rpy="1.57079632679 -0.0 0.0"/>
    </collision>
    <collision>
      <geometry>
        <box size="0.114998 0.0675 0.04"/>
      </geometry>
      <origin xyz="-0.057499 -0.02 0.0" rpy="1.57079632679 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RH_FOOT">
    <inertial>
      <origin xyz="-0.00948 0.00948 0.1468" rpy="0.0 -0.0 0.0"/>
      <mass value="0.24766188567197964"/>
      <inertia ixx="0.0031420773979730955" ixy="2.605878548089716e-06" ixz="-6.751838569640466e-05" iyy="0.003142077348440718" iyz="-6.751840550935552e-05" izz="8.24139107453916e-05"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/foot.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 2.356194490189586"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.0175" length="0.282504"/>
      </geometry>
      <origin xyz="0.0 0.0 0.168985" rpy="0.0 -0.0 0.0"/>
    </collision>
    <collision>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0225" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="hatch">
    <inertial>
      <origin xyz="0.116 0.0 0.0758" rpy="0.0 -0.0 0.0"/>
      <mass value="0.14028113566470526"/>
      <inertia ixx="0.0009878953215824316" ixy="0.0009878953215824316" ixz="0.0009878953215824316" iyy="0.0009878953215824316" iyz="0.0009878953215824316" izz="0.0009878953215824316"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/anymal_c_simple_description/meshes/hatch.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.116 0.0 0.073" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <joint name="base_to_base_inertia" type="fixed">
    <parent link="base"/>
    <child link="base_inertia"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_top_shell" type="fixed">
    <parent link="base"/>
    <child link="top_shell"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_bottom_shell" type="fixed">
    <parent link="base"/>
    <child link="bottom_shell"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_remote" type="fixed">
    <parent link="base"/>
    <child link="remote"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_handle" type="fixed">
    <parent link="base"/>
    <child link="handle"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_face_front" type="fixed">
    <parent link="base"/>
    <child link="face_front"/>
    <origin xyz="0.4145 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="face_front_to_depth_camera_front_camera" type="fixed">
    <parent link="face_front"/>
    <child link="depth_camera_front_camera"/>
    <origin xyz="0.04715 0.0 -0.0292" rpy="0.0 0.523598775598 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_front_camera_to_camera_parent" type="fixed">
    <parent link="depth_camera_front_camera"/>
    <child link="depth_camera_front_camera_parent"/>
    <origin xyz="0.0255 0.0175 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_front_camera_parent_to_depth_optical_frame" type="fixed">
    <parent link="depth_camera_front_camera_parent"/>
    <child link="depth_camera_front_depth_optical_frame"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.57079632679 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_front_camera_parent_to_color_frame" type="fixed">
    <parent link="depth_camera_front_camera_parent"/>
    <child link="depth_camera_front_color_frame"/>
    <origin xyz="0.0 0.015 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_front_color_frame_to_color_optical_frame" type="fixed">
    <parent link="depth_camera_front_color_frame"/>
    <child link="depth_camera_front_color_optical_frame"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.57079632679 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="face_front_to_wide_angle_camera_front_camera" type="fixed">
    <parent link="face_front"/>
    <child link="wide_angle_camera_front_camera"/>
    <origin xyz="0.0985 0.0 0.01497" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="wide_angle_camera_front_camera_to_camera_parent" type="fixed">
    <parent link="wide_angle_camera_front_camera"/>
    <child link="wide_angle_camera_front_camera_parent"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.57079632679 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_face_rear" type="fixed">
    <parent link="base"/>
    <child link="face_rear"/>
    <origin xyz="-0.4145 0.0 0.0" rpy="0.0 -0.0 -3.1415926535895866"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="face_rear_to_depth_camera_rear_camera" type="fixed">
    <parent link="face_rear"/>
    <child link="depth_camera_rear_camera"/>
    <origin xyz="0.04715 0.0 -0.0292" rpy="0.0 0.523598775598 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_rear_camera_to_camera_parent" type="fixed">
    <parent link="depth_camera_rear_camera"/>
    <child link="depth_camera_rear_camera_parent"/>
    <origin xyz="0.0255 0.0175 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_rear_camera_parent_to_depth_optical_frame" type="fixed">
    <parent link="depth_camera_rear_camera_parent"/>
    <child link="depth_camera_rear_depth_optical_frame"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.57079632679 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_rear_camera_parent_to_color_frame" type="fixed">
    <parent link="depth_camera_rear_camera_parent"/>
    <child link="depth_camera_rear_color_frame"/>
    <origin xyz="0.0 0.015 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_rear_color_frame_to_color_optical_frame" type="fixed">
    <parent link="depth_camera_rear_color_frame"/>
    <child link="depth_camera_rear_color_optical_frame"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.57079632679 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="face_rear_to_wide_angle_camera_rear_camera" type="fixed">
    <parent link="face_rear"/>
    <child link="wide_angle_camera_rear_camera"/>
    <origin xyz="0.0985 0.0 0.01497" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="wide_angle_camera_rear_camera_to_camera_parent" type="fixed">
    <parent link="wide_angle_camera_rear_camera"/>
    <child link="wide_angle_camera_rear_camera_parent"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.57079632679 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_battery" type="fixed">
    <parent link="base"/>
    <child link="battery"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_to_docking_hatch_cover" type="fixed">
    <parent link="base"/>
    <child link="docking_hatch_cover"/>
    <origin xyz="0.343 0.0 -0.07" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="imu_joint" type="fixed">
    <parent link="base"/>
    <child link="imu_link"/>
    <origin xyz="0.2488 0.00835 0.04628" rpy="0.0 -0.0 1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_to_depth_camera_left_camera" type="fixed">
    <parent link="base"/>
    <child link="depth_camera_left_camera"/>
    <origin xyz="0.0 0.07646 0.02905" rpy="0.0 0.523598775598 1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_left_camera_to_camera_parent" type="fixed">
    <parent link="depth_camera_left_camera"/>
    <child link="depth_camera_left_camera_parent"/>
    <origin xyz="0.0255 0.0175 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_left_camera_parent_to_depth_optical_frame" type="fixed">
    <parent link="depth_camera_left_camera_parent"/>
    <child link="depth_camera_left_depth_optical_frame"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.57079632679 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_left_camera_parent_to_color_frame" type="fixed">
    <parent link="depth_camera_left_camera_parent"/>
    <child link="depth_camera_left_color_frame"/>
    <origin xyz="0.0 0.015 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_left_color_frame_to_color_optical_frame" type="fixed">
    <parent link="depth_camera_left_color_frame"/>
    <child link="depth_camera_left_color_optical_frame"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.57079632679 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_to_depth_camera_right_camera" type="fixed">
    <parent link="base"/>
    <child link="depth_camera_right_camera"/>
    <origin xyz="0.0 -0.07646 0.02905" rpy="0.0 0.523598775598 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_right_camera_to_camera_parent" type="fixed">
    <parent link="depth_camera_right_camera"/>
    <child link="depth_camera_right_camera_parent"/>
    <origin xyz="0.0255 0.0175 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_right_camera_parent_to_depth_optical_frame" type="fixed">
    <parent link="depth_camera_right_camera_parent"/>
    <child link="depth_camera_right_depth_optical_frame"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.57079632679 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_right_camera_parent_to_color_frame" type="fixed">
    <parent link="depth_camera_right_camera_parent"/>
    <child link="depth_camera_right_color_frame"/>
    <origin xyz="0.0 0.015 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="depth_camera_right_color_frame_to_color_optical_frame" type="fixed">
    <parent link="depth_camera_right_color_frame"/>
    <child link="depth_camera_right_color_optical_frame"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.57079632679 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_to_lidar_cage" type="fixed">
    <parent link="base"/>
    <child link="lidar_cage"/>
    <origin xyz="-0.364 0.0 0.0735" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="lidar_cage_to_lidar" type="fixed">
    <parent link="lidar_cage"/>
    <child link="lidar"/>
    <origin xyz="0.0 0.0 0.0687" rpy="0.0 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_LF_HAA" type="fixed">
    <parent link="base"/>
    <child link="LF_HAA"/>
    <origin xyz="0.2999 0.104 0.0" rpy="2.61799387799 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="LF_HAA" type="revolute">
    <parent link="LF_HAA"/>
    <child link="LF_HIP"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="80.0" velocity="7.5" lower="-0.72" upper="0.49"/>
    <dynamics damping="0.0013012297830183462" friction="0.00813987720374999"/>
  </joint>
  <joint name="LF_HIP_LF_hip_fixed" type="fixed">
    <parent link="LF_HIP"/>
    <child link="LF_hip_fixed"/>
    <origin xyz="0.0 0.0 0.0" rpy="-2.61799387799 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="LF_hip_fixed_LF_HFE" type="fixed">
    <parent link="LF_hip_fixed"/>
    <child link="LF_HFE"/>
    <origin xyz="0.0599 0.08381 0.0" rpy="0.0 -0.0 1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="LF_HFE" type="revolute">
    <parent link="LF_HFE"/>
    <child link="LF_THIGH"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="80.0" velocity="7.5" lower="-9.42477796077" upper="9.42477796077"/>
    <dynamics damping="0.0034316520183140815" friction="0.03261642775826683"/>
  </joint>
  <joint name="LF_THIGH_LF_thigh_fixed" type="fixed">
    <parent link="LF_THIGH"/>
    <child link="LF_thigh_fixed"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="LF_thigh_fixed_LF_KFE" type="fixed">
    <parent link="LF_thigh_fixed"/>
    <child link="LF_KFE"/>
    <origin xyz="0.0 0.1003 -0.285" rpy="0.0 -0.0 1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="LF_KFE" type="revolute">
    <parent link="LF_KFE"/>
    <child link="LF_SHANK"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="80.0" velocity="7.5" lower="-9.42477796077" upper="9.42477796077"/>
    <dynamics damping="0.0003158925000524491" friction="0.00030032635228101394"/>
  </joint>
  <joint name="LF_shank_LF_shank_fixed" type="fixed">
    <parent link="LF_SHANK"/>
    <child link="LF_shank_fixed"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="LF_shank_fixed_LF_FOOT" type="fixed">
    <parent link="LF_shank_fixed"/>
    <child link="LF_FOOT"/>
    <origin xyz="0.08795 0.01305 -0.33797" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_RF_HAA" type="fixed">
    <parent link="base"/>
    <child link="RF_HAA"/>
    <origin xyz="0.2999 -0.104 0.0" rpy="-2.61799387799 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RF_HAA" type="revolute">
    <parent link="RF_HAA"/>
    <child link="RF_HIP"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="80.0" velocity="7.5" lower="-0.49" upper="0.72"/>
    <dynamics damping="0.004260304700666766" friction="0.04314164493713125"/>
  </joint>
  <joint name="RF_HIP_RF_hip_fixed" type="fixed">
    <parent link="RF_HIP"/>
    <child link="RF_hip_fixed"/>
    <origin xyz="0.0 0.0 0.0" rpy="2.61799387799 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RF_hip_fixed_RF_HFE" type="fixed">
    <parent link="RF_hip_fixed"/>
    <child link="RF_HFE"/>
    <origin xyz="0.0599 -0.08381 0.0" rpy="0.0 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RF_HFE" type="revolute">
    <parent link="RF_HFE"/>
    <child link="RF_THIGH"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="-1.0 0.0 0.0"/>
    <limit effort="80.0" velocity="7.5" lower="-9.42477796077" upper="9.42477796077"/>
    <dynamics damping="0.0019423386685435428" friction="0.005897797415445745"/>
  </joint>
  <joint name="RF_THIGH_RF_thigh_fixed" type="fixed">
    <parent link="RF_THIGH"/>
    <child link="RF_thigh_fixed"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RF_thigh_fixed_RF_KFE" type="fixed">
    <parent link="RF_thigh_fixed"/>
    <child link="RF_KFE"/>
    <origin xyz="0.0 -0.1003 -0.285" rpy="0.0 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RF_KFE" type="revolute">
    <parent link="RF_KFE"/>
    <child link="RF_SHANK"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="-1.0 0.0 0.0"/>
    <limit effort="80.0" velocity="7.5" lower="-9.42477796077" upper="9.42477796077"/>
    <dynamics damping="0.0012372871993630687" friction="0.0010031522697243672"/>
  </joint>
  <joint name="RF_shank_RF_shank_fixed" type="fixed">
    <parent link="RF_SHANK"/>
    <child link="RF_shank_fixed"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RF_shank_fixed_RF_FOOT" type="fixed">
    <parent link="RF_shank_fixed"/>
    <child link="RF_FOOT"/>
    <origin xyz="0.08795 -0.01305 -0.33797" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_LH_HAA" type="fixed">
    <parent link="base"/>
    <child link="LH_HAA"/>
    <origin xyz="-0.2999 0.104 0.0" rpy="-2.61799387799 -0.0 3.1415926535895866"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="LH_HAA" type="revolute">
    <parent link="LH_HAA"/>
    <child link="LH_HIP"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="-1.0 0.0 0.0"/>
    <limit effort="80.0" velocity="7.5" lower="-0.72" upper="0.49"/>
    <dynamics damping="0.0015125620440227926" friction="0.05353949088408353"/>
  </joint>
  <joint name="LH_HIP_LH_hip_fixed" type="fixed">
    <parent link="LH_HIP"/>
    <child link="LH_hip_fixed"/>
    <origin xyz="0.0 0.0 0.0" rpy="-2.61799387799 -0.0 3.1415926535895866"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="LH_hip_fixed_LH_HFE" type="fixed">
    <parent link="LH_hip_fixed"/>
    <child link="LH_HFE"/>
    <origin xyz="-0.0599 0.08381 0.0" rpy="0.0 -0.0 1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="LH_HFE" type="revolute">
    <parent link="LH_HFE"/>
    <child link="LH_THIGH"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="80.0" velocity="7.5" lower="-9.42477796077" upper="9.42477796077"/>
    <dynamics damping="0.002772290549640727" friction="0.031166799747634165"/>
  </joint>
  <joint name="LH_THIGH_LH_thigh_fixed" type="fixed">
    <parent link="LH_THIGH"/>
    <child link="LH_thigh_fixed"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="LH_thigh_fixed_LH_KFE" type="fixed">
    <parent link="LH_thigh_fixed"/>
    <child link="LH_KFE"/>
    <origin xyz="0.0 0.1003 -0.285" rpy="0.0 -0.0 1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="LH_KFE" type="revolute">
    <parent link="LH_KFE"/>
    <child link="LH_SHANK"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="80.0" velocity="7.5" lower="-9.42477796077" upper="9.42477796077"/>
    <dynamics damping="0.0014269773051704888" friction="0.0011502110478706098"/>
  </joint>
  <joint name="LH_shank_LH_shank_fixed" type="fixed">
    <parent link="LH_SHANK"/>
    <child link="LH_shank_fixed"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="LH_shank_fixed_LH_FOOT" type="fixed">
    <parent link="LH_shank_fixed"/>
    <child link="LH_FOOT"/>
    <origin xyz="-0.08795 0.01305 -0.33797" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_RH_HAA" type="fixed">
    <parent link="base"/>
    <child link="RH_HAA"/>
    <origin xyz="-0.2999 -0.104 0.0" rpy="2.61799387799 -0.0 3.1415926535895866"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RH_HAA" type="revolute">
    <parent link="RH_HAA"/>
    <child link="RH_HIP"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="-1.0 0.0 0.0"/>
    <limit effort="80.0" velocity="7.5" lower="-0.49" upper="0.72"/>
    <dynamics damping="0.002362302814918316" friction="0.04430529441457282"/>
  </joint>
  <joint name="RH_HIP_RH_hip_fixed" type="fixed">
    <parent link="RH_HIP"/>
    <child link="RH_hip_fixed"/>
    <origin xyz="0.0 0.0 0.0" rpy="2.61799387799 -0.0 3.1415926535895866"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RH_hip_fixed_RH_HFE" type="fixed">
    <parent link="RH_hip_fixed"/>
    <child link="RH_HFE"/>
    <origin xyz="-0.0599 -0.08381 0.0" rpy="0.0 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RH_HFE" type="revolute">
    <parent link="RH_HFE"/>
    <child link="RH_THIGH"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="-1.0 0.0 0.0"/>
    <limit effort="80.0" velocity="7.5" lower="-9.42477796077" upper="9.42477796077"/>
    <dynamics damping="0.006523917333581938" friction="0.03601658026204102"/>
  </joint>
  <joint name="RH_THIGH_RH_thigh_fixed" type="fixed">
    <parent link="RH_THIGH"/>
    <child link="RH_thigh_fixed"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RH_thigh_fixed_RH_KFE" type="fixed">
    <parent link="RH_thigh_fixed"/>
    <child link="RH_KFE"/>
    <origin xyz="0.0 -0.1003 -0.285" rpy="0.0 -0.0 -1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RH_KFE" type="revolute">
    <parent link="RH_KFE"/>
    <child link="RH_SHANK"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="-1.0 0.0 0.0"/>
    <limit effort="80.0" velocity="7.5" lower="-9.42477796077" upper="9.42477796077"/>
    <dynamics damping="0.0012127254703371514" friction="0.00117432294361637"/>
  </joint>
  <joint name="RH_shank_RH_shank_fixed" type="fixed">
    <parent link="RH_SHANK"/>
    <child link="RH_shank_fixed"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 1.57079632679"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RH_shank_fixed_RH_FOOT" type="fixed">
    <parent link="RH_shank_fixed"/>
    <child link="RH_FOOT"/>
    <origin xyz="-0.08795 -0.01305 -0.33797" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="base_hatch" type="fixed">
    <parent link="base"/>
    <child link="hatch"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
</robot>
