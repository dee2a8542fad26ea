# The simulated Schunk LWA 4D and its tool-tracking controller (SI units).
# Fast preset: the same arm with joints 3x faster than the real LWA 4D (about 75 deg/s on
# joints 1-5), for scenarios where the operator, not the arm, should set the pace.
urdf: models/lwa4d.urdf
controller:
  kp_task_per_s: 12.0
  kp_orientation_per_s: 6.0
  max_tool_speed_m_per_s: 0.35
  dls_damping_m: 0.03
  null_gain_per_s: 1.0
  joint_kp_per_s2: 900.0
  joint_kd_per_s: 60.0
  velocity_limit_scale: 3.0
  velocity_margin: 0.95
  max_joint_accel_rad_per_s2: 20.0
  position_margin_rad: 0.05
  posture_rad: [-0.8787, 0.8235, -0.3596, 1.8777, 0.5309, 0.5358, 1.5451]  # the home pose
