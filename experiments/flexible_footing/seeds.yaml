# Study 3 over five beds: the flexible strip loaded in one shot to 825 N and to 1650 N on the
# Table 2 bed settled from five random packings (seeds 1-5).
#   dssi matrix run experiments/flexible_footing/seeds.yaml -o out/flexible_footing_seeds
# tools/reproduce.py runs it (and seeds_fast.yaml with --fast).
name: flexible-footing-seeds
scene: footing_825.yaml
needs:
  bed:
    scene: ../soil_bed/table2_bed.yaml
    derive:
      particles[1].random.seed: seed
axes:
  load: {values: [825, 1650]}
  seed: {values: [1, 2, 3, 4, 5]}
derive:
  particles[0].state.file: bed.state
  loads[0].fy.ramp.to: "-load"
  # the surface is read once the footing rests on it: its own weight is in the reference
  analysis.settlement.force: load
tables:
  - {name: profile, x: load, y: [settlement_elastic_peak, settlement_rms_error, settlement_relative_error]}
