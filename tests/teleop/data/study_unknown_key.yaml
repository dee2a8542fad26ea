name: bad
scenario: config/scenarios/paper000_T1_env1.yaml
environments:
  I: {environment: I}
baseline: I
repetition: 3
