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
  # papers give no spread; the fitted operators' Environment II sd is 3.98 s, docs/study.md);
  # mean + 2 sd is 13.0 s, and the slave arrives 1.3 s after the operator on average (7.06 vs
  # 5.77 s): 14.3 s. The earlier 8.0 s, set for a faster simulated operator, is the mean + 0.7 sd:
  # a quarter of the subjects' trials would fail it.
  time_to_target_s: {max: 14.3}
  max_force_N: {max: 3.3}
expect_kinect:                # on the synthetic Kinect (static and live) instead
  # The simulated operator plans on the displayed points and so takes the red box's shadow (which
  # the camera never saw free) for free space; the seen-free constraint holds the proxy there
  # (seed 5: 3.5 s at (0.10, -0.38, 0.06) behind the box) until the operator retreats and comes
  # over the box: 17.4 s. What a task loses when unseen space is forbidden; the bound is the run.
  time_to_target_s: {max: 20.0}
