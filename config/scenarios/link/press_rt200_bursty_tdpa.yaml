# 200 ms round trip with 20 ms jitter and bursty loss (Gilbert-Elliott: 2 % of packets start a
# burst, bursts last 5 packets on average), with TDPA: the energies cross as running totals, so
# lost and reordered packets cost nothing but freshness.
extends: press_force.yaml
link:
  channel:
    delay_s: 0.1
    jitter_s: 0.02
    loss: {model: gilbert_elliott, p_good_to_bad: 0.02, p_bad_to_good: 0.2, loss_good: 0.0, loss_bad: 1.0}
  passivity: tdpa
expect:
  collisions: {max: 0}
  max_force_N: {max: 3.3}
  passivity_energy_min_J: {min: -1.0e-9}
  press_speed_rms_m_per_s: {max: 0.01}
