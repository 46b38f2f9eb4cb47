# Speed against accuracy (issue 5): the particle count of the study-3 bed against the settlement
# profile's error. The bed of table2_bed.yaml is rained with `count` grains in the same box, their
# diameters scaled by sqrt(3000 / count) so that it fills the same depth; on each, the footing is
# preloaded to 412 N and then loaded by 82.5 N more, as in increment.yaml. The
# error is the RMS of (DEM - elastic) over the increment's elastic peak (docs/performance.md).
# The contact law is Table 2's at every count (a 2D packing's modulus depends on k_n, not on the
# grain size), so every bed has about the same E_2D. Three beds (seeds) per count: the error of
# one bed depends on its fabric under the strip as much as on the count.
#   dssi matrix run experiments/flexible_footing/count.yaml -o out/footing_count
name: footing-count
scene: footing_825.yaml
needs:
  bed:
    scene: ../soil_bed/table2_bed.yaml
    derive:
      particles[1].random.count: count
      particles[1].random.seed: seed
      particles[1].random.diameter[0]: "0.006 * sqrt(3000 / count)"
      particles[1].random.diameter[1]: "0.009 * sqrt(3000 / count)"
      dt: "5.0e-5 * min(1, sqrt(3000 / count))"
set:
  duration: 1.4
  loads[0].fy:
    - {ramp: {t0: 0.2, t1: 0.4, to: -412}}
    - {ramp: {t0: 0.8, t1: 0.9, to: -82.5}}
  analysis.settlement.initial_time: 0.8
  analysis.settlement.force: 82.5
axes:
  count: {values: [750, 1500, 3000, 6000]}
  seed: {values: [1, 2, 3]}
derive:
  particles[0].state.file: bed.state
  # Table 2's dt, shrunk with the grains below 3000 (the critical step goes as the diameter)
  dt: "5.0e-5 * min(1, sqrt(3000 / count))"
tables:
  - {name: count, x: count, y: [settlement_relative_error, settlement_rms_error, wall_time_s]}
