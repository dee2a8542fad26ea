# study_small.yaml with an expectation no study can meet (for the check tests).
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
  reach.II.T1.time_mean_s: {max: 0.001}
