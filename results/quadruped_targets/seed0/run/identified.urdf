<?xml version='1.0' encoding='UTF-8'?>
<robot name="solo">
  <link name="base_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="1.107537223963079"/>
      <inertia ixx="0.0055185956993067725" ixy="0.0" ixz="0.0" iyy="0.018486199645321166" iyz="0.0" izz="0.02361794214283788"/>
    </inertial>
  </link>
  <link name="FL_SHOULDER">
    <inertial>
      <origin xyz="-0.078707 0.01 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.1498467932879192"/>
      <inertia ixx="3.0506357303625268e-05" ixy="4.71214269064926e-05" ixz="0.0" iyy="0.000415558325531824" iyz="0.0" izz="0.0004146907505555965"/>
    </inertial>
  </link>
  <link name="FL_UPPER_LEG">
    <inertial>
      <origin xyz="1.377e-05 0.01935853 -0.078707" rpy="0.0 -0.0 0.0"/>
      <mass value="0.14059555514173352"/>
      <inertia ixx="0.00038908858179220534" ixy="0.0" ixz="0.0" iyy="0.0003899025944429493" iyz="4.421224525145088e-05" izz="2.8622956463367043e-05"/>
    </inertial>
  </link>
  <link name="FL_LOWER_LEG">
    <inertial>
      <origin xyz="0.0 0.00787644 -0.08928215" rpy="0.0 -0.0 0.0"/>
      <mass value="0.03079677071366248"/>
      <inertia ixx="0.00012061897408537577" ixy="0.0" ixz="0.0" iyy="0.0001206691316760633" iyz="3.059613031939422e-06" izz="2.166807917701361e-06"/>
    </inertial>
  </link>
  <link name="FL_FOOT">
    <inertial>
      <origin xyz="0.0 0.0 0.00035767" rpy="0.0 -0.0 0.0"/>
      <mass value="0.006957921169283196"/>
      <inertia ixx="5.717965338378593e-07" ixy="0.0" ixz="0.0" iyy="8.426475235505293e-07" iyz="0.0" izz="5.31670461287834e-07"/>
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
      <mass value="0.14780580299799448"/>
      <inertia ixx="3.0090845048264293e-05" ixy="-4.6479608869193955e-05" ixz="0.0" iyy="0.0004098982076961479" iyz="0.0" izz="0.00040904244953670645"/>
    </inertial>
  </link>
  <link name="FR_UPPER_LEG">
    <inertial>
      <origin xyz="-1.377e-05 -0.01935853 -0.078707" rpy="0.0 -0.0 0.0"/>
      <mass value="0.14107089657083816"/>
      <inertia ixx="0.00039040405668279454" ixy="0.0" ixz="0.0" iyy="0.00039122082144000674" iyz="-4.4361723034162874e-05" izz="2.8719728207088102e-05"/>
    </inertial>
  </link>
  <link name="FR_LOWER_LEG">
    <inertial>
      <origin xyz="0.0 -0.00787644 -0.08928215" rpy="0.0 -0.0 0.0"/>
      <mass value="0.031108366891345957"/>
      <inertia ixx="0.0001218393751342569" ixy="0.0" ixz="0.0" iyy="0.00012189004021041052" iyz="-3.090569645371619e-06" izz="2.18873128983695e-06"/>
    </inertial>
  </link>
  <link name="FR_FOOT">
    <inertial>
      <origin xyz="0.0 0.0 0.00035767" rpy="0.0 -0.0 0.0"/>
      <mass value="0.007028320162123369"/>
      <inertia ixx="5.775818681514175e-07" ixy="0.0" ixz="0.0" iyy="8.511732793810361e-07" iyz="0.0" izz="5.370498072285109e-07"/>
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
      <mass value="0.14872473988230434"/>
      <inertia ixx="3.027792557442792e-05" ixy="4.676858146764313e-05" ixz="0.0" iyy="0.00041244662307784704" iyz="0.0" izz="0.00041158554450661656"/>
    </inertial>
  </link>
  <link name="HL_UPPER_LEG">
    <inertial>
      <origin xyz="1.377e-05 0.01935853 -0.078707" rpy="0.0 -0.0 0.0"/>
      <mass value="0.14129490833730798"/>
      <inertia ixx="0.00039102399392357463" ixy="0.0" ixz="0.0" iyy="0.00039184205565217145" iyz="4.4432166677622236e-05" izz="2.8765333340425954e-05"/>
    </inertial>
  </link>
  <link name="HL_LOWER_LEG">
    <inertial>
      <origin xyz="0.0 0.00787644 -0.08928215" rpy="0.0 -0.0 0.0"/>
      <mass value="0.03115194729296354"/>
      <inertia ixx="0.00012201006261906547" ixy="0.0" ixz="0.0" iyy="0.00012206079867304878" iyz="3.0948992929819502e-06" izz="2.1917975320790204e-06"/>
    </inertial>
  </link>
  <link name="HL_FOOT">
    <inertial>
      <origin xyz="0.0 0.0 0.00035767" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0070381662918296345"/>
      <inertia ixx="5.783910154097416e-07" ixy="0.0" ixz="0.0" iyy="8.523657069196191e-07" iyz="0.0" izz="5.37802172223093e-07"/>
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
      <mass value="0.15158551985422566"/>
      <inertia ixx="3.086033360649572e-05" ixy="-4.7668193874319287e-05" ixz="0.0" iyy="0.0004203801991575325" iyz="0.0" izz="0.0004195025573949139"/>
    </inertial>
  </link>
  <link name="HR_UPPER_LEG">
    <inertial>
      <origin xyz="-1.377e-05 -0.01935853 -0.078707" rpy="0.0 -0.0 0.0"/>
      <mass value="0.14055014997412615"/>
      <inertia ixx="0.00038896292609667083" ixy="0.0" ixz="0.0" iyy="0.00038977667586299566" iyz="-4.419796695933903e-05" izz="2.8613712713560527e-05"/>
    </inertial>
  </link>
  <link name="HR_LOWER_LEG">
    <inertial>
      <origin xyz="0.0 -0.00787644 -0.08928215" rpy="0.0 -0.0 0.0"/>
      <mass value="0.031508428346690744"/>
      <inertia ixx="0.000123406260271775" ixy="0.0" ixz="0.0" iyy="0.00012345757691360458" iyz="-3.1303151516044058e-06" izz="2.2168789270378745e-06"/>
    </inertial>
  </link>
  <link name="HR_FOOT">
    <inertial>
      <origin xyz="0.0 0.0 0.00035767" rpy="0.0 -0.0 0.0"/>
      <mass value="0.007118706134569591"/>
      <inertia ixx="5.850097168572168e-07" ixy="0.0" ixz="0.0" iyy="8.621195827369511e-07" iyz="0.0" izz="5.439564033935525e-07"/>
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
