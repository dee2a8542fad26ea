# 200 ms round trip with TDPA and its drift compensation: the slave's yield is taken back at up to
# 20 mm/s whenever the observed energy surplus pays for it, so the observer stays >= 0 and the
# slave ends nearer the proxy than without (4.5 mm measured without, 1.0 mm with).
extends: press_force.yaml
link: {channel: {delay_s: 0.1}, passivity: tdpa, drift_return_m_per_s: 0.02}
expect:
  collisions: {max: 0}
  max_force_N: {max: 3.3}
  passivity_energy_min_J: {min: -1.0e-9}
  press_speed_rms_m_per_s: {max: 0.01}
  link_drift_final_m: {max: 0.002}
