# A 2-operator, 1-repetition study for the tests: Task II to T1 and 2 s of Task I, Environments
# I and II: 4 + 4 trials, a few seconds.
name: small
seed: 7
scenario: config/scenarios/paper000_T1_env1.yaml
operators: {count: 2}
repetitions: 1
tasks:
  reach: {targets: [target_T1], duration_s: 10}
  free: {duration_s: 2, waypoints: 3, speed_m_per_s: 0.1}
environments:
  I: {environment: I}
  II: {environment: II, constraints.method: laff}
baseline: I
expect:
  reach.I.T1.trials: 2
  reach.II.T1.collisions_mean: {max: 0}
