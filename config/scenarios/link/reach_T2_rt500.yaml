# Paper 000's T2 in Environment II over a 500 ms round trip: the constraints run on the master
# against its own copy of the cloud, so the delay only delays the slave; it keeps out of the
# obstacles as on the ideal link.
extends: ../paper000_T2_env2.yaml
link: {channel: {delay_s: 0.25}}
expect:
  reached: true
  collisions: {max: 0}
  max_force_N: {max: 3.3}
