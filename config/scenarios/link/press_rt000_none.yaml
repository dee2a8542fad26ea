# Delay sweep, 0 ms round trip, no passivity control: the measured force reflected as it arrives.
extends: press_force.yaml
link: {channel: {delay_s: 0.0}, passivity: none}
expect:                                  # the ideal link: a still, accurate press
  reached: true
  collisions: {max: 0}
  max_force_N: {max: 3.3}
  press_speed_rms_m_per_s: {max: 0.01}
