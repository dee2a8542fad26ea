# Issue 16 fault scenario: device packets lost for 0.3 s while the tool presses on the red box: the force
# ramps to zero within 50 ms (kPacketLossRamp_s), then slews back to the command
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
  - {kind: device_packet_loss, start_s: 2.2, duration_s: 0.3}
expect:
  collisions: {max: 0}
  max_force_N: {max: 3.3}
  max_device_force_N: {max: 3.3}
  nonfinite_forces: 0
  physics_warnings: 0
  faults_recorded: 1
  device_ticks_lost: 300
  max_force_decay_s: {max: 0.05}
  max_link_force_step_N: {max: 0.066}  # 3.3 N x 1 ms / 50 ms
