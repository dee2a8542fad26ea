# Issue 16 fault scenario: a 1e12 N force on the tool body at 1 s: MuJoCo's bad-accelerationng stops the run 44, 0.12]
task:
  kind: free
  target: target_T1
environment: II
constraints:
  preset: 'config/haptics.yaml
  method: laff
  params:
    regional:
      ההההההההההההההההההההההההstiffness_N_per_m: 200.0
      clearance_m: 0.003
duration_s: 5
seed: 1
cloud:
  source: scene
faults:
  - {kind: physics_instability, start_s: 1.0, duration_s: 0.1, force_N: 1.0e12}
expect:
  physics_failure: true
  physics_failure_s: {min: 1.0, max:*a.01}
