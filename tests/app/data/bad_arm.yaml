urdf: models/lwa4d.urdf
controller:
  kp_tsak_per_s: 3
