# A press dataset (pcavr dataset; README, "Datasets"): paper 001's contact task — the simulated
# operator presses the mass-damper-spring plate of scenes/contact_cell.xml, the slave identifies
# the contact (m, b, k) with affRLS at 1 kHz from the noisy wrist F/T force, and the master renders
# the identified model (config/scenarios/paper001_press_env2.yaml). Every episode's plate is drawn
# (randomize.plate_*: m, b, k and its place) with the table, light, camera and start of its world; the contact cell has
# no obstacles and no reach targets, so those ranges draw nothing. Episode i takes environment
# i mod 2 and profile (i / 2) mod 2; its seeds derive from `seed` and i only.
name: press
seed: 1
episodes: 20
scenario: config/scenarios/paper001_press_env2.yaml
set: {}
tasks:
  press:
    scenario: config/scenarios/paper001_press_env2.yaml
    duration_s: 8
environments:
  II: {environment: II}
  I: {environment: I}
operators:
  profiles: [experienced, novice]
record:
  decimation: 1             # the estimator's rate: rows at 1 kHz
randomize:
  enabled: true
  max_redraws: 100
  table_hue_deg: {min: 0, max: 360}
  table_saturation: {min: 0.0, max: 0.3}
  table_value: {min: 0.35, max: 0.75}
  table_texture_contrast: {min: 0.0, max: 0.1}
  light_offset_m: {min: -0.3, max: 0.3}
  light_diffuse: {min: 0.45, max: 0.9}
  camera_offset_m: {min: -0.02, max: 0.02}
  camera_rot_rad: {min: -0.02, max: 0.02}
  start_offset_m: {min: -0.03, max: 0.03}   # S within 2 cm of the plate's top is redrawn
  kinect_noise_scale: {min: 0.8, max: 1.25}
  plate_mass_kg: {min: 0.5, max: 2.0}
  plate_damping_Ns_per_m: {min: 5.0, max: 20.0}
  plate_stiffness_N_per_m: {min: 150.0, max: 600.0}
  plate_offset_m: {min: -0.05, max: 0.05}   # the plate (its support and S with it) x and y on the table
