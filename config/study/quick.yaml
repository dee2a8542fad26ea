# A quick study for a first look and for CI: 2 simulated operators (1 experienced, 1 novice),
# 1 repetition, Task II to T1..T3 and Task I (15 s of free motion) in Environments I and II,
# plus robot-centred PFF guidance (paper 001) as a third environment: 2 x 3 x 3 + 2 x 3 = 24 trials.
#
#   pcavr study config/study/quick.yaml --out runs/quick
#   pcavr check --study runs/quick
name: quick
seed: 1
scenario: config/scenarios/paper000_T1_env1.yaml
operators:
  count: 2
  profiles: [experienced, novice]
  fit: config/study/operator_fit.yaml
repetitions: 1
tasks:
  reach:
    targets: [target_T1, target_T2, target_T3]
    duration_s: 60          # the default study's limit: the refitted novice to T1 in II took 32.5 s here
  free:                                            # paper 000 Task I
    duration_s: 15
    waypoints: 12
    speed_m_per_s: 0.08
environments:
  I:
    environment: I
  II:
    environment: II
    constraints.method: laff
  PFF:
    environment: II
    constraints.method: pff
baseline: I
# Regression bounds (ctest study.quick.check): the constraints keep the tool off the obstacles
# and every operator reaches T1 with them. The time reductions (paper 000 Fig. 17) are held by
# config/study/paper.yaml's 600 trials (ctest study.paper.check); over the one trial per
# operator here they are noise: with the operators fitted to paper 000's Environment I times a
# trial's time varies by 50-140 % (sd over mean, docs/study.md), and the reductions measured
# here were -80 % (T1) and +73 % (T3), with a 60 s limit +44 % and -35 %.
expect:
  reach.II.T1.collisions_mean: {max: 0}
  reach.II.T3.collisions_mean: {max: 0.5}
  reach.PFF.T1.collisions_mean: {max: 0}
  free.II.collisions_mean: {max: 0.5}
  reach.II.T1.reached: {min: 2}
