<?xml version="1.0"?>
<!--
  Schunk LWA 4D, 7-DoF, written for pcavr from the arm's published figures (docs/workcell.md, "Arm")
  (kinematics after ipa320/schunk_modular_robotics lwa4d.urdf.xacro: joint origins relative to the
  previous joint frame, every axis +z; limits include the 0.02 rad safety margin).

  Frames: base_link is the pedestal foot and the robot base frame (the papers' world frame).
  At the zero pose the arm points straight up: joint axis pairs meet at 0.38, 0.708 and 1.031 m,
  the flange is at 1.1134 m.

  Masses (kg, ~18.2 in all, between the LWA 4D estimates and the LWA 3's measured masses):
  pedestal 2.0, links 1..7: 3.6 3.0 2.6 2.0 1.6 1.4 0.6, F/T sensor 0.25, probe 0.10.
  Inertias are those of the primitive collision shapes (solid cylinders) with those masses.

  Tool: a 33 mm wrist force/torque sensor at the flange (measurement frame ft_sensor on its tool
  face, tool_link origin), then a probe: a 8 mm radius shaft and a spherical tip of radius
  0.010 m whose centre is the tool centre point tcp_link, 0.143 m beyond the flange.

  Collision geometry is primitive (cylinders and a sphere; MuJoCo 2.2 reads no capsules from URDF).
-->
<robot name="schunk_lwa4d">
  <mujoco>
    <compiler fusestatic="false" discardvisual="true" strippath="false" balanceinertia="false"/>
  </mujoco>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.0700" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.00571667" ixy="0" ixz="0" iyy="0.00571667" iyz="0" izz="0.0049"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.14"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.14"/></geometry>
    </collision>
  </link>
  <link name="arm_1_link">
    <inertial>
      <origin xyz="0 0 0.1200" rpy="0 0 0"/>
      <mass value="3.6"/>
      <inertia ixx="0.0212004" ixy="0" ixz="0" iyy="0.0212004" iyz="0" izz="0.0078408"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.066" length="0.24"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.066" length="0.24"/></geometry>
    </collision>
  </link>
  <link name="arm_2_link">
    <inertial>
      <origin xyz="0 0 0.0000" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.008167" ixy="0" ixz="0" iyy="0.008167" iyz="0" izz="0.006534"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.066" length="0.14"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.066" length="0.14"/></geometry>
    </collision>
  </link>
  <link name="arm_3_link">
    <inertial>
      <origin xyz="0 0 0.1640" rpy="0 0 0"/>
      <mass value="2.6"/>
      <inertia ixx="0.0253483" ixy="0" ixz="0" iyy="0.0253483" iyz="0" izz="0.0040768"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.164" rpy="0 0 0"/>
      <geometry><cylinder radius="0.056" length="0.328"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.164" rpy="0 0 0"/>
      <geometry><cylinder radius="0.056" length="0.328"/></geometry>
    </collision>
  </link>
  <link name="arm_4_link">
    <inertial>
      <origin xyz="0 0 0.0000" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.003968" ixy="0" ixz="0" iyy="0.003968" iyz="0" izz="0.003136"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.056" length="0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.056" length="0.12"/></geometry>
    </collision>
  </link>
  <link name="arm_5_link">
    <inertial>
      <origin xyz="0 0 0.1615" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.0147205" ixy="0" ixz="0" iyy="0.0147205" iyz="0" izz="0.00162"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1615" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.323"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.1615" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.323"/></geometry>
    </collision>
  </link>
  <link name="arm_6_link">
    <inertial>
      <origin xyz="0 0 0.0000" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.00187542" ixy="0" ixz="0" iyy="0.00187542" iyz="0" izz="0.0014175"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="arm_7_link">
    <inertial>
      <origin xyz="0 0 0.0412" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.000591638" ixy="0" ixz="0" iyy="0.000591638" iyz="0" izz="0.0005043"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0412" rpy="0 0 0"/>
      <geometry><cylinder radius="0.041" length="0.0824"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0412" rpy="0 0 0"/>
      <geometry><cylinder radius="0.041" length="0.0824"/></geometry>
    </collision>
  </link>
  <link name="ft_sensor_link">
    <inertial>
      <origin xyz="0 0 0.0165" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.000122687" ixy="0" ixz="0" iyy="0.000122687" iyz="0" izz="0.0002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0165" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.033"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0165" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.033"/></geometry>
    </collision>
  </link>
  <link name="tool_link">
    <inertial>
      <origin xyz="0 0 0.0550" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.000102433" ixy="0" ixz="0" iyy="0.000102433" iyz="0" izz="3.2e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.1"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>

  <link name="arm_base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/>
    </inertial>
  </link>
  <link name="arm_flange_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/>
    </inertial>
  </link>
  <link name="tcp_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/>
    </inertial>
  </link>
  <joint name="arm_base_joint" type="fixed">
    <parent link="base_link"/>
    <child link="arm_base_link"/>
    <origin xyz="0 0 0.140" rpy="0 0 0"/>
  </joint>
  <joint name="arm_1_joint" type="revolute">
    <parent link="arm_base_link"/>
    <child link="arm_1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1216" upper="3.1216" velocity="0.43633" effort="216"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="arm_2_joint" type="revolute">
    <parent link="arm_1_link"/>
    <child link="arm_2_link"/>
    <origin xyz="0 0 0.240" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.12" upper="2.12" velocity="0.43633" effort="216"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="arm_3_joint" type="revolute">
    <parent link="arm_2_link"/>
    <child link="arm_3_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1216" upper="3.1216" velocity="0.4189" effort="81.5"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="arm_4_joint" type="revolute">
    <parent link="arm_3_link"/>
    <child link="arm_4_link"/>
    <origin xyz="0 0 0.328" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.16" upper="2.16" velocity="0.4189" effort="81.5"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="arm_5_joint" type="revolute">
    <parent link="arm_4_link"/>
    <child link="arm_5_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1216" upper="3.1216" velocity="0.43633" effort="20.7"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="arm_6_joint" type="revolute">
    <parent link="arm_5_link"/>
    <child link="arm_6_link"/>
    <origin xyz="0 0 0.323" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.07" upper="2.07" velocity="1.2566" effort="15"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="arm_7_joint" type="revolute">
    <parent link="arm_6_link"/>
    <child link="arm_7_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.94" upper="2.94" velocity="1.2566" effort="15"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="arm_flange_joint" type="fixed">
    <parent link="arm_7_link"/>
    <child link="arm_flange_link"/>
    <origin xyz="0 0 0.0824" rpy="0 0 0"/>
  </joint>
  <joint name="ft_sensor_joint" type="fixed">
    <parent link="arm_flange_link"/>
    <child link="ft_sensor_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="ft_sensor_link"/>
    <child link="tool_link"/>
    <origin xyz="0 0 0.033" rpy="0 0 0"/>
  </joint>
  <joint name="tcp_joint" type="fixed">
    <parent link="tool_link"/>
    <child link="tcp_link"/>
    <origin xyz="0 0 0.110" rpy="0 0 0"/>
  </joint>
</robot>
