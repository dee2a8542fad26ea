# A replayed HIP path through free space, Environment I (no constraints: the proxy is the HIP),
# so that a master without a constraint engine gives the same route: the UDP test runs it
# in-process and with scripts/udp_master.py replaying the same CSV over loopback
# (`pcavr run ... --master udp://HOST:PORT`), and compares the slave tool's trajectories.
scene: scenes/workcell.xml
arm: config/arm_fast.yaml
device: geomagic_touch
operator:
  kind: replay
  frame: world
  path_file: config/paths/free_loop.csv
task:
  kind: free
  start: S
  target: target_T1
environment: I
constraints:
  preset: config/haptics.yaml
  method: laff
cloud:
  source: scene
duration_s: 6.5
stop_when_done: false   # over UDP the run ends at duration_s (a UDP master sends no "done")
seed: 1
expect:
  collisions: {max: 0}
  link_collisions: {max: 0}
  max_force_N: {max: 0.0}
