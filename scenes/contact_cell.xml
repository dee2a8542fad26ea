<!--
  pcavr contact cell: paper 001 section 5.3 (dynamic contact modelling) with exact ground truth.

  The LWA 4D (same arm, actuators and wrist F/T sensor as scenes/workcell.xml) stands over a
  plate on a vertical prismatic joint. The plate is a mass-damper-spring (MDS) object:
    mass       body_mass of `plate`                (kg)
    damping    dof_damping of `plate_joint`        (N s/m)
    stiffness  jnt_stiffness of `plate_joint`      (N/m)
  so the force the tool exerts on it, pressing down by x = -q from its rest position, is exactly
  f = m xdd + b xd + k x (paper 001 eq. 14). The spring reference (springref, qpos_spring at run
  time) is m g / k, which puts the loaded-by-gravity rest position at q = 0 whatever m and k are:
  the contact runner rewrites it whenever a scenario event changes m or k.

  Tool-plate contact: the probe tip (a 10 mm sphere around the tool centre point) touches the
  plate's top face. solref="0.002 1" is MuJoCo's stiffest stable time constant at this 1 ms step
  (2 x timestep, critically damped) and solimp="0.99 0.999 0.0002" makes the constraint reach its
  full impedance within 0.2 mm of penetration, so the tip sinks well under 0.2 mm into the plate
  at the scenario's forces and tool and plate move together (measured in the tests).

  Frames and units: SI; robot base frame = MuJoCo world frame. The plate's top face is at
  z = 0.070 m when q = 0, under the work cell's start site S (0.15, -0.35, 0.10): with the probe
  pointing down at S the tip is 20 mm above the plate.

  Camera (cloud.source: kinect): the work cell's Kinect `kinect`, ArUco plate `marker` (site
  `marker_centre`), floor and lights, exactly as in scenes/workcell.xml, so the synthetic Kinect
  pipeline (config/sensor/kinect_v1.yaml) registers the camera and sees the plate as it sees the
  work cell's targets. The plate is yellow, the target hue class: its cluster is the press task's
  target, which the constraints leave unforbidden (teleop/task.hpp). The grey support column is
  seen and forbidden like the table; it lies under the plate.
-->
<mujoco model="pcavr_contact_cell">
  <compiler angle="radian" autolimits="true" texturedir="textures"/>
  <option timestep="0.001" integrator="Euler"/>
  <size njmax="500" nconmax="100"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <map znear="0.01" zfar="20"/>
    <quality shadowsize="2048" offsamples="0"/>
  </visual>

  <default>
    <default class="env">
      <geom contype="1" conaffinity="2" solref="0.004 1" solimp="0.95 0.99 0.001"/>
    </default>
  </default>

  <asset>
    <material name="table" rgba="0.62 0.50 0.38 1"/>
    <material name="mount" rgba="0.25 0.25 0.28 1"/>
    <material name="plate" rgba="0.95 0.85 0.05 1"/>
    <material name="frame" rgba="0.4 0.4 0.45 1"/>
    <!-- The work cell's marker, floor and white plate (scenes/workcell.xml), for the Kinect. -->
    <texture name="aruco" type="2d" file="aruco_4x4_50_id0.png"/>
    <material name="aruco" texture="aruco" texrepeat="1 1"/>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.35 0.35 0.38" rgb2="0.30 0.30 0.33" width="256" height="256"/>
    <material name="floor" texture="floor" texrepeat="8 8"/>
    <material name="white" rgba="1 1 1 1"/>
  </asset>

  <include file="../models/lwa4d.xml"/>
  <include file="common/arm_io.xml"/>

  <worldbody>
    <light name="ceiling" pos="0 -0.3 2.5" dir="0 0 -1" directional="true" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <body name="table" pos="-0.1 -0.2 -0.125">
      <geom name="table_top" class="env" type="box" size="0.55 0.55 0.025" material="table"/>
    </body>
    <body name="mount" pos="0 0 -0.05">
      <geom name="mount" class="env" type="box" size="0.10 0.10 0.05" material="mount"/>
    </body>
    <!-- Support column of the plate (visual only). -->
    <body name="plate_support" pos="0.15 -0.35 -0.0">
      <geom name="plate_support" type="box" size="0.02 0.02 0.05" pos="0 0 -0.05" material="frame" contype="0" conaffinity="0"/>
    </body>
    <!-- The MDS plate: 1 kg, 10 N s/m, 300 N/m by default (the scenario overrides them). -->
    <body name="plate" pos="0.15 -0.35 0.065">
      <joint name="plate_joint" type="slide" axis="0 0 1" stiffness="300" damping="10" springref="0.0326999"
             range="-0.1 0.03" armature="0"/>
      <inertial pos="0 0 0" mass="1.0" diaginertia="0.001 0.001 0.002"/>
      <geom name="plate" class="env" type="box" size="0.05 0.05 0.005" material="plate"
            solref="0.002 1" solimp="0.99 0.999 0.0002"/>
    </body>
    <site name="S" pos="0.15 -0.35 0.10" size="0.01" rgba="0 1 1 0.5" group="4"/>

    <!-- The work cell's synthetic Kinect set-up, exactly as in scenes/workcell.xml (declared
         last so that the bodies and geoms above keep their ids): the fill light and the floor
         make the render look like the work cell's, the ArUco plate registers the camera
         (paper 000 eq. 1), and the camera sees the plate from the front-left. -->
    <light name="fill" pos="0 -2 1.5" dir="0 1 -0.6" directional="true" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <geom name="floor" class="env" type="plane" pos="0 0 -0.85" size="3 3 0.1" material="floor"/>
    <body name="marker" pos="-0.57 -0.67 -0.099">
      <geom name="marker_plate" class="env" type="box" size="0.07 0.07 0.001" material="white"/>
      <geom name="marker_face" type="plane" pos="0 0 0.00105" size="0.07 0.07 0.01" material="aruco" contype="0" conaffinity="0"/>
      <site name="marker_centre" pos="0 0 0.001" size="0.005" group="4"/>
    </body>
    <camera name="kinect" pos="-0.05 -1.55 0.62" xyaxes="0.9992 0.0400 0 -0.0203 0.5087 0.8607" fovy="45"/>
  </worldbody>

  <keyframe>
    <key name="home" qpos="-0.8787 0.8235 -0.3596 1.8777 0.5309 0.5358 1.5451 0"/>
  </keyframe>
</mujoco>
