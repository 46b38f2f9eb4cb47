# The fast variant of seeds.yaml (tools/reproduce.py --fast, and CI): the same chain on a bed of
# 1,000 grains in a box 0.3 m wide, the footing centred on it, the profile read out to 0.1 m.
# Compared with this variant's own recorded mean and spread.
name: flexible-footing-seeds-fast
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
  particles[1].lattice.origin[0]: 0.105
  analysis.settlement.center: 0.15
  analysis.settlement.reference: 0.1
axes:
  load: {values: [825, 1650]}
  seed: {values: [1, 2, 3, 4, 5]}
derive:
  particles[0].state.file: bed.state
  loads[0].fy.ramp.to: "-load"
  analysis.settlement.force: load
tables:
  - {name: profile, x: load, y: [settlement_elastic_peak, settlement_rms_error, settlement_relative_error]}
