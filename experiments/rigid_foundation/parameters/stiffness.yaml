# Part of the search for what the paper left unstated in study 4 (README.md beside this file):
# one parameter varied about the study's choices, on two beds each.
# The soil's stiffness: every contact stiffness times 0.5 to 4 (the soil's k_n 4.5e5 to 3.6e6
# N/m; the study's is 9e5), in the bed's settling and in the loaded scene, the foundation kept 20
# times the soil and every dashpot scaled by sqrt(factor) so that the damping ratios stay the
# study's. dt stays 3e-5 s (0.236 of critical at factor 1, 0.47 at 4).
#   dssi matrix run experiments/rigid_foundation/parameters/stiffness.yaml -o out/parameters/stiffness
name: soil-stiffness
scene: ../scene.yaml
needs:
  bed:
    scene: ../../soil_bed/table3_bed.yaml
    derive:
      particles[1].random.seed: seed
      materials.soil.k_n: "9.0e5 * factor"
      materials.soil.k_t: "1.9e5 * factor"
      materials.soil.c_n: "400 * sqrt(factor)"
      materials.soil.c_t: "150 * sqrt(factor)"
      pairs[0].k_n: "9.0e5 * factor"
      pairs[0].k_t: "1.9e5 * factor"
      pairs[0].c_n: "400 * sqrt(factor)"
      pairs[0].c_t: "150 * sqrt(factor)"
set:
  vtk: null
  analysis.settlement: null
  analysis.mean: {quantity: group.soil.height, from: 0.0, to: 0.04, name: soil_height}
axes:
  factor: {values: [0.5, 1, 1.5, 2, 4]}
  seed: {values: [1, 2]}
derive:
  particles[0].state.file: bed.state
  materials.soil.k_n: {expr: "9.0e5 * factor", name: soil_k_n}
  materials.soil.k_t: "1.9e5 * factor"
  materials.soil.c_n: "50 * sqrt(factor)"
  materials.soil.c_t: "54 * sqrt(factor)"
  materials.foundation.k_n: "1.8e7 * factor"
  materials.foundation.k_t: "3.8e6 * factor"
  materials.foundation.c_n: "500 * sqrt(factor)"
  materials.foundation.c_t: "54 * sqrt(factor)"
  pairs[0].k_n: "9.0e5 * factor"
  pairs[0].k_t: "1.9e5 * factor"
  pairs[0].c_n: "50 * sqrt(factor)"
  pairs[0].c_t: "54 * sqrt(factor)"
  pairs[1].k_n: "9.0e5 * factor"
  pairs[1].k_t: "1.9e5 * factor"
  pairs[1].c_n: "50 * sqrt(factor)"
  pairs[1].c_t: "54 * sqrt(factor)"
tables:
  - {name: stiffness, x: factor, y: [natural_frequency_fft, natural_frequency_zero_crossings, soil_height]}
