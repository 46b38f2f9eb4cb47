# Part of the search for what the paper left unstated in study 4 (README.md beside this file):
# one parameter varied about the study's choices, on two beds each.
# The bed's width: the box 0.4 to 0.9 m wide (the study's is 0.6 m), the grains in proportion so
# that the depth stays about 0.27 m, the foundation centred.
#   dssi matrix run experiments/rigid_foundation/parameters/bed_width.yaml -o out/parameters/bed_width
name: bed-width
scene: ../scene.yaml
needs:
  bed:
    scene: ../../soil_bed/table3_bed.yaml
    derive:
      particles[1].random.seed: seed
      particles[0].box.upper[0]: "0.6 * width_factor"
      particles[1].random.upper[0]: "0.6 * width_factor - 0.0005"
      particles[1].random.count: "round(3000 * width_factor)"
set:
  vtk: null
  analysis.settlement: null
  analysis.mean: {quantity: group.soil.height, from: 0.0, to: 0.04, name: soil_height}
axes:
  width_factor: {values: [0.6667, 1, 1.5]}
  seed: {values: [1, 2]}
derive:
  particles[0].state.file: bed.state
  particles[1].lattice.origin[0]: "0.3 * width_factor - 0.045"
tables:
  - {name: bed_width, x: width_factor, y: [natural_frequency_fft, natural_frequency_zero_crossings, soil_height]}
