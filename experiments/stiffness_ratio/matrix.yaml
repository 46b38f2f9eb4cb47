# Stiffness ratio of the foundation of study 4 to the soil (the paper's rigid foundation is 20
# times stiffer than its soil): 1 to 100 times the Table 3 soil's contact stiffness, for the
# block's own (bonded) contacts. The foundation-soil contacts keep the soil's stiffness (the
# scene's explicit pair), so the ratio changes how rigid the block is, not the interface.
#   dssi matrix run experiments/stiffness_ratio/matrix.yaml -o out/stiffness_ratio
# The block's dashpots scale with sqrt(ratio) so that its own damping ratio stays that of the
# scene (ratio 20), and dt with 1 / sqrt(ratio) above 20 so that dt / critical stays the scene's.
name: stiffness-ratio
scene: ../rigid_foundation/scene.yaml
needs:
  bed:
    scene: ../soil_bed/table3_bed.yaml
    derive:
      particles[1].random.seed: seed
set:
  vtk: null                  # no VTK frames
  # the loaded bed keeps creeping (type A rolling resistance, see docs/results.md): its slow sinking
  # outweighs the 8 Hz ringing in the spectrum unless the search starts above it
  analysis.natural_frequency.min_frequency: 4
  # settlement: the foundation's mean displacement after the load ramp, through what is left of
  # the free vibration
  analysis.mean: {quantity: group.foundation.uy, from: 0.8, to: 1.5, name: settlement}
axes:
  ratio: {values: [1, 2, 5, 10, 20, 50, 100]}
  seed: {values: [1, 2, 3]}            # three beds (settled from three random packings)
derive:
  particles[0].state.file: bed.state
  materials.foundation.k_n: {expr: "ratio * scene.materials.soil.k_n", name: k_foundation}
  materials.foundation.k_t: "ratio * scene.materials.soil.k_t"
  materials.foundation.c_n: "500 * sqrt(ratio / 20)"
  dt: "3.0e-5 * min(1, sqrt(20 / ratio))"
tables:
  - {name: stiffness, x: ratio, y: [natural_frequency_fft, natural_frequency_zero_crossings, damping_ratio, settlement]}
