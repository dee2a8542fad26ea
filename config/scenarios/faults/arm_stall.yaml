# Issue 16 fault scenario: the arm braked (1000 N m per joint) for 1 s: it stalls while the proxy moves on
# Based on scripted_through_red_env2 (a scripted tool straight down through the red obstacle and
# back up, Environment II), on the scene cloud.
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
duration_s: 5
seed: 1
cloud:
  source: scene
faults:
  - {kind: arm_stall, start_s: 1.0, duration_s: 1.0, brake_torque_Nm: 1000}
expect:
  collisions: {max: 0}
  max_force_N: {max: 3.3}
  max_device_force_N: {max: 3.3}
  nonfinite_forces: 0
  physics_warnings: 0
  faults_recorded: 1
  max_proxy_slave_gap_m: {max: 0.3}
  max_following_error_m: {max: 0.04}
