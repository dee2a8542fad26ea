# Issue 16 fault scenario: joint 4 (elbow) limited to 5 % of its effort for 1.5 s: the arm sags onto the red
# box (one touch, reported) while the proxy stays above it; the gap grows and is reported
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
  - {kind: joint_torque_limit, start_s: 1.0, duration_s: 1.5, joint: 4, scale: 0.05}
expect:
  collisions: {max: 1}  # the sagging arm touches the red box once
  max_force_N: {max: 3.3}
  max_device_force_N: {max: 3.3}
  nonfinite_forces: 0
  physics_warnings: 0
  faults_recorded: 1
  max_proxy_slave_gap_m: {max: 0.15}
