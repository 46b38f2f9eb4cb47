# Part of the search for what the paper left unstated in study 4 (README.md beside this file):
# one parameter varied about the study's choices, on two beds each.
# The foundation's width: 5 to 30 columns of 10 mm disks (0.05 to 0.3 m; the study's is 0.1 m),
# three rows deep, centred on the bed, at the soil's density (so its mass grows with its width),
# under the same 1650 N.
#   dssi matrix run experiments/rigid_foundation/parameters/width.yaml -o out/parameters/width
name: foundation-width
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
  columns: {path: "particles[1].lattice.columns", values: [5, 10, 20, 30]}
  seed: {values: [1, 2]}
derive:
  particles[0].state.file: bed.state
  particles[1].lattice.origin[0]: "0.305 - 0.005 * columns"
tables:
  - {name: width, x: columns, y: [natural_frequency_fft, natural_frequency_zero_crossings, soil_height]}
