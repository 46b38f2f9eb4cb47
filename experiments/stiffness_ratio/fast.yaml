# Fast variant of the stiffness-ratio matrix (run in the test suite): the foundation's own
# contact stiffness at 1 to 100 times the soil's, in the three-disk column of column.yaml.
#   dssi matrix run experiments/stiffness_ratio/fast.yaml -o out/stiffness_ratio_fast
name: stiffness-ratio-fast
scene: column.yaml
axes:
  ratio: {values: [1, 2, 5, 10, 20, 50, 100]}
derive:
  materials.foundation.k_n: {expr: "ratio * scene.materials.soil.k_n", name: k_foundation}
tables:
  - {name: stiffness, x: ratio, y: [natural_frequency_fft, natural_frequency_zero_crossings, settlement]}
