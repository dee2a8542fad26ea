<!-- Generated from lwa4d.urdf by `pcavr urdf2mjcf`; do not edit by hand. -->
<mujoco model="schunk_lwa4d">
  <worldbody>
    <body name="base_link" pos="0 0 0">
      <inertial pos="0 0 0.07" mass="2" diaginertia="0.00571667 0.00571667 0.0049" />
      <geom size="0.07 0.07" pos="0 0 0.07" type="cylinder" name="base_link_g0" contype="0" conaffinity="0" rgba="0.55 0.60 0.68 1" />
      <body name="arm_base_link" pos="0 0 0.14">
        <inertial pos="0 0 0" mass="0.001" diaginertia="1e-07 1e-07 1e-07" />
        <body name="arm_1_link" pos="0 0 0">
          <inertial pos="0 0 0.12" mass="3.6" diaginertia="0.0212004 0.0212004 0.0078408" />
          <joint name="arm_1_joint" pos="0 0 0" axis="0 0 1" range="-3.1216 3.1216" damping="2" armature="0.3" />
          <geom size="0.066 0.12" pos="0 0 0.12" type="cylinder" name="arm_1_link_g0" contype="2" conaffinity="1" rgba="0.55 0.60 0.68 1" />
          <body name="arm_2_link" pos="0 0 0.24" quat="0.5 -0.5 -0.5 -0.5">
            <inertial pos="0 0 0" mass="3" diaginertia="0.008167 0.008167 0.006534" />
            <joint name="arm_2_joint" pos="0 0 0" axis="0 0 1" range="-2.12 2.12" damping="2" armature="0.3" />
            <geom size="0.066 0.07" type="cylinder" name="arm_2_link_g0" contype="2" conaffinity="1" rgba="0.55 0.60 0.68 1" />
            <body name="arm_3_link" pos="0 0 0" quat="0.5 0.5 0.5 0.5">
              <inertial pos="0 0 0.164" mass="2.6" diaginertia="0.0253483 0.0253483 0.0040768" />
              <joint name="arm_3_joint" pos="0 0 0" axis="0 0 1" range="-3.1216 3.1216" damping="2" armature="0.1" />
              <geom size="0.056 0.164" pos="0 0 0.164" type="cylinder" name="arm_3_link_g0" contype="2" conaffinity="1" rgba="0.55 0.60 0.68 1" />
              <body name="arm_4_link" pos="0 0 0.328" quat="0.5 -0.5 -0.5 -0.5">
                <inertial pos="0 0 0" mass="2" diaginertia="0.003968 0.003968 0.003136" />
                <joint name="arm_4_joint" pos="0 0 0" axis="0 0 1" range="-2.16 2.16" damping="2" armature="0.1" />
                <geom size="0.056 0.06" type="cylinder" name="arm_4_link_g0" contype="2" conaffinity="1" rgba="0.55 0.60 0.68 1" />
                <body name="arm_5_link" pos="0 0 0" quat="0.5 0.5 0.5 0.5">
                  <inertial pos="0 0 0.1615" mass="1.6" diaginertia="0.0147205 0.0147205 0.00162" />
                  <joint name="arm_5_joint" pos="0 0 0" axis="0 0 1" range="-3.1216 3.1216" damping="2" armature="0.03" />
                  <geom size="0.045 0.1615" pos="0 0 0.1615" type="cylinder" name="arm_5_link_g0" contype="2" conaffinity="1" rgba="0.55 0.60 0.68 1" />
                  <body name="arm_6_link" pos="0 0 0.323" quat="0.5 -0.5 -0.5 -0.5">
                    <inertial pos="0 0 0" mass="1.4" diaginertia="0.00187542 0.00187542 0.0014175" />
                    <joint name="arm_6_joint" pos="0 0 0" axis="0 0 1" range="-2.07 2.07" damping="2" armature="0.03" />
                    <geom size="0.045 0.05" type="cylinder" name="arm_6_link_g0" contype="2" conaffinity="1" rgba="0.55 0.60 0.68 1" />
                    <body name="arm_7_link" pos="0 0 0" quat="0.5 0.5 0.5 0.5">
                      <inertial pos="0 0 0.0412" mass="0.6" diaginertia="0.000591638 0.000591638 0.0005043" />
                      <joint name="arm_7_joint" pos="0 0 0" axis="0 0 1" range="-2.94 2.94" damping="2" armature="0.03" />
                      <geom size="0.041 0.0412" pos="0 0 0.0412" type="cylinder" name="arm_7_link_g0" contype="2" conaffinity="1" rgba="0.55 0.60 0.68 1" />
                      <body name="arm_flange_link" pos="0 0 0.0824">
                        <inertial pos="0 0 0" mass="0.001" diaginertia="1e-07 1e-07 1e-07" />
                        <site name="flange" pos="0 0 0" size="0.005" group="4" />
                        <body name="ft_sensor_link" pos="0 0 0">
                          <inertial pos="0 0 0.0165" quat="0.5 0.5 -0.5 0.5" mass="0.25" diaginertia="0.0002 0.000122687 0.000122687" />
                          <geom size="0.04 0.0165" pos="0 0 0.0165" type="cylinder" name="ft_sensor_link_g0" contype="2" conaffinity="1" rgba="0.55 0.60 0.68 1" />
                          <body name="tool_link" pos="0 0 0.033">
                            <inertial pos="0 0 0.055" mass="0.1" diaginertia="0.000102433 0.000102433 3.2e-06" />
                            <geom size="0.008 0.05" pos="0 0 0.05" type="cylinder" name="tool_link_g0" contype="2" conaffinity="1" rgba="0.85 0.85 0.85 1" />
                            <geom size="0.01" pos="0 0 0.11" name="tool_link_g1" contype="2" conaffinity="1" rgba="0.85 0.85 0.85 1" />
                            <site name="ft_site" pos="0 0 0" size="0.005" group="4" />
                            <body name="tcp_link" pos="0 0 0.11">
                              <inertial pos="0 0 0" mass="0.001" diaginertia="1e-07 1e-07 1e-07" />
                              <site name="tcp" pos="0 0 0" size="0.005" group="4" />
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
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
