# The soak run (scripts/soak): the live 30 Hz synthetic Kinect feeding the constraints while a
# scripted operator tours the work cell again and again (the tour of config/paths/workcell_tour.csv,
# repeated by scripts/soak into a path as long as the run), Environment II. Nothing to reach: it
# runs for the whole duration, and a rerun must give the same bytes.
extends: ../scenarios/scripted_through_red_env2.yaml
operator:
  kind: scripted
  frame: world
  path_file: config/paths/workcell_tour.csv   # scripts/soak replaces it with the repeated tour
cloud: {source: kinect, static_cloud: false, rate_hz: 30}
duration_s: 1800
stop_when_done: false
expect:
  collisions: {max: 0}
  max_force_N: {max: 3.3}
