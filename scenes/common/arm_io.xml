<!-- The arm's actuators and wrist sensor, shared by every scene that includes models/lwa4d.xml.
     Motors take joint torques directly (gear 1); ctrlrange is each joint's URDF effort limit. -->
<mujoco>
  <actuator>
    <motor name="arm_1_motor" joint="arm_1_joint" ctrlrange="-216 216"/>
    <motor name="arm_2_motor" joint="arm_2_joint" ctrlrange="-216 216"/>
    <motor name="arm_3_motor" joint="arm_3_joint" ctrlrange="-81.5 81.5"/>
    <motor name="arm_4_motor" joint="arm_4_joint" ctrlrange="-81.5 81.5"/>
    <motor name="arm_5_motor" joint="arm_5_joint" ctrlrange="-20.7 20.7"/>
    <motor name="arm_6_motor" joint="arm_6_joint" ctrlrange="-15 15"/>
    <motor name="arm_7_motor" joint="arm_7_joint" ctrlrange="-15 15"/>
  </actuator>
  <sensor>
    <!-- Wrist force/torque sensor between the flange and the probe, in the ft_site frame. -->
    <force name="wrist_force" site="ft_site"/>
    <torque name="wrist_torque" site="ft_site"/>
  </sensor>
</mujoco>
