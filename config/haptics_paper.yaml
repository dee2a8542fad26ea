# The papers' literal values (paper 000 section 4: R_f = 0.001 m, K = 10, B = 0.1, R_l = 0.05 m,
# N_max = 5), read in SI units: K = 10 N/m, B = 0.1 N s/m. gamma, lambda and A_F are not given in
# either paper; they are the default's. On Kinect clouds this preset is soft (1 mm -> 0.01 N) and
# its 1 mm detection radius sees almost no points around the proxy (the contact normal then falls
# back to the nearest point's); the no-penetration guarantee is unaffected. See docs/constraints.md ("Parameters").
tick_s: 0.001
regional:
  tool_radius_m: 0.010
  detection_radius_m: 0.001     # R_f
  clearance_m: 0.001            # RR = R_f (paper 000: "RR is the pre-set value of R_f")
  stiffness_N_per_m: 10.0       # K
  damping_N_s_per_m: 0.1        # B
  velocity_time_constant_s: 0.0 # V_HIP as the papers write it: the one-tick difference
  surface_noise_m: 0.0          # the spring pulls to the god-object proxy only
  frame_time_constant_s: 0.0
  target_forbidden: true
  seen_free_space:
    mode: off                   # the papers constrain the tool by the points alone
guidance:
  method: laff
  influence_radius_m: 0.05      # R_l
  prediction_steps: 5           # N_max
  gamma_per_m: 100.0
  lambda_per_m2: 30.0
  gain_N_m: 0.04
device:
  smoothing: false              # the papers render the raw force
