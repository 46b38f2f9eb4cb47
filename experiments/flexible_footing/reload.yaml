# Study 3's strip footing on a proof-loaded bed: the strip is loaded to 1650 N (the paper's
# larger load), at rest by 0.8 s, unloaded to nothing (0.8-1.0 s), at rest by 1.4 s, and then
# loaded again to 825 or 1650 N (1.4-1.6 s). The settlement from 1.4 s against the elastic
# profile of that load. A rained bed's first loading is its virgin compaction (README.md); after
# one cycle to the largest load, the same loads stay inside the envelope the bed has carried,
# which is how a plate-load test reads a soil's reload modulus.
#   dssi matrix run experiments/flexible_footing/reload.yaml -o out/flexible_footing_reload
name: footing-reload
scene: footing_825.yaml
needs:
  bed:
    scene: ../soil_bed/table2_bed.yaml
    derive:
      particles[1].random.seed: seed
set:
  duration: 2.0
  loads[0].fy:
    - {ramp: {t0: 0.2, t1: 0.4, to: -1650}}
    - {ramp: {t0: 0.8, t1: 1.0, to: 1650}}
    - {ramp: {t0: 1.4, t1: 1.6, to: -825}}
  analysis.settlement.initial_time: 1.4
axes:
  load: {values: [825, 1650]}
  seed: {values: [1, 2, 3]}
derive:
  particles[0].state.file: bed.state
  loads[0].fy[2].ramp.to: "-load"
  analysis.settlement.force: load
tables:
  - {name: reload, x: load, y: [settlement_elastic_peak, settlement_rms_error, settlement_relative_error]}
