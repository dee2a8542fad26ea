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
-->
<mujoco model="pcavr_contact_cell">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="Euler"/>
  <size njmax="500" nconmax="100"/>
  <visual>
    <global offwidth="640" offheight="480"/>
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
  </asset>

  <include file="../models/lwa4d.xml"/>
  <include file="common/arm_io.xml"/>

  <worldbody>
    <light name="ceiling" pos="0 -0.3 2.5" dir="0 0 -1" directional="true" diffuse="0.7 0.7 0.7"/>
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
  </worldbody>

  <keyframe>
    <key name="home" qpos="-0.8787 0.8235 -0.3596 1.8777 0.5309 0.5358 1.5451 0"/>
  </keyframe>
</mujoco>
