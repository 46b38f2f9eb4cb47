# Fast variant of random.yaml (run in the test suite): 60 and 120 grains, two seeds, and a
# shorter biaxial test. It checks the matrix's plumbing (a prerequisite per count and seed, the
# state file handed on, the convergence table), not the converged values.
name: poisson-convergence-random-fast
scene: ../elastic/biaxial.yaml
needs:
  sample:
    scene: ../elastic/biaxial_sample.yaml
    set: {duration: 0.6, stop.after: 0.2}
    derive:
      particles[3].random.count: count
      particles[3].random.seed: seed
      particles[3].random.diameter[0]: "0.006 * sqrt(1500 / count)"
      particles[3].random.diameter[1]: "0.009 * sqrt(1500 / count)"
axes:
  count: {values: [60, 120]}
  seed: {values: [1, 2, 3]}
derive:
  particles[0].state.file: sample.state
tables:
  - name: convergence
    x: count
    y: [poisson_ratio, young_modulus]
    stabilise: {y: poisson_ratio, tolerance: 0.05}
