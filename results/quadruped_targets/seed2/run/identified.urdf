<?xml version='1.0' encoding='UTF-8'?>
<robot name="solo">
  <link name="base_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="1.1077455550871809"/>
      <inertia ixx="0.005519633763961057" ixy="0.0" ixz="0.0" iyy="0.018489676955761983" iyz="0.0" izz="0.023622384749667817"/>
    </inertial>
  </link>
  <link name="FL_SHOULDER">
    <inertial>
      <origin xyz="-0.078707 0.01 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.14348523136673996"/>
      <inertia ixx="2.9211247300144957e-05" ixy="4.512094449040248e-05" ixz="0.0" iyy="0.00039791630622846273" iyz="0.0" izz="0.0003970855630843448"/>
    </inertial>
  </link>
  <link name="FL_UPPER_LEG">
    <inertial>
      <origin xyz="1.377e-05 0.01935853 -0.078707" rpy="0.0 -0.0 0.0"/>
      <mass value="0.14000479764965332"/>
      <inertia ixx="0.000387453700842058" ixy="0.0" ixz="0.0" iyy="0.0003882642931565645" iyz="4.402647326813567e-05" izz="2.8502687896134073e-05"/>
    </inertial>
  </link>
  <link name="FL_LOWER_LEG">
    <inertial>
      <origin xyz="0.0 0.00787644 -0.08928215" rpy="0.0 -0.0 0.0"/>
      <mass value="0.03034333705018446"/>
      <inertia ixx="0.00011884305076494044" ixy="0.0" ixz="0.0" iyy="0.00011889246986455992" iyz="3.014565076788659e-06" izz="2.1349051035618044e-06"/>
    </inertial>
  </link>
  <link name="FL_FOOT">
    <inertial>
      <origin xyz="0.0 0.0 0.00035767" rpy="0.0 -0.0 0.0"/>
      <mass value="0.00685547680213467"/>
      <inertia ixx="5.633777356621429e-07" ixy="0.0" ixz="0.0" iyy="8.302408736073684e-07" iyz="0.0" izz="5.238424559665539e-07"/>
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.0175"/>
      </geometry>
    </collision>
  </link>
  <link name="FR_SHOULDER">
    <inertial>
      <origin xyz="-0.078707 -0.01 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.1453299040553613"/>
      <inertia ixx="2.958679250143061e-05" ixy="-4.5701027703102645e-05" ixz="0.0" iyy="0.00040303199190192836" iyz="0.0" izz="0.0004021905685702077"/>
    </inertial>
  </link>
  <link name="FR_UPPER_LEG">
    <inertial>
      <origin xyz="-1.377e-05 -0.01935853 -0.078707" rpy="0.0 -0.0 0.0"/>
      <mass value="0.14227626082264444"/>
      <inertia ixx="0.0003937398197999538" ixy="0.0" ixz="0.0" iyy="0.00039456356331085945" iyz="-4.4740766737674465e-05" izz="2.8965120662540697e-05"/>
    </inertial>
  </link>
  <link name="FR_LOWER_LEG">
    <inertial>
      <origin xyz="0.0 -0.00787644 -0.08928215" rpy="0.0 -0.0 0.0"/>
      <mass value="0.030320304362419365"/>
      <inertia ixx="0.0001187528406843289" ixy="0.0" ixz="0.0" iyy="0.00011880222227143983" iyz="-3.0122768137658283e-06" izz="2.1332845631915374e-06"/>
    </inertial>
  </link>
  <link name="FR_FOOT">
    <inertial>
      <origin xyz="0.0 0.0 0.00035767" rpy="0.0 -0.0 0.0"/>
      <mass value="0.006850273021930692"/>
      <inertia ixx="5.629500930644335e-07" ixy="0.0" ixz="0.0" iyy="8.296106634633756e-07" iyz="0.0" izz="5.234448233757013e-07"/>
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.0175"/>
      </geometry>
    </collision>
  </link>
  <link name="HL_SHOULDER">
    <inertial>
      <origin xyz="0.078707 0.01 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.1474856888022471"/>
      <inertia ixx="3.0025675031481427e-05" ixy="4.637894446827042e-05" ixz="0.0" iyy="0.0004090104601758646" iyz="0.0" izz="0.0004081565553965301"/>
    </inertial>
  </link>
  <link name="HL_UPPER_LEG">
    <inertial>
      <origin xyz="1.377e-05 0.01935853 -0.078707" rpy="0.0 -0.0 0.0"/>
      <mass value="0.14005580712427967"/>
      <inertia ixx="0.00038759486607391994" ixy="0.0" ixz="0.0" iyy="0.00038840575372036355" iyz="4.404251391323327e-05" izz="2.851307259122616e-05"/>
    </inertial>
  </link>
  <link name="HL_LOWER_LEG">
    <inertial>
      <origin xyz="0.0 0.00787644 -0.08928215" rpy="0.0 -0.0 0.0"/>
      <mass value="0.030941689563764967"/>
      <inertia ixx="0.00012118656486258798" ixy="0.0" ixz="0.0" iyy="0.00012123695847738446" iyz="3.0740105025856067e-06" izz="2.1770041592081673e-06"/>
    </inertial>
  </link>
  <link name="HL_FOOT">
    <inertial>
      <origin xyz="0.0 0.0 0.00035767" rpy="0.0 -0.0 0.0"/>
      <mass value="0.006990662716906204"/>
      <inertia ixx="5.744872086799331e-07" ixy="0.0" ixz="0.0" iyy="8.466127285809539e-07" iyz="0.0" izz="5.341723168427448e-07"/>
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.0175"/>
      </geometry>
    </collision>
  </link>
  <link name="HR_SHOULDER">
    <inertial>
      <origin xyz="0.078707 -0.01 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.14569462830290764"/>
      <inertia ixx="2.9661044395440553e-05" ixy="-4.581572036081443e-05" ixz="0.0" iyy="0.000404043452970034" iyz="0.0" izz="0.0004031999179773065"/>
    </inertial>
  </link>
  <link name="HR_UPPER_LEG">
    <inertial>
      <origin xyz="-1.377e-05 -0.01935853 -0.078707" rpy="0.0 -0.0 0.0"/>
      <mass value="0.13908608720742296"/>
      <inertia ixx="0.0003849112325351137" ixy="0.0" ixz="0.0" iyy="0.0003857165057488734" iyz="-4.3737571877575986e-05" izz="2.831565346987578e-05"/>
    </inertial>
  </link>
  <link name="HR_LOWER_LEG">
    <inertial>
      <origin xyz="0.0 -0.00787644 -0.08928215" rpy="0.0 -0.0 0.0"/>
      <mass value="0.03065579436444543"/>
      <inertia ixx="0.00012006682455090139" ixy="0.0" ixz="0.0" iyy="0.0001201167525384891" iyz="-3.0456072428497108e-06" izz="2.1568890637886477e-06"/>
    </inertial>
  </link>
  <link name="HR_FOOT">
    <inertial>
      <origin xyz="0.0 0.0 0.00035767" rpy="0.0 -0.0 0.0"/>
      <mass value="0.006926070351750874"/>
      <inertia ixx="5.691790584997821e-07" ixy="0.0" ixz="0.0" iyy="8.38790191473363e-07" iyz="0.0" izz="5.292366684296219e-07"/>
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.0175"/>
      </geometry>
    </collision>
  </link>
  <joint name="FL_HAA" type="revolute">
    <parent link="base_link"/>
    <child link="FL_SHOULDER"/>
    <origin xyz="0.1946 0.0875 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="FL_HFE" type="revolute">
    <parent link="FL_SHOULDER"/>
    <child link="FL_UPPER_LEG"/>
    <origin xyz="0.0 0.014 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="FL_KFE" type="revolute">
    <parent link="FL_UPPER_LEG"/>
    <child link="FL_LOWER_LEG"/>
    <origin xyz="0.0 0.03745 -0.16" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="FL_ANKLE" type="fixed">
    <parent link="FL_LOWER_LEG"/>
    <child link="FL_FOOT"/>
    <origin xyz="0.0 0.008 -0.16" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="FR_HAA" type="revolute">
    <parent link="base_link"/>
    <child link="FR_SHOULDER"/>
    <origin xyz="0.1946 -0.0875 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="FR_HFE" type="revolute">
    <parent link="FR_SHOULDER"/>
    <child link="FR_UPPER_LEG"/>
    <origin xyz="0.0 -0.014 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="FR_KFE" type="revolute">
    <parent link="FR_UPPER_LEG"/>
    <child link="FR_LOWER_LEG"/>
    <origin xyz="0.0 -0.03745 -0.16" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="FR_ANKLE" type="fixed">
    <parent link="FR_LOWER_LEG"/>
    <child link="FR_FOOT"/>
    <origin xyz="0.0 -0.008 -0.16" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="HL_HAA" type="revolute">
    <parent link="base_link"/>
    <child link="HL_SHOULDER"/>
    <origin xyz="-0.1946 0.0875 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="HL_HFE" type="revolute">
    <parent link="HL_SHOULDER"/>
    <child link="HL_UPPER_LEG"/>
    <origin xyz="0.0 0.014 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="HL_KFE" type="revolute">
    <parent link="HL_UPPER_LEG"/>
    <child link="HL_LOWER_LEG"/>
    <origin xyz="0.0 0.03745 -0.16" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="HL_ANKLE" type="fixed">
    <parent link="HL_LOWER_LEG"/>
    <child link="HL_FOOT"/>
    <origin xyz="0.0 0.008 -0.16" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="HR_HAA" type="revolute">
    <parent link="base_link"/>
    <child link="HR_SHOULDER"/>
    <origin xyz="-0.1946 -0.0875 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="HR_HFE" type="revolute">
    <parent link="HR_SHOULDER"/>
    <child link="HR_UPPER_LEG"/>
    <origin xyz="0.0 -0.014 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="HR_KFE" type="revolute">
    <parent link="HR_UPPER_LEG"/>
    <child link="HR_LOWER_LEG"/>
    <origin xyz="0.0 -0.03745 -0.16" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="HR_ANKLE" type="fixed">
    <parent link="HR_LOWER_LEG"/>
    <child link="HR_FOOT"/>
    <origin xyz="0.0 -0.008 -0.16" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="1000.0" velocity="1000.0" lower="-10.0" upper="10.0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
</robot>
