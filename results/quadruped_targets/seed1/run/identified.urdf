<?xml version='1.0' encoding='UTF-8'?>
<robot name="solo">
  <link name="base_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="1.081358210307352"/>
      <inertia ixx="0.005388151873991693" ixy="0.0" ixz="0.0" iyy="0.018049238735577972" iyz="0.0" izz="0.023059681511502082"/>
    </inertial>
  </link>
  <link name="FL_SHOULDER">
    <inertial>
      <origin xyz="-0.078707 0.01 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.15257413934879502"/>
      <inertia ixx="3.1061600372883664e-05" ixy="4.797907914740066e-05" ixz="0.0" iyy="0.00042312185984133495" iyz="0.0" izz="0.0004222384942222648"/>
    </inertial>
  </link>
  <link name="FL_UPPER_LEG">
    <inertial>
      <origin xyz="1.377e-05 0.01935853 -0.078707" rpy="0.0 -0.0 0.0"/>
      <mass value="0.1400780778165285"/>
      <inertia ixx="0.0003876564986913515" ixy="0.0" ixz="0.0" iyy="0.000388467515279462" iyz="4.404951724492916e-05" izz="2.851760654006974e-05"/>
    </inertial>
  </link>
  <link name="FL_LOWER_LEG">
    <inertial>
      <origin xyz="0.0 0.00787644 -0.08928215" rpy="0.0 -0.0 0.0"/>
      <mass value="0.030339261109913095"/>
      <inertia ixx="0.0001188270868920222" ixy="0.0" ixz="0.0" iyy="0.00011887649935330466" iyz="3.0141601382291062e-06" izz="2.1346183274015965e-06"/>
    </inertial>
  </link>
  <link name="FL_FOOT">
    <inertial>
      <origin xyz="0.0 0.0 0.00035767" rpy="0.0 -0.0 0.0"/>
      <mass value="0.006854555924054221"/>
      <inertia ixx="5.633020586198658e-07" ixy="0.0" ixz="0.0" iyy="8.301293495450653e-07" iyz="0.0" izz="5.237720895939102e-07"/>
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
      <mass value="0.15066903847749819"/>
      <inertia ixx="3.067375298153135e-05" ixy="-4.737999344468682e-05" ixz="0.0" iyy="0.000417838593441872" iyz="0.0" izz="0.00041696625787427554"/>
    </inertial>
  </link>
  <link name="FR_UPPER_LEG">
    <inertial>
      <origin xyz="-1.377e-05 -0.01935853 -0.078707" rpy="0.0 -0.0 0.0"/>
      <mass value="0.14028166875013615"/>
      <inertia ixx="0.00038821992267401784" ixy="0.0" ixz="0.0" iyy="0.00038903211800206335" iyz="-4.41135392709353e-05" izz="2.8559054325692218e-05"/>
    </inertial>
  </link>
  <link name="FR_LOWER_LEG">
    <inertial>
      <origin xyz="0.0 -0.00787644 -0.08928215" rpy="0.0 -0.0 0.0"/>
      <mass value="0.03088774005894654"/>
      <inertia ixx="0.00012097526563306435" ixy="0.0" ixz="0.0" iyy="0.00012102557138224642" iyz="-3.0686507001068382e-06" izz="2.1732083646658264e-06"/>
    </inertial>
  </link>
  <link name="FR_FOOT">
    <inertial>
      <origin xyz="0.0 0.0 0.00035767" rpy="0.0 -0.0 0.0"/>
      <mass value="0.006978473893437061"/>
      <inertia ixx="5.734855406757043e-07" ixy="0.0" ixz="0.0" iyy="8.451365862589326e-07" iyz="0.0" izz="5.332409413300408e-07"/>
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
      <mass value="0.14808620749038487"/>
      <inertia ixx="3.0147930818648225e-05" ixy="4.656778599666199e-05" ixz="0.0" iyy="0.0004106758314195028" iyz="0.0" izz="0.0004098184497890782"/>
    </inertial>
  </link>
  <link name="HL_UPPER_LEG">
    <inertial>
      <origin xyz="1.377e-05 0.01935853 -0.078707" rpy="0.0 -0.0 0.0"/>
      <mass value="0.13952997700640957"/>
      <inertia ixx="0.00038613966719071584" ixy="0.0" ixz="0.0" iyy="0.00038694751041397227" iyz="4.387715925384566e-05" izz="2.8406022175900082e-05"/>
    </inertial>
  </link>
  <link name="HL_LOWER_LEG">
    <inertial>
      <origin xyz="0.0 0.00787644 -0.08928215" rpy="0.0 -0.0 0.0"/>
      <mass value="0.030996593803033292"/>
      <inertia ixx="0.00012140160341565762" ixy="0.0" ixz="0.0" iyy="0.00012145208645101012" iyz="3.079465156501628e-06" izz="2.1808671272273826e-06"/>
    </inertial>
  </link>
  <link name="HL_FOOT">
    <inertial>
      <origin xyz="0.0 0.0 0.00035767" rpy="0.0 -0.0 0.0"/>
      <mass value="0.00700306724373924"/>
      <inertia ixx="5.755066030183371e-07" ixy="0.0" ixz="0.0" iyy="8.481149939217598e-07" iyz="0.0" izz="5.351201747363485e-07"/>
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
      <mass value="0.15266143153998094"/>
      <inertia ixx="3.1079371635889724e-05" ixy="-4.800652940186538e-05" ixz="0.0" iyy="0.0004233639404091288" iyz="0.0" izz="0.00042248006939038323"/>
    </inertial>
  </link>
  <link name="HR_UPPER_LEG">
    <inertial>
      <origin xyz="-1.377e-05 -0.01935853 -0.078707" rpy="0.0 -0.0 0.0"/>
      <mass value="0.1398135859743792"/>
      <inertia ixx="0.00038692453561005964" ixy="0.0" ixz="0.0" iyy="0.00038773402085740113" iyz="-4.3966344073627085e-05" izz="2.8463760325122735e-05"/>
    </inertial>
  </link>
  <link name="HR_LOWER_LEG">
    <inertial>
      <origin xyz="0.0 -0.00787644 -0.08928215" rpy="0.0 -0.0 0.0"/>
      <mass value="0.030860785264501117"/>
      <inertia ixx="0.0001208696941858851" ixy="0.0" ixz="0.0" iyy="0.0001209199560347648" iyz="-3.0659727816612572e-06" izz="2.1713118716027265e-06"/>
    </inertial>
  </link>
  <link name="HR_FOOT">
    <inertial>
      <origin xyz="0.0 0.0 0.00035767" rpy="0.0 -0.0 0.0"/>
      <mass value="0.006972383990809633"/>
      <inertia ixx="5.729850772284972e-07" ixy="0.0" ixz="0.0" iyy="8.44399061178838e-07" iyz="0.0" izz="5.327755981247431e-07"/>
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
