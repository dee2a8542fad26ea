# Delay sweep, 50 ms round trip, no passivity control: the measured force reflected as it arrives.
extends: press_force.yaml
link: {channel: {delay_s: 0.025}, passivity: none}
expect:                                  # the delayed force loop generates energy and the tool bounces on the plate
  collisions: {max: 0}
  max_force_N: {max: 3.3}
  passivity_energy_min_J: {max: -0.05}
  press_speed_rms_m_per_s: {min: 0.03}
