# The papers' claims as bounds on a study summary (paper 000 Fig. 16-17: Environment II reduces
# the mean time to every target by 59-82 % and has fewer collisions). Hold a finished study to them:
#
#   pcavr check --study runs/paper --expect config/study/paper_claims.yaml
#
# With the simulated operators of this testbed they do not all hold (see docs/study.md, "The
# reproduced study, honestly"): the simulated unassisted operator is far faster than the papers'
# subjects, so there is less time for the constraints to save.
expect:
  reach.II.T1.time_reduction_pct: {min: 50}
  reach.II.T2.time_reduction_pct: {min: 50}
  reach.II.T3.time_reduction_pct: {min: 50}
  reach.II.T2.collisions_reduction_pct: {min: 50}
  reach.II.T3.collisions_reduction_pct: {min: 50}
