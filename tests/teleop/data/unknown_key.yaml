scene: scenes/workcell.xml
operator:
  kind: simulated
task:
  targte: target_T1
