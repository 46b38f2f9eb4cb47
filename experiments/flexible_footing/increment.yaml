# Study 3 as an elastic increment: the footing is first loaded to a preload P0 (which compacts
# the loose surface and, at 1650 N, exceeds the bearing capacity of the 0.1 m strip), held until
# the bed is static, then loaded by a further 10 % of 825 N. The settlement profile of that
# increment is compared with the elastic strip solution for 82.5 N, with study 2's E_2D.
#   dssi run experiments/soil_bed/table2_bed.yaml -o out/soil_bed/table2      # not needed: the matrix
#   dssi matrix run experiments/flexible_footing/increment.yaml -o out/footing_increment
name: footing-increment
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
    - {ramp: {t0: 0.8, t1: 0.9, to: -82.5}}
  analysis.settlement.initial_time: 0.8
  analysis.settlement.force: 82.5
axes:
  preload: {values: [0, 206, 412, 825, 1650]}
  seed: {values: [1, 2, 3, 4, 5]}           # five beds (settled from five random packings)
derive:
  particles[0].state.file: bed.state
  loads[0].fy[0].ramp.to: "-preload"
tables:
  - {name: increment, x: preload, y: [settlement_elastic_peak, settlement_rms_error, settlement_relative_error]}
