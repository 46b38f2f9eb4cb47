# The fast variant of random_periodic.yaml (tools/reproduce.py --fast, and CI): 150 and 300
# grains, three seeds, a shorter settling (at most 1 s) and test.
name: poisson-convergence-random-periodic-fast
scene: ../elastic/periodic_biaxial.yaml
needs:
  sample:
    scene: ../elastic/periodic_sample.yaml
    set: {duration: 1.0}
    derive:
      particles[0].random.count: count
      particles[0].random.seed: seed
      particles[0].random.diameter[0]: "0.006 * sqrt(1500 / count)"
      particles[0].random.diameter[1]: "0.009 * sqrt(1500 / count)"
axes:
  count: {values: [150, 300]}
  seed: {values: [1, 2, 3]}
set: {duration: 0.3}
derive:
  particles[0].state.file: sample.state
tables:
  - name: convergence
    x: count
    y: [poisson_ratio, young_modulus]
    stabilise: {y: poisson_ratio, tolerance: 0.05}
