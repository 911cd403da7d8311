<mujoco model="anymal">
  <compiler angle="radian" boundmass="1e-09" boundinertia="1e-12" inertiafromgeom="false"/>

  <worldbody>
    <body name="base">
      <joint name="root_joint" type="free"/>
      <body name="base_inertia">
        <inertial pos="-0.018 -0.002 0.024" quat="0.0229565 0.708436 0.0152697 0.705236" mass="6.14668" diaginertia="0.368 0.366436 0.0176733"/>
      </body>
      <body name="top_shell">
        <inertial pos="-0.00777 -0.00013 0.06523" quat="0.000271563 0.714734 -0.000185815 0.699396" mass="0.527536" diaginertia="0.031153 0.0255607 0.00655585"/>
      </body>
      <body name="bottom_shell">
        <inertial pos="-0.00333 1e-05 -0.07705" quat="4.84989e-05 0.707646 -2.49752e-05 0.706567" mass="1.13608" diaginertia="0.0677059 0.0606013 0.00916115"/>
      </body>
      <body name="remote">
        <inertial pos="-0.171 0.002 0.096" quat="0.0322543 0.712279 -0.017762 0.70093" mass="0.322251" diaginertia="0.00122544 0.00115409 0.000518731"/>
      </body>
      <body name="handle">
        <inertial pos="0.37801 0 0.1372" quat="0.704637 0.704636 -0.0590562 0.0590562" mass="0.310199" diaginertia="0.00151773 0.00114022 0.000707175"/>
      </body>
      <body name="face_front" pos="0.4145 0 0">
        <inertial pos="0.042 -0.001 0.004" quat="0.71046 0.702631 -0.0253412 0.0302262" mass="0.721164" diaginertia="0.00518094 0.00426816 0.00261077"/>
        <body name="depth_camera_front_camera" pos="0.04715 0 -0.0292" quat="0.965926 0 0.258819 0">
          <inertial pos="-0.021 -0.002 0.025" quat="0.320636 0.847069 0.302187 0.297238" mass="0.158488" diaginertia="0.000675398 0.000675398 0.000675398"/>
          <body name="depth_camera_front_camera_parent" pos="0.0255 0.0175 0">
            <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
            <body name="depth_camera_front_depth_optical_frame" quat="0.5 -0.5 0.5 -0.5">
              <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
            </body>
            <body name="depth_camera_front_color_frame" pos="0 0.015 0">
              <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
              <body name="depth_camera_front_color_optical_frame" quat="0.5 -0.5 0.5 -0.5">
                <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
              </body>
            </body>
          </body>
        </body>
        <body name="wide_angle_camera_front_camera" pos="0.0985 0 0.01497">
          <inertial pos="-0.053 -0.001 0.025" quat="0.876205 -0.130162 -0.340735 0.314995" mass="0.283526" diaginertia="0.000949966 0.00092491 9.97165e-05"/>
          <body name="wide_angle_camera_front_camera_parent" quat="0.5 -0.5 0.5 -0.5">
            <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
          </body>
        </body>
      </body>
      <body name="face_rear" pos="-0.4145 0 0" quat="0 0 0 -1">
        <inertial pos="0.042 -0.001 0.004" quat="0.71046 0.702631 -0.0253412 0.0302262" mass="0.721164" diaginertia="0.00518094 0.00426816 0.00261077"/>
        <body name="depth_camera_rear_camera" pos="0.04715 0 -0.0292" quat="0.965926 0 0.258819 0">
          <inertial pos="-0.021 -0.002 0.025" quat="0.320636 0.847069 0.302187 0.297238" mass="0.158488" diaginertia="0.000675398 0.000675398 0.000675398"/>
          <body name="depth_camera_rear_camera_parent" pos="0.0255 0.0175 0">
            <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
            <body name="depth_camera_rear_depth_optical_frame" quat="0.5 -0.5 0.5 -0.5">
              <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
            </body>
            <body name="depth_camera_rear_color_frame" pos="0 0.015 0">
              <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
              <body name="depth_camera_rear_color_optical_frame" quat="0.5 -0.5 0.5 -0.5">
                <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
              </body>
            </body>
          </body>
        </body>
        <body name="wide_angle_camera_rear_camera" pos="0.0985 0 0.01497">
          <inertial pos="-0.053 -0.001 0.025" quat="0.876205 -0.130162 -0.340735 0.314995" mass="0.283526" diaginertia="0.000949966 0.00092491 9.97165e-05"/>
          <body name="wide_angle_camera_rear_camera_parent" quat="0.5 -0.5 0.5 -0.5">
            <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
          </body>
        </body>
      </body>
      <body name="battery">
        <inertial pos="-0.00067 -0.00023 -0.03362" quat="0.00113295 0.707517 -0.000689295 0.706695" mass="5.46726" diaginertia="0.0739215 0.0713599 0.00740351"/>
      </body>
      <body name="docking_hatch_cover" pos="0.343 0 -0.07">
        <inertial pos="-0.003 0 0.005" quat="0 0.707219 0 0.706994" mass="0.0642132" diaginertia="0.00169802 0.00109628 0.00062517"/>
      </body>
      <body name="imu_link" pos="0.2488 0.00835 0.04628" quat="0.707107 0 0 0.707107">
        <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.00987895" diaginertia="9.4838e-07 5.56514e-07 5.56514e-07"/>
      </body>
      <body name="depth_camera_left_camera" pos="0 0.07646 0.02905" quat="0.683013 -0.183013 0.183013 0.683013">
        <inertial pos="-0.021 -0.002 0.025" quat="0.320636 0.847069 0.302187 0.297238" mass="0.158488" diaginertia="0.000675398 0.000675398 0.000675398"/>
        <body name="depth_camera_left_camera_parent" pos="0.0255 0.0175 0">
          <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
          <body name="depth_camera_left_depth_optical_frame" quat="0.5 -0.5 0.5 -0.5">
            <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
          </body>
          <body name="depth_camera_left_color_frame" pos="0 0.015 0">
            <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
            <body name="depth_camera_left_color_optical_frame" quat="0.5 -0.5 0.5 -0.5">
              <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
            </body>
          </body>
        </body>
      </body>
      <body name="depth_camera_right_camera" pos="0 -0.07646 0.02905" quat="0.683013 0.183013 0.183013 -0.683013">
        <inertial pos="-0.021 -0.002 0.025" quat="0.320636 0.847069 0.302187 0.297238" mass="0.158488" diaginertia="0.000675398 0.000675398 0.000675398"/>
        <body name="depth_camera_right_camera_parent" pos="0.0255 0.0175 0">
          <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
          <body name="depth_camera_right_depth_optical_frame" quat="0.5 -0.5 0.5 -0.5">
            <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
          </body>
          <body name="depth_camera_right_color_frame" pos="0 0.015 0">
            <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
            <body name="depth_camera_right_color_optical_frame" quat="0.5 -0.5 0.5 -0.5">
              <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
            </body>
          </body>
        </body>
      </body>
      <body name="lidar_cage" pos="-0.364 0 0.0735">
        <inertial pos="0.002 0 0.099" quat="0.999995 0 -0.00300346 0" mass="0.538403" diaginertia="0.00311811 0.00232868 0.00131033"/>
        <body name="lidar" pos="0 0 0.0687" quat="0.707107 0 0 -0.707107">
          <inertial pos="-0.012 0.001 -0.008" quat="0.160129 0.811912 0.184436 0.530227" mass="0.686587" diaginertia="0.00150473 0.00131076 0.000719212"/>
        </body>
      </body>
      <body name="LF_HAA" pos="0.2999 0.104 0" quat="0.258819 0.965926 0 0">
        <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.01531" diaginertia="0.0018737 0.00166653 0.00102814"/>
        <body name="LF_HIP">
          <inertial pos="0 0 0" mass="0.000913338" diaginertia="9.13338e-07 9.13338e-07 9.13338e-07"/>
          <joint name="LF_HAA" solreflimit="0.018219 2.03322" range="-0.72 0.49" actuatorfrcrange="-80 80" armature="0.00027709" damping="0.00130123" frictionloss="0.00813988" axis="1 0 0" limited="true" actuatorfrclimited="false"/>
          <body name="LF_hip_fixed" quat="0.258819 -0.965926 0 0">
            <inertial pos="0.048 0.008 -0.003" quat="0.183025 0.69162 0.160714 0.679953" mass="0.67587" diaginertia="0.00359513 0.00343684 0.00126954"/>
            <body name="LF_HFE" pos="0.0599 0.08381 0" quat="0.707107 0 0 0.707107">
              <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="1.86321" diaginertia="0.00173229 0.00154076 0.000950542"/>
              <body name="LF_THIGH">
                <inertial pos="0 0 0" mass="0.000956047" diaginertia="9.56047e-07 9.56047e-07 9.56047e-07"/>
                <joint name="LF_HFE" solreflimit="0.018219 2.03322" range="-9.42478 9.42478" actuatorfrcrange="-80 80" armature="0.00133426" damping="0.00343165" frictionloss="0.0326164" axis="1 0 0" limited="true" actuatorfrclimited="false"/>
                <body name="LF_thigh_fixed" quat="0.707107 0 0 -0.707107">
                  <inertial pos="0 0.018 -0.169" quat="0.7057 0.052257 -0.0526164 0.704619" mass="0.984728" diaginertia="0.0188241 0.017825 0.00235329"/>
                  <body name="LF_KFE" pos="0 0.1003 -0.285" quat="0.707107 0 0 0.707107">
                    <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="1.95034" diaginertia="0.0018133 0.00161281 0.000994991"/>
                    <body name="LF_SHANK">
                      <inertial pos="0 0 0" mass="0.00101884" diaginertia="1.01884e-06 1.01884e-06 1.01884e-06"/>
                      <joint name="LF_KFE" solreflimit="0.018219 2.03322" range="-9.42478 9.42478" actuatorfrcrange="-80 80" armature="0.000236447" damping="0.000315893" frictionloss="0.000300326" axis="1 0 0" limited="true" actuatorfrclimited="false"/>
                      <body name="LF_shank_fixed" quat="0.707107 0 0 -0.707107">
                        <inertial pos="0.03463 0.00688 0.00098" quat="0.500278 0.513244 0.498374 0.487777" mass="0.343776" diaginertia="0.00113124 0.000911044 0.000332729"/>
                        <body name="LF_FOOT" pos="0.08795 0.01305 -0.33797">
                          <inertial pos="0.00948 -0.00948 0.1468" quat="0.923768 0.00595834 -0.0143846 0.382636" mass="0.254709" diaginertia="0.00323722 0.0032288 8.16999e-05"/>
                          <geom size="0.0175 0.141252" pos="0 0 0.168985" type="cylinder" conaffinity="0" friction="0.94439" solref="0.0159688 0.985999"/>
                          <geom size="0.03" pos="0 0 0.0225" conaffinity="0" friction="0.94439" solref="0.0159688 0.985999"/>
                          <geom name="LF_FOOT_contact" size="0.0105634" conaffinity="0" friction="0.94439" solref="0.0159688 0.985999"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="RF_HAA" pos="0.2999 -0.104 0" quat="0.258819 -0.965926 0 0">
        <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.01531" diaginertia="0.0018737 0.00166653 0.00102814"/>
        <body name="RF_HIP">
          <inertial pos="0 0 0" mass="0.000940115" diaginertia="9.40115e-07 9.40115e-07 9.40115e-07"/>
          <joint name="RF_HAA" solreflimit="0.018219 2.03322" range="-0.49 0.72" actuatorfrcrange="-80 80" armature="0.000312797" damping="0.0042603" frictionloss="0.0431416" axis="1 0 0" limited="true" actuatorfrclimited="false"/>
          <body name="RF_hip_fixed" quat="0.258819 0.965926 0 0">
            <inertial pos="0.048 -0.008 -0.003" quat="-0.183025 0.69162 -0.160714 0.679953" mass="0.695685" diaginertia="0.00370053 0.0035376 0.00130676"/>
            <body name="RF_HFE" pos="0.0599 -0.08381 0" quat="0.707107 0 0 -0.707107">
              <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="1.91783" diaginertia="0.00178308 0.00158593 0.00097841"/>
              <body name="RF_THIGH">
                <inertial pos="0 0 0" mass="0.000956808" diaginertia="9.56808e-07 9.56808e-07 9.56808e-07"/>
                <joint name="RF_HFE" solreflimit="0.018219 2.03322" range="-9.42478 9.42478" actuatorfrcrange="-80 80" armature="0.00106441" damping="0.00194234" frictionloss="0.0058978" axis="-1 0 0" limited="true" actuatorfrclimited="false"/>
                <body name="RF_thigh_fixed" quat="0.707107 0 0 0.707107">
                  <inertial pos="0 -0.018 -0.169" quat="0.704619 -0.0526164 0.052257 0.7057" mass="0.985512" diaginertia="0.0188391 0.0178392 0.00235516"/>
                  <body name="RF_KFE" pos="0 -0.1003 -0.285" quat="0.707107 0 0 -0.707107">
                    <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="1.95189" diaginertia="0.00181474 0.00161409 0.000995783"/>
                    <body name="RF_SHANK">
                      <inertial pos="0 0 0" mass="0.000992829" diaginertia="9.92829e-07 9.92829e-07 9.92829e-07"/>
                      <joint name="RF_KFE" solreflimit="0.018219 2.03322" range="-9.42478 9.42478" actuatorfrcrange="-80 80" armature="0.000266816" damping="0.00123729" frictionloss="0.00100315" axis="-1 0 0" limited="true" actuatorfrclimited="false"/>
                      <body name="RF_shank_fixed" quat="0.707107 0 0 0.707107">
                        <inertial pos="0.03463 -0.00688 0.00098" quat="0.487777 0.498374 0.513244 0.500278" mass="0.335" diaginertia="0.00110237 0.000887788 0.000324236"/>
                        <body name="RF_FOOT" pos="0.08795 -0.01305 -0.33797">
                          <inertial pos="0.00948 0.00948 0.1468" quat="0.382636 -0.0143846 0.00595834 0.923768" mass="0.248207" diaginertia="0.00315459 0.00314639 7.96144e-05"/>
                          <geom size="0.0175 0.141252" pos="0 0 0.168985" type="cylinder" conaffinity="0" friction="0.94439" solref="0.0159688 0.985999"/>
                          <geom size="0.03" pos="0 0 0.0225" conaffinity="0" friction="0.94439" solref="0.0159688 0.985999"/>
                          <geom name="RF_FOOT_contact" size="0.0103018" conaffinity="0" friction="0.94439" solref="0.0159688 0.985999"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="LH_HAA" pos="-0.2999 0.104 0" quat="0 0 -0.965926 0.258819">
        <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.01531" diaginertia="0.0018737 0.00166653 0.00102814"/>
        <body name="LH_HIP">
          <inertial pos="0 0 0" mass="0.000956615" diaginertia="9.56615e-07 9.56615e-07 9.56615e-07"/>
          <joint name="LH_HAA" solreflimit="0.018219 2.03322" range="-0.72 0.49" actuatorfrcrange="-80 80" armature="0.00027347" damping="0.00151256" frictionloss="0.0535395" axis="-1 0 0" limited="true" actuatorfrclimited="false"/>
          <body name="LH_hip_fixed" quat="0 0 -0.965926 0.258819">
            <inertial pos="-0.048 0.008 -0.003" quat="0.160714 0.679953 0.183025 0.69162" mass="0.707895" diaginertia="0.00376548 0.00359969 0.0013297"/>
            <body name="LH_HFE" pos="-0.0599 0.08381 0" quat="0.707107 0 0 0.707107">
              <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="1.9515" diaginertia="0.00181437 0.00161377 0.000995583"/>
              <body name="LH_THIGH">
                <inertial pos="0 0 0" mass="0.000962035" diaginertia="9.62035e-07 9.62035e-07 9.62035e-07"/>
                <joint name="LH_HFE" solreflimit="0.018219 2.03322" range="-9.42478 9.42478" actuatorfrcrange="-80 80" armature="0.000426693" damping="0.00277229" frictionloss="0.0311668" axis="1 0 0" limited="true" actuatorfrclimited="false"/>
                <body name="LH_thigh_fixed" quat="0.707107 0 0 -0.707107">
                  <inertial pos="0 0.018 -0.169" quat="0.704619 0.0526164 -0.052257 0.7057" mass="0.990896" diaginertia="0.018942 0.0179366 0.00236803"/>
                  <body name="LH_KFE" pos="0 0.1003 -0.285" quat="0.707107 0 0 0.707107">
                    <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="1.96255" diaginertia="0.00182465 0.00162291 0.00100122"/>
                    <body name="LH_SHANK">
                      <inertial pos="0 0 0" mass="0.00099179" diaginertia="9.9179e-07 9.9179e-07 9.9179e-07"/>
                      <joint name="LH_KFE" solreflimit="0.018219 2.03322" range="-9.42478 9.42478" actuatorfrcrange="-80 80" armature="0.000254937" damping="0.00142698" frictionloss="0.00115021" axis="1 0 0" limited="true" actuatorfrclimited="false"/>
                      <body name="LH_shank_fixed" quat="0.707107 0 0 -0.707107">
                        <inertial pos="-0.03463 0.00688 0.00098" quat="0.498374 0.487777 0.500278 0.513244" mass="0.33465" diaginertia="0.00110121 0.000886859 0.000323897"/>
                        <body name="LH_FOOT" pos="-0.08795 0.01305 -0.33797">
                          <inertial pos="-0.00948 -0.00948 0.1468" quat="0.382636 0.0143846 -0.00595834 0.923768" mass="0.247948" diaginertia="0.00315129 0.00314309 7.95311e-05"/>
                          <geom size="0.0175 0.141252" pos="0 0 0.168985" type="cylinder" conaffinity="0" friction="0.94439" solref="0.0159688 0.985999"/>
                          <geom size="0.03" pos="0 0 0.0225" conaffinity="0" friction="0.94439" solref="0.0159688 0.985999"/>
                          <geom name="LH_FOOT_contact" size="0.0104526" conaffinity="0" friction="0.94439" solref="0.0159688 0.985999"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="RH_HAA" pos="-0.2999 -0.104 0" quat="0 0 0.965926 0.258819">
        <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.01531" diaginertia="0.0018737 0.00166653 0.00102814"/>
        <body name="RH_HIP">
          <inertial pos="0 0 0" mass="0.000968118" diaginertia="9.68118e-07 9.68118e-07 9.68118e-07"/>
          <joint name="RH_HAA" solreflimit="0.018219 2.03322" range="-0.49 0.72" actuatorfrcrange="-80 80" armature="0.000268693" damping="0.0023623" frictionloss="0.0443053" axis="-1 0 0" limited="true" actuatorfrclimited="false"/>
          <body name="RH_hip_fixed" quat="0 0 0.965926 0.258819">
            <inertial pos="-0.048 -0.008 -0.003" quat="-0.160714 0.679953 -0.183025 0.69162" mass="0.716408" diaginertia="0.00381076 0.00364297 0.00134569"/>
            <body name="RH_HFE" pos="-0.0599 -0.08381 0" quat="0.707107 0 0 -0.707107">
              <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="1.97496" diaginertia="0.00183619 0.00163317 0.00100755"/>
              <body name="RH_THIGH">
                <inertial pos="0 0 0" mass="0.000958992" diaginertia="9.58992e-07 9.58992e-07 9.58992e-07"/>
                <joint name="RH_HFE" solreflimit="0.018219 2.03322" range="-9.42478 9.42478" actuatorfrcrange="-80 80" armature="0.000544004" damping="0.00652392" frictionloss="0.0360166" axis="-1 0 0" limited="true" actuatorfrclimited="false"/>
                <body name="RH_thigh_fixed" quat="0.707107 0 0 0.707107">
                  <inertial pos="0 -0.018 -0.169" quat="0.7057 -0.052257 0.0526164 0.704619" mass="0.987762" diaginertia="0.0188821 0.0178799 0.00236054"/>
                  <body name="RH_KFE" pos="0 -0.1003 -0.285" quat="0.707107 0 0 -0.707107">
                    <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="1.95634" diaginertia="0.00181888 0.00161778 0.000998056"/>
                    <body name="RH_SHANK">
                      <inertial pos="0 0 0" mass="0.000990648" diaginertia="9.90648e-07 9.90648e-07 9.90648e-07"/>
                      <joint name="RH_KFE" solreflimit="0.018219 2.03322" range="-9.42478 9.42478" actuatorfrcrange="-80 80" armature="0.000331786" damping="0.00121273" frictionloss="0.00117432" axis="-1 0 0" limited="true" actuatorfrclimited="false"/>
                      <body name="RH_shank_fixed" quat="0.707107 0 0 0.707107">
                        <inertial pos="-0.03463 -0.00688 0.00098" quat="0.513244 0.500278 0.487777 0.498374" mass="0.334264" diaginertia="0.00109994 0.000885837 0.000323523"/>
                        <body name="RH_FOOT" pos="-0.08795 -0.01305 -0.33797">
                          <inertial pos="-0.00948 0.00948 0.1468" quat="0.923768 -0.00595834 0.0143846 0.382636" mass="0.247662" diaginertia="0.00314766 0.00313947 7.94394e-05"/>
                          <geom size="0.0175 0.141252" pos="0 0 0.168985" type="cylinder" conaffinity="0" friction="0.94439" solref="0.0159688 0.985999"/>
                          <geom size="0.03" pos="0 0 0.0225" conaffinity="0" friction="0.94439" solref="0.0159688 0.985999"/>
                          <geom name="RH_FOOT_contact" size="0.0104903" conaffinity="0" friction="0.94439" solref="0.0159688 0.985999"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="hatch">
        <inertial pos="0.116 0 0.0758" quat="0.820473 0.339851 -0.17592 0.424708" mass="0.140281" diaginertia="0.000987895 0.000987895 0.000987895"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="LF_HAA" joint="LF_HAA" ctrllimited="false"/>
    <general name="LF_HFE" joint="LF_HFE" ctrllimited="false"/>
    <general name="LF_KFE" joint="LF_KFE" ctrllimited="false"/>
    <general name="LH_HAA" joint="LH_HAA" ctrllimited="false"/>
    <general name="LH_HFE" joint="LH_HFE" ctrllimited="false"/>
    <general name="LH_KFE" joint="LH_KFE" ctrllimited="false"/>
    <general name="RF_HAA" joint="RF_HAA" ctrllimited="false"/>
    <general name="RF_HFE" joint="RF_HFE" ctrllimited="false"/>
    <general name="RF_KFE" joint="RF_KFE" ctrllimited="false"/>
    <general name="RH_HAA" joint="RH_HAA" ctrllimited="false"/>
    <general name="RH_HFE" joint="RH_HFE" ctrllimited="false"/>
    <general name="RH_KFE" joint="RH_KFE" ctrllimited="false"/>
  </actuator>

  <custom>
    <numeric name="graybox_dt" size="1" data="0.01"/>
    <numeric name="graybox_substeps" size="1" data="5"/>
  </custom>
</mujoco>
