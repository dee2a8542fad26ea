# Bounds no study can meet, for the check tests (pcavr check --study DIR --expect THIS).
expect:
  reach.II.T1.time_mean_s: {max: 0.001}
