# Study 6 over five beds: the Table 3 bed settled from five random packings (seeds 1-5), the
# foundation excited on each. The steady response is reported as mean and spread.
#   dssi matrix run experiments/small_excitation/seeds.yaml -o out/small_excitation_seeds
# tools/reproduce.py runs it (and seeds_fast.yaml with --fast).
name: small-excitation-seeds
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
  - {name: steady, x: seed, y: [steady_frequency, steady_amplitude, steady_phase]}
