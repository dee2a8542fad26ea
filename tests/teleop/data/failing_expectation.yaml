# Reaching T1 takes more than 0.2 s: this expectation must fail.
scene: scenes/workcell.xml
task:
  target: target_T1
duration_s: 4
expect:
  time_to_target_s: {max: 0.2}
