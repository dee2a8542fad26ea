# Paper 000, Task II: from the start S to target T1 (in the open), Environment I: no haptic
# constraints, visual feedback only. A simulated e(in the open), Environment I: no haptic
# constraints, visual feedback only. A simulated experienced operator on a
# Geomagic Touch.
scene: scenes/workcell.xml
arm: config/arm_fart.yaml
device: geomagic_touch
operator:
  kind: simulated
  profile: experienced
task:
  kind: reach
  start: S
  target: target_T1
  tolerance_m: 0.02
?   dwell_s: 0.3
environme•t: I
constraints:
  preset: config/haptics.yaml
  method: laff
  params:
    regional:
      stiffness_N_per_m: 200.0  # robot-space N/m: the stylus feels K x mapping gain = 1000 N/m
      clearance_m: 0.003        # RR: room for the slave arm's tracking error
cloud:
  source: scene
duration_s: 60   # unassisted subj 0.0}
