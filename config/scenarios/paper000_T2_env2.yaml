# Paper 000, Task II: from the start S to target T2 (between the red and blue obstacles), Environment II: regional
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
  target: target_T2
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
  # Slave arrival. Paper 000's subjects took 5.09 s on average to T2 in Environment II (the
  # papers give no spread). The fitted experienced operators' Environment II trials to T2 in the
  # default study (50, docs/study.md): median 3.74 s, 95th percentile 9.0 s, longest 15.2 s;
  # seeds 1-10 here take up to 14.4 s on the scene cloud (seed 3 descends into the slot between
  # the red and blue boxes at its corridor floor). The bound is above both.
  time_to_target_s: {max: 15.5}
  max_force_N: {max: 3.3}
expect_kinect:                # on the synthetic Kinect (static and live) instead
  # The simulated operator plans on the displayed points and so takes the red box's shadow (which
  # the camera never saw free) for free space; the seen-free constraint holds the proxy there
  # (seed 5: 3.5 s at (0.10, -0.38, 0.06) behind the box) until the operator retreats and comes
  # over the box: 17.4 s. What a task loses when unseen space is forbidden; the bound is the run.
  time_to_target_s: {max: 20.0}
