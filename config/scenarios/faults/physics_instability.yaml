# Issue 16 fault scenario: a 1e12 N force on the tool body at 1 s: MuJoCo's bad-acceleration
# warning stops the run (exit code 4 for pcavr run; pcavr check passes it by physics_failure: true)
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
  - {kind: physics_instability, start_s: 1.0, duration_s: 0.1, force_N: 1.0e12}
expect:
  physics_failure: true
  physics_failure_s: {min: 1.0, max: 1.01}
