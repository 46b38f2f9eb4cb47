# Part of the search for what the paper left unstated in study 4 (README.md beside this file):
# one parameter varied about the study's choices, on two beds each.
# The foundation's mass: its density times 0.25 to 4 (7.1 to 114 kg per metre; the study's is
# 28.5 kg), its size, stiffness and load as in the study.
#   dssi matrix run experiments/rigid_foundation/parameters/mass.yaml -o out/parameters/mass
name: foundation-mass
scene: ../scene.yaml
needs:
  bed:
    scene: ../../soil_bed/table3_bed.yaml
    derive:
      particles[1].random.seed: seed
set:
  vtk: null
  analysis.settlement: null
  analysis.mean: {quantity: group.soil.height, from: 0.0, to: 0.04, name: soil_height}
axes:
  mass_factor: {values: [0.25, 0.5, 1, 2, 4]}
  seed: {values: [1, 2]}
derive:
  particles[0].state.file: bed.state
  materials.foundation.density: {expr: "12105 * mass_factor", name: foundation_density}
tables:
  - {name: mass, x: mass_factor, y: [natural_frequency_fft, natural_frequency_zero_crossings, soil_height]}
