# A scripted operator drives the tool straight down through the red obstacle and back up
# (paper 000, Task I style: moving without trying to avoid objects), Environment II.
scene: scenes/workcell.xml
arm: config/arm_fast.yaml
device: geomagic_touch
operator:
  kind: scripted
  frame: world
  speed_m_per_s: 0.1
  waypoints_m:
    - [0.15, -0.35, 0.10]
    - [0.06, -0.44, 0.12]
    - [0.06, -0.44, -0.05]
    - [0.06, -0.44, 0.12]
task:
  kind: free
  target: target_T1
environment: II
constraints:
  preset: config/haptics.yaml
  method: laff
  params:
    regional:
      stiffness_N_per_m: 200.0
      clearance_m: 0.003
duration_s: 8
seed: 1
expect:
  collisions: {max: 0}
  link_collisions: {max: 0}
  max_force_N: {max: 3.3}
