# Study 3's one-shot load against the slab's thickness t, the paper's unstated choice. The paper
# gives its loads in N and its densities per volume, so a thicker slab weighs more and the strip
# carries p = F / (B t). The load's ratio to what the bed can bear, p / (gamma B), falls as 1 / t;
# the elastic settlement does not change (E_2D is k_n over the slab's thickness, so
# p / E_2D = F / (B k_n)). Each bed is rained at its own thickness. Kept as at t = 1 m:
# - the contact damping ratio (c_n, c_t scaled by sqrt(t) with the masses);
# - the times of the footing's landing, the ramp and the reading (scaled by sqrt(t), as every
#   period of the bed is);
# - the footing's weight (its density over t: 93.3 N, the same share of the load as at t = 1).
# t = 1 m is seeds.yaml's first three beds.
#   dssi matrix run experiments/flexible_footing/thickness.yaml -o out/flexible_footing_thickness
name: footing-thickness
scene: footing_825.yaml
needs:
  bed:
    scene: ../soil_bed/table2_bed.yaml
    derive:
      particles[1].random.seed: seed
      thickness: thickness
      duration: "3.0 * sqrt(thickness)"
      stop.after: "0.3 * sqrt(thickness)"
      materials.soil.c_n: "800 * sqrt(thickness)"
      materials.soil.c_t: "300 * sqrt(thickness)"
      materials.boundary.c_n: "800 * sqrt(thickness)"
      materials.boundary.c_t: "300 * sqrt(thickness)"
      pairs[0].c_n: "800 * sqrt(thickness)"
      pairs[0].c_t: "300 * sqrt(thickness)"
axes:
  thickness: {values: [1, 3, 10]}
  load: {values: [825, 1650]}
  seed: {values: [1, 2, 3]}
derive:
  particles[0].state.file: bed.state
  thickness: thickness
  duration: "0.8 * sqrt(thickness)"
  materials.soil.c_n: "800 * sqrt(thickness)"
  materials.soil.c_t: "300 * sqrt(thickness)"
  materials.boundary.c_n: "800 * sqrt(thickness)"
  materials.boundary.c_t: "300 * sqrt(thickness)"
  materials.footing.c_n: "800 * sqrt(thickness)"
  materials.footing.c_t: "300 * sqrt(thickness)"
  materials.footing.density: "12105 / thickness"
  pairs[0].c_n: "800 * sqrt(thickness)"
  pairs[0].c_t: "300 * sqrt(thickness)"
  loads[0].fy.ramp.t0: "0.2 * sqrt(thickness)"
  loads[0].fy.ramp.t1: "0.4 * sqrt(thickness)"
  loads[0].fy.ramp.to: "-load"
  analysis.settlement.initial_time: "0.2 * sqrt(thickness)"
  analysis.settlement.force: load
  analysis.settlement.young_2d: "1.6e7 / thickness"
tables:
  - {name: profile, x: load, y: [settlement_elastic_peak, settlement_rms_error, settlement_relative_error], by: [thickness]}
