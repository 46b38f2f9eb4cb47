# Study 4 over five beds: the Table 3 bed settled from five random packings (seeds 1-5), the
# rigid foundation loaded on each. The natural frequency is reported as mean and spread.
#   dssi matrix run experiments/rigid_foundation/seeds.yaml -o out/rigid_foundation_seeds
# tools/reproduce.py runs it (and seeds_fast.yaml with --fast).
name: rigid-foundation-seeds
scene: scene.yaml
needs:
  bed:
    scene: ../soil_bed/table3_bed.yaml
    derive:
      particles[1].random.seed: seed
set:
  vtk: null
axes:
  seed: {values: [1, 2, 3, 4, 5]}
derive:
  particles[0].state.file: bed.state
tables:
  - {name: frequency, x: seed, y: [natural_frequency_fft, natural_frequency_zero_crossings, damping_ratio]}
