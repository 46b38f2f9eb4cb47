# Study 3's strip footing unloaded: loaded to a preload of 825 or 1650 N (the paper's loads), at
# rest by 0.8 s, then 82.5 N taken off; the rebound of the surface from 0.8 s against the elastic
# profile of -82.5 N. The mirror of increment.yaml: a first loading compacts the loose surface
# plastically (README.md), and what a plastic path answers elastically is an unloading (the
# flat-walled box of ../poisson_convergence/README.md).
#   dssi matrix run experiments/flexible_footing/unloading.yaml -o out/flexible_footing_unloading
name: footing-unloading
scene: footing_825.yaml
needs:
  bed:
    scene: ../soil_bed/table2_bed.yaml
    derive:
      particles[1].random.seed: seed
set:
  duration: 1.4
  loads[0].fy:
    - {ramp: {t0: 0.2, t1: 0.4, to: -825}}
    - {ramp: {t0: 0.8, t1: 0.9, to: 82.5}}
  analysis.settlement.initial_time: 0.8
  analysis.settlement.force: -82.5
axes:
  preload: {values: [825, 1650]}
  seed: {values: [1, 2, 3]}
derive:
  particles[0].state.file: bed.state
  loads[0].fy[0].ramp.to: "-preload"
tables:
  - {name: unloading, x: preload, y: [settlement_elastic_peak, settlement_rms_error, settlement_relative_error]}
