# The fast variant of unloading.yaml (tools/reproduce.py --fast, and CI): the same chain on a bed
# of 1,000 grains in a box 0.3 m wide, the strip centred on it. Its numbers are its own; they
# are compared with this variant's recorded mean and spread.
name: footing-unloading-fast
scene: footing_825.yaml
needs:
  bed:
    scene: ../soil_bed/table2_bed.yaml
    set:
      particles[0].box.upper: [0.3, 0.4]
      particles[1].random.upper: [0.2995, 0.3]
      particles[1].random.count: 1000
    derive:
      particles[1].random.seed: seed
set:
  duration: 1.4
  particles[1].lattice.origin[0]: 0.105
  loads[0].fy:
    - {ramp: {t0: 0.2, t1: 0.4, to: -825}}
    - {ramp: {t0: 0.8, t1: 0.9, to: 82.5}}
  analysis.settlement.initial_time: 0.8
  analysis.settlement.force: -82.5
  analysis.settlement.center: 0.15
  analysis.settlement.reference: 0.1
axes:
  preload: {values: [825, 1650]}
  seed: {values: [1, 2, 3]}
derive:
  particles[0].state.file: bed.state
  loads[0].fy[0].ramp.to: "-preload"
tables:
  - {name: unloading, x: preload, y: [settlement_elastic_peak, settlement_rms_error, settlement_relative_error]}
