# Study 2 over five samples: the Table 2 sample of 1,500 grains settled from five random
# packings (seeds 1-5), then the biaxial test on each.
#   dssi matrix run experiments/elastic/seeds.yaml -o out/elastic_seeds
# tools/reproduce.py runs it (and seeds_fast.yaml with --fast).
name: elastic-seeds
scene: biaxial.yaml
needs:
  sample:
    scene: biaxial_sample.yaml
    derive:
      particles[3].random.seed: seed
axes:
  seed: {values: [1, 2, 3, 4, 5]}
derive:
  particles[0].state.file: sample.state
tables:
  - {name: constants, x: seed, y: [young_modulus, poisson_ratio, young_modulus_affine, poisson_ratio_affine]}
