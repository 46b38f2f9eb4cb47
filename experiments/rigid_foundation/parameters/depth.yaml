# Part of the search for what the paper left unstated in study 4 (README.md beside this file):
# one parameter varied about the study's choices, on two beds each.
# The bed's depth: 1,500 to 3,750 grains in the 0.6 m box (about 0.13 to 0.34 m deep; the
# study's 3,000 make 0.27 m), rained from a loose packing 0.02 + 0.4 count / 3000 m high (the
# study's 0.42 m; 4,000 grains do not fit below the box's top).
#   dssi matrix run experiments/rigid_foundation/parameters/depth.yaml -o out/parameters/depth
name: bed-depth
scene: ../scene.yaml
needs:
  bed:
    scene: ../../soil_bed/table3_bed.yaml
    derive:
      particles[1].random.seed: seed
      particles[1].random.count: count
      particles[1].random.upper[1]: "0.02 + 0.4 * count / 3000"
set:
  vtk: null
  analysis.settlement: null
  analysis.mean: {quantity: group.soil.height, from: 0.0, to: 0.04, name: soil_height}
axes:
  count: {values: [1500, 2250, 2450, 3000, 3750]}
  seed: {values: [1, 2]}
derive:
  particles[0].state.file: bed.state
tables:
  - {name: depth, x: count, y: [natural_frequency_fft, natural_frequency_zero_crossings, soil_height]}
