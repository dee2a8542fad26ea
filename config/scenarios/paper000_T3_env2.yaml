# Paper 000, Task II: from the start S to target T3 (behind the green cylinder), Environment II: regional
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
  target: target_T3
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
  # Slave arrival. Paper 000's subjects took 10.2 s on average to T3 in Environment II: the
  # earlier 8.0 s, set for a faster simulated operator, lies below their mean. The mean + 2 sd
  # (the fitted operators' Environment II sd, 5.45 s, docs/study.md; the papers give none) plus
  # the slave's mean lag behind the operator (1.57 s) is 22.7 s, beyond the 20 s run: the bound
  # is the run, reaching T3 at all.
  time_to_target_s: {max: 20.0}
  max_force_N: {max: 3.3}
