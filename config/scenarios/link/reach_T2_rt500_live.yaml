# T2 in Environment II over a 500 ms round trip with the live 30 Hz Kinect, its frames over a
# 100 Mbit/s link (a 1.5 MB RGB-D frame takes 123 ms to send, so most frames are dropped at the
# sender and those that arrive are 0.4 s old): the master constrains on old frames of a static
# scene and the slave still keeps out of the obstacles.
extends: ../paper000_T2_env2.yaml
cloud: {source: kinect, static_cloud: false, rate_hz: 30}
link: {channel: {delay_s: 0.25, jitter_s: 0.005}, frames: {bandwidth_Mbit_s: 100}}
expect:
  reached: true
  collisions: {max: 0}
  max_force_N: {max: 3.3}
