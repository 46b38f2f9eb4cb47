# The fast variant of matrix.yaml (tools/reproduce.py --fast, and CI): ratios 1, 20 and 100 on
# three beds of 1,000 grains in a box 0.3 m wide, the foundation centred on it. Compared with
# this variant's own recorded mean and spread.
name: stiffness-ratio-fast
scene: ../rigid_foundation/scene.yaml
needs:
  bed:
    scene: ../soil_bed/table3_bed.yaml
    set:
      particles[0].box.upper: [0.3, 0.4]
      particles[1].random.upper: [0.2995, 0.3]
      particles[1].random.count: 1000
    derive:
      particles[1].random.seed: seed
set:
  vtk: null
  particles[1].lattice.origin[0]: 0.105
  analysis.settlement: null
  analysis.mean: {quantity: group.foundation.uy, from: 0.8, to: 1.5, name: settlement}
axes:
  ratio: {values: [1, 20, 100]}
  seed: {values: [1, 2, 3]}
derive:
  particles[0].state.file: bed.state
  materials.foundation.k_n: {expr: "ratio * scene.materials.soil.k_n", name: k_foundation}
  materials.foundation.k_t: "ratio * scene.materials.soil.k_t"
  materials.foundation.c_n: "500 * sqrt(ratio / 20)"
  dt: "3.0e-5 * min(1, sqrt(20 / ratio))"
tables:
  - {name: stiffness, x: ratio, y: [natural_frequency_fft, natural_frequency_zero_crossings, damping_ratio, settlement]}
