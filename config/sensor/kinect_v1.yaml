# Synthetic Kinect v1 and the papers' cloud pipeline (src/sensor/frame_pipeline.hpp). SI units.
kinect:
  camera: kinect          # MuJoCo camera of the scene
  width: 640
  height: 480
  rate_hz: 30.0
  noise:
    enabled: true         # false: clean rendered depth (range limits only)
    min_range_m: 0.5
    max_range_m: 4.0
    quantise: true        # 1/8-px disparity steps, z = b f / d
    baseline_m: 0.075
    focal_px: 580.0
    subpixel: 8.0
    sigma_a_m: 0.0012     # sigma_z(z) = a + b (z - z0)^2 (Nguyen, Izadi & Lovell 2012)
    sigma_b_per_m: 0.0019
    sigma_z0_m: 0.4
    lateral_sigma_px: 0.8
    edge_jump_m: 0.05
    edge_dropout_prob: 0.7
    grazing_deg: 78.0
hole_fill:                # small dropouts filled before the cloud (docs/sensor.md, "Hole filling")
  method: far_side        # far_side (farther side at a depth edge) | inpaint (cv::inpaint) | off
  max_hole_px: 4          # wider holes (along both the row and the column) stay holes
  edge_jump_m: 0.02       # sides further apart than this (slopes continued) are a depth edge
  inpaint_algorithm: telea  # inpaint only: telea | ns
  inpaint_radius_px: 3.0  # inpaint only
workspace_min_base_m: [-0.6, -0.7, -0.4]   # the papers' workspace (pass-through box)
workspace_max_base_m: [0.4, 0.4, 0.2]
median_bin_m: 0.01        # 5x5x5 median: 5x5 px by 5 depth bins of 1 cm
median_min_support: 5
threads: 1                # noise model and median threads (same result); the loop keeps two frames in flight instead
ground_truth: true        # check every frame against MuJoCo (the closed loop turns this off)
self_filter: model        # model (link geometry + margin) | ids (exact, simulation) | none
self_filter_margin_m: 0.02
touch_sigma_m: 0.0005     # error of touching the marker centre with the tool (per axis)
touch_yaw_sigma_deg: 0.0
refine_marker_with_depth: false
marker_side_m: 0.100
marker_id: 0
segmentation:             # paper 000: hue (HSV) classes; yellow targets, the others obstacles
  classes: [red, green, blue, yellow]
  hue_deg: [0, 120, 235, 55]
  tolerance_deg: [15, 20, 20, 10]
  target_classes: [yellow]
  min_saturation: 0.55    # the brown table (0.39), grey arm and white plate carry no class
  min_value: 0.08
  connect_m: 0.015
  min_points: 30
