scene: scenes/workcell.xml
task:
  target: target_T9
duration_s: 2
