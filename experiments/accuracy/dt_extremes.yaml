# Stability at the extremes (issue 5): dt from 0.05 to 1.2 of the critical step on a bonded
# lattice with nothing to damp an instability. Up to 0.98 every run finishes with the same mean
# settlement; at 1.05 and 1.2 the blow-up watch stops the run, and the job is marked failed in
# the table with the step, the particles and the likely cause.
#   dssi matrix run experiments/accuracy/dt_extremes.yaml -o out/accuracy_dt_extremes
name: accuracy-dt-extremes
scene: lattice.yaml
axes:
  fraction: {path: accuracy, values: [0.05, 0.25, 0.5, 0.9, 0.98, 1.05, 1.2]}
tables:
  - {name: extremes, x: fraction, y: [mean_settlement, steps]}
