# The fast variant of seeds.yaml (tools/reproduce.py --fast, and CI): 500 grains three times the
# area of study 2's (diameters 10.4-15.6 mm) in the same box, settled for at most 1 s. Compared
# with this variant's own recorded mean and spread.
name: elastic-seeds-fast
scene: biaxial.yaml
needs:
  sample:
    scene: biaxial_sample.yaml
    set:
      duration: 1.0
      particles[3].random.count: 500
      particles[3].random.diameter: [0.0104, 0.0156]
    derive:
      particles[3].random.seed: seed
axes:
  seed: {values: [1, 2, 3, 4, 5]}
derive:
  particles[0].state.file: sample.state
tables:
  - {name: constants, x: seed, y: [young_modulus, poisson_ratio, young_modulus_affine, poisson_ratio_affine]}
