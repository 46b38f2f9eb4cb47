# Study 3's first loading on a wider strip: 30 disks, 0.3 m (the study's is 0.1 m), loaded in one
# shot to 825 or 1650 N on the Table 2 bed (three beds). The bearing capacity of a cohesionless
# soil grows with the width B and the pressure falls as 1 / B, so their ratio falls as 1 / B^2:
# about 9 times below the 0.1 m strip's. The elastic profile's reference distance D = 0.25 m
# (a = 0.15 m; the box's half-width is 0.3 m).
#   dssi matrix run experiments/flexible_footing/wide.yaml -o out/flexible_footing_wide
name: flexible-footing-wide
scene: footing_825.yaml
needs:
  bed:
    scene: ../soil_bed/table2_bed.yaml
    derive:
      particles[1].random.seed: seed
set:
  particles[1].lattice.columns: 30
  particles[1].lattice.origin[0]: 0.155
  analysis.settlement.half_width: 0.15
  analysis.settlement.reference: 0.25
axes:
  load: {values: [825, 1650]}
  seed: {values: [1, 2, 3]}
derive:
  particles[0].state.file: bed.state
  loads[0].fy.ramp.to: "-load"
  # the surface is read once the footing rests on it: its own weight (279.9 N) is in the reference
  analysis.settlement.force: load
tables:
  - {name: profile, x: load, y: [settlement_elastic_peak, settlement_rms_error, settlement_relative_error]}
