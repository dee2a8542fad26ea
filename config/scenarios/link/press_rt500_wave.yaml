# Delay sweep, 500 ms round trip, with wave variables (impedance-matched slave) instead of TDPA.
extends: press_force.yaml
link: {channel: {delay_s: 0.25}, passivity: wave, wave_impedance_Ns_per_m: 50.0}
expect:                                  # the press holds still; the wave's position drift stays small
  collisions: {max: 0}
  max_force_N: {max: 3.3}
  press_speed_rms_m_per_s: {max: 0.01}
  link_drift_max_m: {max: 0.01}
