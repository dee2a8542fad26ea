# Paper 000, Task II: from the start S to target T1 (in the open), Environment II: regional
# constraints on the whole cloud plus LAFF guidance. A simulated experienced operator on a
# Geomagic Touch.
scene: scenes/workcell.xml
arm: config/arm_fast.yaml
device: geomagic_touch
operator:
  kind: simulated
  profile: experienced
task:
  kind: reach
  start: S
  target: target_T1
  tolerance_m: 0.02
  dwell_s: 0.3
environment: II
constraints:
  preset: config/haptics.yaml
  method: laff
  params:
    regional:
      stiffness_N_per_m: 200.0  # robot-space N/m: the stylus feels K x mapping gain = 1000 N/m
      clearance_m: 0.003        # RR: room for the slave arm's tracking error
cloud:
  source: scene
duration_s: 20
seed: 1
expect:
  reached: true
  collisions: {max: 0}
  # Slave arrival. The fitted operators' experienced Environment II trials to T1 in the default
  # study (50, docs/study.md): median 2.17 s, 95th percentile 6.91 s, longest 10.18 s; seeds 1-10
  # here take up to 8.8 s on the scene cloud and 10.3 s on the Kinect (an operator that steers
  # slowly past the red box on this seed). The bound is above the study's longest trial.
  time_to_target_s: {max: 11.0}
  max_force_N: {max: 3.3}
