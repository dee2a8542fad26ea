# Calibration of the simulated operators on unassisted trials only (issue: operators that
# predict). The three free parameters of the operator (src/operator/simulated_operator.hpp,
# OperatorFit) are fitted so that paper 000's Environment I (visual feedback only) gives the
# published mean times to T1, T2, T3 (Fig. 17); every other number of the study is a prediction.
# The simulated time is the mean over the reached trials (as the papers' and the study's means
# are); the fraction of trials that missed is added to the objective (miss_penalty).
#
#   pcavr study calibrate config/study/calibrate.yaml --out runs/calibrate   # writes config/study/operator_fit.yaml
#   pcavr study config/study/paper.yaml --out runs/paper                     # the study with the fitted operators
study: config/study/paper.yaml
environment: I
set:                          # the fit's runs: the study's own Environment I trials (10 operators x 10 repetitions per target)
  repetitions: 10
targets: [target_T1, target_T2, target_T3]
published_s: [11.29, 21.87, 25.1]
caution_gain: [6.0, 8.5]      # search bounds around the previous fit (6.7 / 2.74 / 0.0156, before the operator took
depth_sd_scale: [2.0, 3.0]    # the route its steering law makes quickest; that fit had itself started from
width_fraction: [0.010, 0.015] # 5.52 / 3.17 / 0.0168 and wider searches: docs/study.md)
start:                        # the search's first point: the best of a first search with this model
  caution_gain: 7.62          # (12 evaluations from 6.7 / 2.74 / 0.012 inside [5.5, 8] x [2.3, 3.5] x
  depth_sd_scale: 2.34        # [0.009, 0.016]), before its corrections went up before across a
  width_fraction: 0.0123      # target's side and its last route pass ended nearest the goal
miss_penalty: 1.0
evaluations: 10
write: config/study/operator_fit.yaml
