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
  # study (50, docs/study.md): median 2.07 s, 95th percentile 7.2 s, longest 10.9 s; seeds 1-10
  # here take up to 11.4 s on the scene cloud and 11.7 s on the Kinect (static and live 30 Hz):
  # seed 3 steers the last 10 cm above T1 at its corridor floor. The bound is above both.
  time_to_target_s: {max: 12.0}
  max_force_N: {max: 3.3}
