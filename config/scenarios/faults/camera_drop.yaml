# Issue 16 fault scenario: camera frames dropped for 1.2 s while the tool presses on the red box
# Based on scripted_through_red_env2 (a scripted tool straight down through the red obstacle and
# back up, Environment II), on the live synthetic Kinect at 10 Hz (the camera faults act on live frames).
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
duration_s: 3
seed: 1
cloud:
  source: kinect
  static_cloud: false
  rate_hz: 10
faults:
  - {kind: camera_drop, start_s: 1.5, duration_s: 1.2}
expect:
  collisions: {max: 0}
  max_force_N: {max: 3.3}
  max_device_force_N: {max: 3.3}
  nonfinite_forces: 0
  physics_warnings: 0
  faults_recorded: 1
  frames_dropped: {min: 10}
