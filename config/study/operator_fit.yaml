# Simulated operators' parameters fitted on config/study/paper.yaml, Environment I only, by pcavr study calibrate (calibration.md of its output has the fit).
caution_gain: 8.1
depth_sd_scale: 2.54
width_fraction: 0.012
