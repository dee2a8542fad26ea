# Delay sweep, 100 ms round trip, with the time-domain passivity approach (TDPA).
extends: press_force.yaml
link: {channel: {delay_s: 0.05}, passivity: tdpa}
expect:                                  # both observers stay >= 0 (to round-off) and the press holds still
  collisions: {max: 0}
  max_force_N: {max: 3.3}
  passivity_energy_min_J: {min: -1.0e-9}
  press_speed_rms_m_per_s: {max: 0.01}
  link_drift_max_m: {max: 0.01}
