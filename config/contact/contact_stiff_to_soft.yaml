# Contact scenario: a stiff object swapped for a soft one, then a heavier plate.
# The arm presses the MDS plate of scenes/contact_cell.xml; at 6 s k drops 3000 -> 300 N/m,
# at 10 s the mass rises 1 -> 3 kg. Run: pcavr estimate config/contact/contact_stiff_to_soft.yaml --out runs/contact2
name: contact_stiff_to_soft
scene: scenes/contact_cell.xml
arm: config/arm_fast.yaml
seed: 1
duration_s: 14.0
plate: {mass_kg: 1.0, damping_Ns_per_m: 10.0, stiffness_N_per_m: 3000.0}
events:
  - {t_s: 6.0, stiffness_N_per_m: 300.0}
  - {t_s: 10.0, mass_kg: 3.0}
motion:
  hold_s: 0.5
  start_gap_m: 0.003
  approach_speed_m_per_s: 0.003   # slow touch: the onset reference is offset by ~ b v / k
  press_speed_m_per_s: 0.02
  press_depth_m: 0.012
  fade_in_s: 0.5
  frequencies_hz: [0.7, 1.9, 3.7]
  amplitudes_m: [0.004, 0.002, 0.001]
  phases_rad: [0.0, 1.0, 2.0]
measurement:
  encoder_counts_per_rev: 524288   # 19-bit
  ft_noise_N: 0.05
  ft_resolution_N: 0.02
  filter_cutoff_hz: 20.0
  onset_force_N: 1.0
  onset_samples: 5
  touch_force_N: 0.2
  release_force_N: 0.3
estimators:
  rate_hz: 1000               # every 1 kHz sample (lower rates decimate after the filter)
  ewrls:
    lambda: 0.98              # the lambda affRLS settles to
  bsls:
    window: 100               # (1 + lambda) / (1 - lambda) = 99: same effective sample count as EWRLS(0.98)
  affrls:
    window: 10                # L
    beta_factor: 5.0          # paper: 4-6
    lambda_reset: 0.9
    lambda_max: 0.98
    variance_floor_N2: 0.0025 # ft_noise_N^2
    variance_samples: 200
render:
  force_scale: 0.05
  device: geomagic_touch
