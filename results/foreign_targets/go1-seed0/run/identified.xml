<mujoco model="go1">
  <compiler angle="radian" boundmass="1e-09" boundinertia="1e-12" inertiafromgeom="false"/>

  <worldbody>
    <body name="base">
      <inertial pos="0 0 0" quat="0.820473 0.339851 -0.17592 0.424708" mass="9.84223e-07" diaginertia="9.84224e-07 9.84224e-07 9.84224e-07"/>
      <joint name="root_joint" type="free"/>
      <body name="trunk">
        <inertial pos="0.0223 0.002 -0.0005" quat="-0.00342089 0.705204 0.000106706 0.708996" mass="5.1219" diaginertia="0.070526 0.0620164 0.0165449"/>
        <body name="imu_link" pos="-0.01592 -0.06659 -0.00617">
          <inertial pos="0 0 0" mass="0.000984223" diaginertia="9.84223e-05 9.84223e-05 9.84223e-05"/>
        </body>
        <body name="FR_hip" pos="0.1881 -0.04675 0">
          <inertial pos="-0.005657 0.008752 -0.000102" quat="0.50601 0.51272 0.497199 0.483596" mass="0.594094" diaginertia="0.000622766 0.000402689 0.000335317"/>
          <joint name="FR_hip_joint" solreflimit="0.0203089 0.973509" range="-0.863 0.863" actuatorfrcrange="-23.7 23.7" armature="2.27644e-05" damping="0.0090946" frictionloss="0.200075" axis="1 0 0" limited="true" actuatorfrclimited="false"/>
          <body name="FR_thigh" pos="0 -0.08 0">
            <inertial pos="-0.003342 0.018054 -0.033451" quat="0.638086 -0.024661 0.075943 0.765814" mass="0.918199" diaginertia="0.00456674 0.00443175 0.000640339"/>
            <joint name="FR_thigh_joint" solreflimit="0.0203089 0.973509" range="-0.686 4.501" actuatorfrcrange="-23.7 23.7" armature="2.56224e-05" damping="0.00982699" frictionloss="0.198679" axis="0 1 0" limited="true" actuatorfrclimited="false"/>
            <body name="FR_calf" pos="0 0 -0.213">
              <inertial pos="0.006197 0.001408 -0.116695" quat="0.699692 -0.00171355 -0.00303075 0.714436" mass="0.134904" diaginertia="0.00109268 0.00108116 2.45614e-05"/>
              <joint name="FR_calf_joint" solreflimit="0.0203089 0.973509" range="-2.818 -0.888" actuatorfrcrange="-35.55 35.55" armature="3.37799e-05" damping="0.007848" frictionloss="0.198543" axis="0 1 0" limited="true" actuatorfrclimited="false"/>
              <body name="FR_foot" pos="0 0 -0.213">
                <inertial pos="0 0 0" mass="0.0595771" diaginertia="9.53233e-06 9.53233e-06 9.53233e-06"/>
                <geom size="0.0100011" conaffinity="0" friction="1.0019" solref="0.0199852 0.999625" rgba="0.2 0.2 0.2 1"/>
              </body>
            </body>
            <body name="FR_calf_rotor" pos="0 0.03235 0">
              <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.0888258" diaginertia="0.000111623 5.95302e-05 5.95302e-05"/>
            </body>
          </body>
          <body name="FR_thigh_rotor" pos="0 0.00015 0">
            <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.0894659" diaginertia="0.000112427 5.99592e-05 5.99592e-05"/>
          </body>
        </body>
        <body name="FR_hip_rotor" pos="0.11215 -0.04675 0">
          <inertial pos="0 0 0" mass="0.0875959" diaginertia="0.000110078 5.8706e-05 5.8706e-05"/>
        </body>
        <body name="FL_hip" pos="0.1881 0.04675 0">
          <inertial pos="-0.005657 -0.008752 -0.000102" quat="0.483596 0.497199 0.51272 0.50601" mass="0.59431" diaginertia="0.000622993 0.000402835 0.000335439"/>
          <joint name="FL_hip_joint" solreflimit="0.0203089 0.973509" range="-0.863 0.863" actuatorfrcrange="-23.7 23.7" armature="1.93714e-05" damping="0.0104762" frictionloss="0.195643" axis="1 0 0" limited="true" actuatorfrclimited="false"/>
          <body name="FL_thigh" pos="0 0.08 0">
            <inertial pos="-0.003342 -0.018054 -0.033451" quat="0.765814 0.075943 -0.024661 0.638086" mass="0.919051" diaginertia="0.00457098 0.00443587 0.000640934"/>
            <joint name="FL_thigh_joint" solreflimit="0.0203089 0.973509" range="-0.686 4.501" actuatorfrcrange="-23.7 23.7" armature="2.49375e-05" damping="0.0089585" frictionloss="0.199662" axis="0 1 0" limited="true" actuatorfrclimited="false"/>
            <body name="FL_calf" pos="0 0 -0.213">
              <inertial pos="0.006197 0.001408 -0.116695" quat="0.699692 -0.00171355 -0.00303075 0.714436" mass="0.135134" diaginertia="0.00109454 0.001083 2.46034e-05"/>
              <joint name="FL_calf_joint" solreflimit="0.0203089 0.973509" range="-2.818 -0.888" actuatorfrcrange="-35.55 35.55" armature="3.13263e-05" damping="0.00751513" frictionloss="0.19827" axis="0 1 0" limited="true" actuatorfrclimited="false"/>
              <body name="FL_foot" pos="0 0 -0.213">
                <inertial pos="0 0 0" mass="0.0596787" diaginertia="9.54859e-06 9.54859e-06 9.54859e-06"/>
                <geom size="0.00999613" conaffinity="0" friction="1.0019" solref="0.0199852 0.999625" rgba="0.2 0.2 0.2 1"/>
              </body>
            </body>
            <body name="FL_calf_rotor" pos="0 -0.03235 0">
              <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.0889082" diaginertia="0.000111727 5.95855e-05 5.95855e-05"/>
            </body>
          </body>
          <body name="FL_thigh_rotor" pos="0 -0.00015 0">
            <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.0894985" diaginertia="0.000112468 5.99811e-05 5.99811e-05"/>
          </body>
        </body>
        <body name="FL_hip_rotor" pos="0.11215 0.04675 0">
          <inertial pos="0 0 0" mass="0.0875959" diaginertia="0.000110078 5.8706e-05 5.8706e-05"/>
        </body>
        <body name="RR_hip" pos="-0.1881 -0.04675 0">
          <inertial pos="0.005657 0.008752 -0.000102" quat="0.497199 0.483596 0.50601 0.51272" mass="0.596726" diaginertia="0.000625526 0.000404473 0.000336802"/>
          <joint name="RR_hip_joint" solreflimit="0.0203089 0.973509" range="-0.863 0.863" actuatorfrcrange="-23.7 23.7" armature="2.23842e-05" damping="0.0100439" frictionloss="0.195085" axis="1 0 0" limited="true" actuatorfrclimited="false"/>
          <body name="RR_thigh" pos="0 -0.08 0">
            <inertial pos="-0.003342 0.018054 -0.033451" quat="0.638086 -0.024661 0.075943 0.765814" mass="0.916281" diaginertia="0.0045572 0.0044225 0.000639002"/>
            <joint name="RR_thigh_joint" solreflimit="0.0203089 0.973509" range="-0.686 4.501" actuatorfrcrange="-23.7 23.7" armature="2.81467e-05" damping="0.00951639" frictionloss="0.198207" axis="0 1 0" limited="true" actuatorfrclimited="false"/>
            <body name="RR_calf" pos="0 0 -0.213">
              <inertial pos="0.006197 0.001408 -0.116695" quat="0.699692 -0.00171355 -0.00303075 0.714436" mass="0.135257" diaginertia="0.00109554 0.00108399 2.46257e-05"/>
              <joint name="RR_calf_joint" solreflimit="0.0203089 0.973509" range="-2.818 -0.888" actuatorfrcrange="-35.55 35.55" armature="3.1521e-05" damping="0.00764938" frictionloss="0.196715" axis="0 1 0" limited="true" actuatorfrclimited="false"/>
              <body name="RR_foot" pos="0 0 -0.213">
                <inertial pos="0 0 0" mass="0.059733" diaginertia="9.55728e-06 9.55728e-06 9.55728e-06"/>
                <geom size="0.00998791" conaffinity="0" friction="1.0019" solref="0.0199852 0.999625" rgba="0.2 0.2 0.2 1"/>
              </body>
            </body>
            <body name="RR_calf_rotor" pos="0 0.03235 0">
              <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.0886403" diaginertia="0.00011139 5.94059e-05 5.94059e-05"/>
            </body>
          </body>
          <body name="RR_thigh_rotor" pos="0 0.00015 0">
            <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.0898623" diaginertia="0.000112926 6.02249e-05 6.02249e-05"/>
          </body>
        </body>
        <body name="RR_hip_rotor" pos="-0.11215 -0.04675 0">
          <inertial pos="0 0 0" mass="0.0875959" diaginertia="0.000110078 5.8706e-05 5.8706e-05"/>
        </body>
        <body name="RL_hip" pos="-0.1881 0.04675 0">
          <inertial pos="0.005657 -0.008752 -0.000102" quat="0.51272 0.50601 0.483596 0.497199" mass="0.596006" diaginertia="0.000624771 0.000403985 0.000336396"/>
          <joint name="RL_hip_joint" solreflimit="0.0203089 0.973509" range="-0.863 0.863" actuatorfrcrange="-23.7 23.7" armature="2.28614e-05" damping="0.00954005" frictionloss="0.198532" axis="1 0 0" limited="true" actuatorfrclimited="false"/>
          <body name="RL_thigh" pos="0 0.08 0">
            <inertial pos="-0.003342 -0.018054 -0.033451" quat="0.765814 0.075943 -0.024661 0.638086" mass="0.916124" diaginertia="0.00455642 0.00442174 0.000638892"/>
            <joint name="RL_thigh_joint" solreflimit="0.0203089 0.973509" range="-0.686 4.501" actuatorfrcrange="-23.7 23.7" armature="2.43777e-05" damping="0.0100558" frictionloss="0.198492" axis="0 1 0" limited="true" actuatorfrclimited="false"/>
            <body name="RL_calf" pos="0 0 -0.213">
              <inertial pos="0.006197 0.001408 -0.116695" quat="0.699692 -0.00171355 -0.00303075 0.714436" mass="0.135127" diaginertia="0.00109448 0.00108294 2.4602e-05"/>
              <joint name="RL_calf_joint" solreflimit="0.0203089 0.973509" range="-2.818 -0.888" actuatorfrcrange="-35.55 35.55" armature="3.02078e-05" damping="0.00793989" frictionloss="0.197339" axis="0 1 0" limited="true" actuatorfrclimited="false"/>
              <body name="RL_foot" pos="0 0 -0.213">
                <inertial pos="0 0 0" mass="0.0596754" diaginertia="9.54806e-06 9.54806e-06 9.54806e-06"/>
                <geom size="0.01" conaffinity="0" friction="1.0019" solref="0.0199852 0.999625" rgba="0.2 0.2 0.2 1"/>
              </body>
            </body>
            <body name="RL_calf_rotor" pos="0 -0.03235 0">
              <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.088625" diaginertia="0.000111371 5.93957e-05 5.93957e-05"/>
            </body>
          </body>
          <body name="RL_thigh_rotor" pos="0 -0.00015 0">
            <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.0897539" diaginertia="0.000112789 6.01522e-05 6.01522e-05"/>
          </body>
        </body>
        <body name="RL_hip_rotor" pos="-0.11215 0.04675 0">
          <inertial pos="0 0 0" mass="0.0875959" diaginertia="0.000110078 5.8706e-05 5.8706e-05"/>
        </body>
        <body name="camera_face" pos="0.2785 0.0125 0.0167" quat="0 1 0 0">
          <inertial pos="0 0 0" mass="9.84223e-06" diaginertia="9.84223e-07 9.84223e-07 9.84223e-07"/>
          <body name="camera_optical_face" quat="0.5 -0.5 0.5 -0.5">
            <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
          </body>
        </body>
        <body name="camera_chin" pos="0.2522 0.0125 -0.0436" quat="0 0.707107 0 -0.707107">
          <inertial pos="0 0 0" mass="9.84223e-06" diaginertia="9.84223e-07 9.84223e-07 9.84223e-07"/>
          <body name="camera_optical_chin" quat="0.5 -0.5 0.5 -0.5">
            <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
          </body>
        </body>
        <body name="camera_left" pos="-0.066 0.082 -0.0176" quat="0.0922962 0.701057 0.701057 -0.0922962">
          <inertial pos="0 0 0" mass="9.84223e-06" diaginertia="9.84223e-07 9.84223e-07 9.84223e-07"/>
          <body name="camera_optical_left" quat="0.5 -0.5 0.5 -0.5">
            <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
          </body>
          <body name="camera_laserscan_link_left" quat="0.991445 0 0.130526 0">
            <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
          </body>
        </body>
        <body name="camera_right" pos="-0.041 -0.082 -0.0176" quat="-0.0922962 0.701057 -0.701057 -0.0922962">
          <inertial pos="0 0 0" mass="9.84223e-06" diaginertia="9.84223e-07 9.84223e-07 9.84223e-07"/>
          <body name="camera_optical_right" quat="0.5 -0.5 0.5 -0.5">
            <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
          </body>
          <body name="camera_laserscan_link_right" quat="0.991445 0 0.130526 0">
            <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
          </body>
        </body>
        <body name="camera_rearDown" pos="-0.0825 0.0125 -0.04365" quat="0 0.707107 0 -0.707107">
          <inertial pos="0 0 0" mass="9.84223e-06" diaginertia="9.84223e-07 9.84223e-07 9.84223e-07"/>
          <body name="camera_optical_rearDown" quat="0.5 -0.5 0.5 -0.5">
            <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
          </body>
        </body>
        <body name="ultraSound_left" pos="-0.0535 0.0826 0.00868" quat="0.701057 -0.0922962 0.0922962 0.701057">
          <inertial pos="0 0 0" mass="9.84223e-06" diaginertia="9.84223e-07 9.84223e-07 9.84223e-07"/>
        </body>
        <body name="ultraSound_right" pos="-0.0535 -0.0826 0.00868" quat="0.701057 0.0922962 0.0922962 -0.701057">
          <inertial pos="0 0 0" mass="9.84223e-06" diaginertia="9.84223e-07 9.84223e-07 9.84223e-07"/>
        </body>
        <body name="ultraSound_face" pos="0.2747 0 -0.0088">
          <inertial pos="0 0 0" mass="9.84223e-06" diaginertia="9.84223e-07 9.84223e-07 9.84223e-07"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="FL_hip_joint" joint="FL_hip_joint" ctrllimited="false"/>
    <general name="FL_thigh_joint" joint="FL_thigh_joint" ctrllimited="false"/>
    <general name="FL_calf_joint" joint="FL_calf_joint" ctrllimited="false"/>
    <general name="FR_hip_joint" joint="FR_hip_joint" ctrllimited="false"/>
    <general name="FR_thigh_joint" joint="FR_thigh_joint" ctrllimited="false"/>
    <general name="FR_calf_joint" joint="FR_calf_joint" ctrllimited="false"/>
    <general name="RL_hip_joint" joint="RL_hip_joint" ctrllimited="false"/>
    <general name="RL_thigh_joint" joint="RL_thigh_joint" ctrllimited="false"/>
    <general name="RL_calf_joint" joint="RL_calf_joint" ctrllimited="false"/>
    <general name="RR_hip_joint" joint="RR_hip_joint" ctrllimited="false"/>
    <general name="RR_thigh_joint" joint="RR_thigh_joint" ctrllimited="false"/>
    <general name="RR_calf_joint" joint="RR_calf_joint" ctrllimited="false"/>
  </actuator>

  <custom>
    <numeric name="graybox_dt" size="1" data="0.01"/>
    <numeric name="graybox_substeps" size="1" data="5"/>
  </custom>
</mujoco>
