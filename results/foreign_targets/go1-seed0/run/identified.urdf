<?xml version='1.0' encoding='UTF-8'?>
<robot name="go1">
  <link name="base">
    <inertial>
      <mass value="9.842234042469656e-07"/>
      <inertia ixx="9.842234042469656e-07" ixy="9.842234042469656e-07" ixz="9.842234042469656e-07" iyy="9.842234042469656e-07" iyz="9.842234042469656e-07" izz="9.842234042469656e-07"/>
    </inertial>
    <visual>
      <geometry>
        <box size="0.001 0.001 0.001"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
  </link>
  <link name="trunk">
    <inertial>
      <origin xyz="0.0223 0.002 -0.0005" rpy="0.0 -0.0 0.0"/>
      <mass value="5.121898595701209"/>
      <inertia ixx="0.016547606072167" ixy="-0.00022605338039488992" ixz="-0.00028988263029647586" iyy="0.06201548856442046" iyz="-4.1212485028373616e-05" izz="0.07052425983043867"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/trunk.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.3762 0.0935 0.114"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="imu_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0009842234042469658"/>
      <inertia ixx="9.842234042469657e-05" ixy="0.0" ixz="0.0" iyy="9.842234042469657e-05" iyz="0.0" izz="9.842234042469657e-05"/>
    </inertial>
    <visual>
      <geometry>
        <box size="0.001 0.001 0.001"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="grey"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.001 0.001 0.001"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="FR_hip">
    <inertial>
      <origin xyz="-0.005657 0.008752 -0.000102" rpy="0.0 -0.0 0.0"/>
      <mass value="0.594093622118517"/>
      <inertia ixx="0.0003357567904305899" ixy="1.088273563999006e-05" ixz="1.297488407892179e-06" iyy="0.0006223419324689299" iyz="-1.6517953896842886e-06" izz="0.0004026729779134589"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/hip.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.046" length="0.04"/>
      </geometry>
      <origin xyz="0.0 -0.08 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="FR_hip_rotor">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.08759588297797993"/>
      <inertia ixx="0.00011007751397778913" ixy="0.0" ixz="0.0" iyy="5.870597339311876e-05" iyz="0.0" izz="5.870597339311876e-05"/>
    </inertial>
    <visual>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="FR_thigh">
    <inertial>
      <origin xyz="-0.003342 0.018054 -0.033451" rpy="0.0 -0.0 0.0"/>
      <mass value="0.9181991323306659"/>
      <inertia ixx="0.004423085456617111" ixy="-5.7384259020851905e-05" ixz="-0.00021802951183722173" iyy="0.004476891181231956" iyz="-0.000570881592625047" izz="0.0007388603591912592"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/thigh_mirror.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.213 0.0245 0.034"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.1065" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="FR_thigh_rotor">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.08946587541209479"/>
      <inertia ixx="5.995922551354177e-05" ixy="0.0" ixz="0.0" iyy="0.0001124274431217922" iyz="0.0" izz="5.995922551354177e-05"/>
    </inertial>
    <visual>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="FR_calf">
    <inertial>
      <origin xyz="0.006197 0.001408 -0.116695" rpy="0.0 -0.0 0.0"/>
      <mass value="0.1349042947224422"/>
      <inertia ixx="0.0010811180442146103" ixy="-2.538766923079249e-07" ixz="7.067639793581172e-06" iyy="0.0010926717120404532" iyz="2.062621151405979e-06" izz="2.4612716731688188e-05"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/calf.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.213 0.016 0.016"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.1065" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="FR_calf_rotor">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.08882578562764049"/>
      <inertia ixx="5.953024309361655e-05" ixy="0.0" ixz="0.0" iyy="0.0001116230732153547" iyz="0.0" izz="5.953024309361655e-05"/>
    </inertial>
    <visual>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="FR_foot">
    <inertial>
      <mass value="0.05957705379978604"/>
      <inertia ixx="9.532328607965769e-06" ixy="0.0" ixz="0.0" iyy="9.532328607965769e-06" iyz="0.0" izz="9.532328607965769e-06"/>
    </inertial>
    <visual>
      <geometry>
        <sphere radius="0.01"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="grey"/>
    </visual>
    <collision>
      <geometry>
        <sphere radius="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="FL_hip">
    <inertial>
      <origin xyz="-0.005657 -0.008752 -0.000102" rpy="0.0 -0.0 0.0"/>
      <mass value="0.5943099351974666"/>
      <inertia ixx="0.0003358790415075451" ixy="-1.088669810981979e-05" ixz="1.2979608312644608e-06" iyy="0.0006225685309284313" iyz="1.6523968183703314e-06" izz="0.000402819593578767"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/hip.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.046" length="0.04"/>
      </geometry>
      <origin xyz="0.0 0.08 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="FL_hip_rotor">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.08759588297797993"/>
      <inertia ixx="0.00011007751397778913" ixy="0.0" ixz="0.0" iyy="5.870597339311876e-05" iyz="0.0" izz="5.870597339311876e-05"/>
    </inertial>
    <visual>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="FL_thigh">
    <inertial>
      <origin xyz="-0.003342 -0.018054 -0.033451" rpy="0.0 -0.0 0.0"/>
      <mass value="0.9190513776840405"/>
      <inertia ixx="0.004427190834083993" ixy="5.7437521397590636e-05" ixz="-0.00021823188039957287" iyy="0.0044810464995854865" iyz="0.0005714114680818085" izz="0.0007395461475848021"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/thigh.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.213 0.0245 0.034"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.1065" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="FL_thigh_rotor">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.08949845047812947"/>
      <inertia ixx="5.998105702998864e-05" ixy="0.0" ixz="0.0" iyy="0.00011246837863342649" iyz="0.0" izz="5.998105702998864e-05"/>
    </inertial>
    <visual>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="FL_calf">
    <inertial>
      <origin xyz="0.006197 0.001408 -0.116695" rpy="0.0 -0.0 0.0"/>
      <mass value="0.13513444679802358"/>
      <inertia ixx="0.0010829624744630054" ixy="-2.5430981601089245e-07" ixz="7.0796974672920125e-06" iyy="0.0010945358533042476" iyz="2.0661400648706013e-06" izz="2.465470700229558e-05"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/calf.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.213 0.016 0.016"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.1065" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="FL_calf_rotor">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.08890823110204304"/>
      <inertia ixx="5.958549730947822e-05" ixy="0.0" ixz="0.0" iyy="0.00011172667845971572" iyz="0.0" izz="5.958549730947822e-05"/>
    </inertial>
    <visual>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="FL_foot">
    <inertial>
      <mass value="0.059678694615723414"/>
      <inertia ixx="9.548591138515748e-06" ixy="0.0" ixz="0.0" iyy="9.548591138515748e-06" iyz="0.0" izz="9.548591138515748e-06"/>
    </inertial>
    <visual>
      <geometry>
        <sphere radius="0.01"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="grey"/>
    </visual>
    <collision>
      <geometry>
        <sphere radius="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RR_hip">
    <inertial>
      <origin xyz="0.005657 0.008752 -0.000102" rpy="0.0 -0.0 0.0"/>
      <mass value="0.5967260204942425"/>
      <inertia ixx="0.00033724451155208" ixy="-1.0930956483566873e-05" ixz="-1.30323751249505e-06" iyy="0.0006250994976593035" iyz="-1.6591144103553575e-06" izz="0.00040445720123036304"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/hip.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.2246467991473532e-16 1.2246467991473532e-16 3.141592653589793"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.046" length="0.04"/>
      </geometry>
      <origin xyz="0.0 -0.08 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RR_hip_rotor">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.08759588297797993"/>
      <inertia ixx="0.00011007751397778913" ixy="0.0" ixz="0.0" iyy="5.870597339311876e-05" iyz="0.0" izz="5.870597339311876e-05"/>
    </inertial>
    <visual>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="RR_thigh">
    <inertial>
      <origin xyz="-0.003342 0.018054 -0.033451" rpy="0.0 -0.0 0.0"/>
      <mass value="0.91628127499061"/>
      <inertia ixx="0.004413846886670811" ixy="-5.726439959331416e-05" ixz="-0.00021757411007860273" iyy="0.004467540226400663" iyz="-0.0005696891830330888" izz="0.0007373170896397466"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/thigh_mirror.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.213 0.0245 0.034"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.1065" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="RR_thigh_rotor">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.08986229411842231"/>
      <inertia ixx="6.022490176720826e-05" ixy="0.0" ixz="0.0" iyy="0.0001129256033572201" iyz="0.0" izz="6.022490176720826e-05"/>
    </inertial>
    <visual>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RR_calf">
    <inertial>
      <origin xyz="0.006197 0.001408 -0.116695" rpy="0.0 -0.0 0.0"/>
      <mass value="0.13525738787160205"/>
      <inertia ixx="0.0010839477196940357" ixy="-2.545411790907195e-07" ixz="7.086138353593493e-06" iyy="0.0010955316276316954" iyz="2.0680197741805322e-06" izz="2.4677137080039968e-05"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/calf.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.213 0.016 0.016"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.1065" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="RR_calf_rotor">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.08864025377626551"/>
      <inertia ixx="5.940590131452707e-05" ixy="0.0" ixz="0.0" iyy="0.00011138992430163022" iyz="0.0" izz="5.940590131452707e-05"/>
    </inertial>
    <visual>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RR_foot">
    <inertial>
      <mass value="0.059732988416894506"/>
      <inertia ixx="9.557278146703122e-06" ixy="0.0" ixz="0.0" iyy="9.557278146703122e-06" iyz="0.0" izz="9.557278146703122e-06"/>
    </inertial>
    <visual>
      <geometry>
        <sphere radius="0.01"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="grey"/>
    </visual>
    <collision>
      <geometry>
        <sphere radius="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RL_hip">
    <inertial>
      <origin xyz="0.005657 -0.008752 -0.000102" rpy="0.0 -0.0 0.0"/>
      <mass value="0.5960059932093003"/>
      <inertia ixx="0.0003368375823388819" ixy="1.0917766867816306e-05" ixz="-1.3016649875245797e-06" iyy="0.0006243452340966963" iyz="1.6571124737826786e-06" izz="0.00040396917119568145"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/hip.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 1.2246467991473532e-16 3.141592653589793"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.046" length="0.04"/>
      </geometry>
      <origin xyz="0.0 0.08 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RL_hip_rotor">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.08759588297797993"/>
      <inertia ixx="0.00011007751397778913" ixy="0.0" ixz="0.0" iyy="5.870597339311876e-05" iyz="0.0" izz="5.870597339311876e-05"/>
    </inertial>
    <visual>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="RL_thigh">
    <inertial>
      <origin xyz="-0.003342 -0.018054 -0.033451" rpy="0.0 -0.0 0.0"/>
      <mass value="0.9161235233919981"/>
      <inertia ixx="0.004413086976563069" ixy="5.7254540665901844e-05" ixz="-0.0002175366514241281" iyy="0.004466771072177157" iyz="0.0005695911024744347" izz="0.0007371901494165322"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/thigh.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.213 0.0245 0.034"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.1065" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="RL_thigh_rotor">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.08975386361358328"/>
      <inertia ixx="6.015223261752138e-05" ixy="0.0" ixz="0.0" iyy="0.0001127893439805661" iyz="0.0" izz="6.015223261752138e-05"/>
    </inertial>
    <visual>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RL_calf">
    <inertial>
      <origin xyz="0.006197 0.001408 -0.116695" rpy="0.0 -0.0 0.0"/>
      <mass value="0.13512692594215595"/>
      <inertia ixx="0.0010829022026013634" ixy="-2.5429566249550637e-07" ixz="7.079303449441644e-06" iyy="0.0010944749373306398" iyz="2.0660250746368124e-06" izz="2.4653334854022385e-05"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/calf.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.213 0.016 0.016"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.1065" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="RL_calf_rotor">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.08862499302379111"/>
      <inertia ixx="5.939567369539403e-05" ixy="0.0" ixz="0.0" iyy="0.00011137074685131288" iyz="0.0" izz="5.939567369539403e-05"/>
    </inertial>
    <visual>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
      <material name="silver"/>
    </visual>
    <collision>
      <geometry>
        <cylinder radius="0.035" length="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RL_foot">
    <inertial>
      <mass value="0.059675373220837"/>
      <inertia ixx="9.54805971533392e-06" ixy="0.0" ixz="0.0" iyy="9.54805971533392e-06" iyz="0.0" izz="9.54805971533392e-06"/>
    </inertial>
    <visual>
      <geometry>
        <sphere radius="0.01"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="grey"/>
    </visual>
    <collision>
      <geometry>
        <sphere radius="0.02"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="camera_face">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="9.842234042469658e-06"/>
      <inertia ixx="9.842234042469656e-07" ixy="0.0" ixz="0.0" iyy="9.842234042469656e-07" iyz="0.0" izz="9.842234042469656e-07"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/depthCamera.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.001 0.001 0.001"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="camera_optical_face">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="camera_chin">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="9.842234042469658e-06"/>
      <inertia ixx="9.842234042469656e-07" ixy="0.0" ixz="0.0" iyy="9.842234042469656e-07" iyz="0.0" izz="9.842234042469656e-07"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/depthCamera.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.001 0.001 0.001"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="camera_optical_chin">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="camera_left">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="9.842234042469658e-06"/>
      <inertia ixx="9.842234042469656e-07" ixy="0.0" ixz="0.0" iyy="9.842234042469656e-07" iyz="0.0" izz="9.842234042469656e-07"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/depthCamera.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.001 0.001 0.001"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="camera_optical_left">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="camera_right">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="9.842234042469658e-06"/>
      <inertia ixx="9.842234042469656e-07" ixy="0.0" ixz="0.0" iyy="9.842234042469656e-07" iyz="0.0" izz="9.842234042469656e-07"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/depthCamera.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.001 0.001 0.001"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="camera_optical_right">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="camera_rearDown">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="9.842234042469658e-06"/>
      <inertia ixx="9.842234042469656e-07" ixy="0.0" ixz="0.0" iyy="9.842234042469656e-07" iyz="0.0" izz="9.842234042469656e-07"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/depthCamera.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.001 0.001 0.001"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="camera_optical_rearDown">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="camera_laserscan_link_left">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="camera_laserscan_link_right">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="ultraSound_left">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="9.842234042469658e-06"/>
      <inertia ixx="9.842234042469656e-07" ixy="0.0" ixz="0.0" iyy="9.842234042469656e-07" iyz="0.0" izz="9.842234042469656e-07"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/ultraSound.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="black"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.001 0.001 0.001"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="ultraSound_right">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="9.842234042469658e-06"/>
      <inertia ixx="9.842234042469656e-07" ixy="0.0" ixz="0.0" iyy="9.842234042469656e-07" iyz="0.0" izz="9.842234042469656e-07"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/ultraSound.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="black"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.001 0.001 0.001"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="ultraSound_face">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="9.842234042469658e-06"/>
      <inertia ixx="9.842234042469656e-07" ixy="0.0" ixz="0.0" iyy="9.842234042469656e-07" iyz="0.0" izz="9.842234042469656e-07"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://example-robot-data/robots/go1_description/meshes/ultraSound.dae" scale="1.0 1.0 1.0"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="black"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.001 0.001 0.001"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <joint name="floating_base" type="fixed">
    <parent link="base"/>
    <child link="trunk"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="imu_joint" type="fixed">
    <parent link="trunk"/>
    <child link="imu_link"/>
    <origin xyz="-0.01592 -0.06659 -0.00617" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="FR_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="FR_hip"/>
    <origin xyz="0.1881 -0.04675 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="23.7" velocity="30.1" lower="-0.863" upper="0.863"/>
    <dynamics damping="0.009094595669660982" friction="0.20007491908747055"/>
  </joint>
  <joint name="FR_hip_rotor_joint" type="fixed">
    <parent link="trunk"/>
    <child link="FR_hip_rotor"/>
    <origin xyz="0.11215 -0.04675 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="FR_thigh_joint" type="revolute">
    <parent link="FR_hip"/>
    <child link="FR_thigh"/>
    <origin xyz="0.0 -0.08 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="23.7" velocity="30.1" lower="-0.686" upper="4.501"/>
    <dynamics damping="0.009826986165359545" friction="0.19867891660248457"/>
  </joint>
  <joint name="FR_thigh_rotor_joint" type="fixed">
    <parent link="FR_hip"/>
    <child link="FR_thigh_rotor"/>
    <origin xyz="0.0 0.00015 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="FR_calf_joint" type="revolute">
    <parent link="FR_thigh"/>
    <child link="FR_calf"/>
    <origin xyz="0.0 0.0 -0.213" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="35.55" velocity="20.06" lower="-2.818" upper="-0.888"/>
    <dynamics damping="0.007848001035883933" friction="0.19854307448972616"/>
  </joint>
  <joint name="FR_calf_rotor_joint" type="fixed">
    <parent link="FR_thigh"/>
    <child link="FR_calf_rotor"/>
    <origin xyz="0.0 0.03235 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="FR_foot_fixed" type="fixed">
    <parent link="FR_calf"/>
    <child link="FR_foot"/>
    <origin xyz="0.0 0.0 -0.213" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="FL_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="FL_hip"/>
    <origin xyz="0.1881 0.04675 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="23.7" velocity="30.1" lower="-0.863" upper="0.863"/>
    <dynamics damping="0.010476236346413498" friction="0.1956430075636959"/>
  </joint>
  <joint name="FL_hip_rotor_joint" type="fixed">
    <parent link="trunk"/>
    <child link="FL_hip_rotor"/>
    <origin xyz="0.11215 0.04675 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="FL_thigh_joint" type="revolute">
    <parent link="FL_hip"/>
    <child link="FL_thigh"/>
    <origin xyz="0.0 0.08 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="23.7" velocity="30.1" lower="-0.686" upper="4.501"/>
    <dynamics damping="0.008958500451136657" friction="0.19966186675435998"/>
  </joint>
  <joint name="FL_thigh_rotor_joint" type="fixed">
    <parent link="FL_hip"/>
    <child link="FL_thigh_rotor"/>
    <origin xyz="0.0 -0.00015 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="FL_calf_joint" type="revolute">
    <parent link="FL_thigh"/>
    <child link="FL_calf"/>
    <origin xyz="0.0 0.0 -0.213" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="35.55" velocity="20.06" lower="-2.818" upper="-0.888"/>
    <dynamics damping="0.007515126907665913" friction="0.19826994149872315"/>
  </joint>
  <joint name="FL_calf_rotor_joint" type="fixed">
    <parent link="FL_thigh"/>
    <child link="FL_calf_rotor"/>
    <origin xyz="0.0 -0.03235 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="FL_foot_fixed" type="fixed">
    <parent link="FL_calf"/>
    <child link="FL_foot"/>
    <origin xyz="0.0 0.0 -0.213" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RR_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="RR_hip"/>
    <origin xyz="-0.1881 -0.04675 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="23.7" velocity="30.1" lower="-0.863" upper="0.863"/>
    <dynamics damping="0.010043941095369895" friction="0.1950848998460072"/>
  </joint>
  <joint name="RR_hip_rotor_joint" type="fixed">
    <parent link="trunk"/>
    <child link="RR_hip_rotor"/>
    <origin xyz="-0.11215 -0.04675 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RR_thigh_joint" type="revolute">
    <parent link="RR_hip"/>
    <child link="RR_thigh"/>
    <origin xyz="0.0 -0.08 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="23.7" velocity="30.1" lower="-0.686" upper="4.501"/>
    <dynamics damping="0.009516390362951484" friction="0.19820721814932427"/>
  </joint>
  <joint name="RR_thigh_rotor_joint" type="fixed">
    <parent link="RR_hip"/>
    <child link="RR_thigh_rotor"/>
    <origin xyz="0.0 0.00015 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RR_calf_joint" type="revolute">
    <parent link="RR_thigh"/>
    <child link="RR_calf"/>
    <origin xyz="0.0 0.0 -0.213" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="35.55" velocity="20.06" lower="-2.818" upper="-0.888"/>
    <dynamics damping="0.0076493781833115" friction="0.1967151343828236"/>
  </joint>
  <joint name="RR_calf_rotor_joint" type="fixed">
    <parent link="RR_thigh"/>
    <child link="RR_calf_rotor"/>
    <origin xyz="0.0 0.03235 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RR_foot_fixed" type="fixed">
    <parent link="RR_calf"/>
    <child link="RR_foot"/>
    <origin xyz="0.0 0.0 -0.213" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RL_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="RL_hip"/>
    <origin xyz="-0.1881 0.04675 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="23.7" velocity="30.1" lower="-0.863" upper="0.863"/>
    <dynamics damping="0.00954005249423625" friction="0.19853152854033088"/>
  </joint>
  <joint name="RL_hip_rotor_joint" type="fixed">
    <parent link="trunk"/>
    <child link="RL_hip_rotor"/>
    <origin xyz="-0.11215 0.04675 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RL_thigh_joint" type="revolute">
    <parent link="RL_hip"/>
    <child link="RL_thigh"/>
    <origin xyz="0.0 0.08 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="23.7" velocity="30.1" lower="-0.686" upper="4.501"/>
    <dynamics damping="0.010055778917645633" friction="0.19849241296087722"/>
  </joint>
  <joint name="RL_thigh_rotor_joint" type="fixed">
    <parent link="RL_hip"/>
    <child link="RL_thigh_rotor"/>
    <origin xyz="0.0 -0.00015 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RL_calf_joint" type="revolute">
    <parent link="RL_thigh"/>
    <child link="RL_calf"/>
    <origin xyz="0.0 0.0 -0.213" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="35.55" velocity="20.06" lower="-2.818" upper="-0.888"/>
    <dynamics damping="0.007939891135031529" friction="0.19733871238157835"/>
  </joint>
  <joint name="RL_calf_rotor_joint" type="fixed">
    <parent link="RL_thigh"/>
    <child link="RL_calf_rotor"/>
    <origin xyz="0.0 -0.03235 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="RL_foot_fixed" type="fixed">
    <parent link="RL_calf"/>
    <child link="RL_foot"/>
    <origin xyz="0.0 0.0 -0.213" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="camera_joint_face" type="fixed">
    <parent link="trunk"/>
    <child link="camera_face"/>
    <origin xyz="0.2785 0.0125 0.0167" rpy="3.141592653589793 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="camera_optical_joint_face" type="fixed">
    <parent link="camera_face"/>
    <child link="camera_optical_face"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 -0.0 -1.5707963267948966"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="camera_joint_chin" type="fixed">
    <parent link="trunk"/>
    <child link="camera_chin"/>
    <origin xyz="0.2522 0.0125 -0.0436" rpy="3.141592653589793 1.5707963267948966 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="camera_optical_joint_chin" type="fixed">
    <parent link="camera_chin"/>
    <child link="camera_optical_chin"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 -0.0 -1.5707963267948966"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="camera_joint_left" type="fixed">
    <parent link="trunk"/>
    <child link="camera_left"/>
    <origin xyz="-0.066 0.082 -0.0176" rpy="3.141592653589793 0.2618 1.5707963267948966"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="camera_optical_joint_left" type="fixed">
    <parent link="camera_left"/>
    <child link="camera_optical_left"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 -0.0 -1.5707963267948966"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="camera_joint_right" type="fixed">
    <parent link="trunk"/>
    <child link="camera_right"/>
    <origin xyz="-0.041 -0.082 -0.0176" rpy="3.141592653589793 0.2618 -1.5707963267948966"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="camera_optical_joint_right" type="fixed">
    <parent link="camera_right"/>
    <child link="camera_optical_right"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 -0.0 -1.5707963267948966"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="camera_joint_rearDown" type="fixed">
    <parent link="trunk"/>
    <child link="camera_rearDown"/>
    <origin xyz="-0.0825 0.0125 -0.04365" rpy="3.141592653589793 1.5707963267948966 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="camera_optical_joint_rearDown" type="fixed">
    <parent link="camera_rearDown"/>
    <child link="camera_optical_rearDown"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 -0.0 -1.5707963267948966"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="camera_laserscan_joint_left" type="fixed">
    <parent link="camera_left"/>
    <child link="camera_laserscan_link_left"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.2618 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="camera_laserscan_joint_right" type="fixed">
    <parent link="camera_right"/>
    <child link="camera_laserscan_link_right"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.2618 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="ultraSound_joint_left" type="fixed">
    <parent link="trunk"/>
    <child link="ultraSound_left"/>
    <origin xyz="-0.0535 0.0826 0.00868" rpy="0.0 0.2618 1.5707963267948966"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="ultraSound_joint_right" type="fixed">
    <parent link="trunk"/>
    <child link="ultraSound_right"/>
    <origin xyz="-0.0535 -0.0826 0.00868" rpy="0.0 0.2618 -1.5707963267948966"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="ultraSound_joint_face" type="fixed">
    <parent link="trunk"/>
    <child link="ultraSound_face"/>
    <origin xyz="0.2747 0.0 -0.0088" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <material name="grey">
    <color rgba="0.2 0.2 0.2 1.0"/>
  </material>
  <material name="silver">
    <color rgba="0.698 0.7529 0.8392 1.0"/>
  </material>
  <material name="black">
    <color rgba="0.0 0.0 0.0 1.0"/>
  </material>
</robot>
