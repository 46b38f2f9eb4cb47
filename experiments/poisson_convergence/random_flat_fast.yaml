# The fast variant of random_flat.yaml (tools/reproduce.py --fast, and CI): 150 and 300 grains,
# three seeds, the hold cut to 0.5 s. Its numbers are its own (few grains across the box); they
# are compared with this variant's recorded mean and spread.
name: poisson-convergence-random-flat-fast
scene: ../elastic/biaxial_flat.yaml
needs:
  sample:
    scene: ../elastic/biaxial_flat_sample.yaml
    set: {duration: 0.6, stop.after: 0.2}
    derive:
      particles[0].random.count: count
      particles[0].random.seed: seed
      particles[0].random.diameter[0]: "0.006 * sqrt(1500 / count)"
      particles[0].random.diameter[1]: "0.009 * sqrt(1500 / count)"
set:
  duration: 1.0
  walls[3].servo.force[1].ramp.t0: 0.5
  walls[3].servo.force[1].ramp.t1: 0.6
  analysis.elastic.initial_time: 0.5
axes:
  count: {values: [150, 300]}
  seed: {values: [1, 2, 3]}
derive:
  particles[0].state.file: sample.state
tables:
  - name: convergence
    x: count
    y: [poisson_ratio, young_modulus]
    stabilise: {y: poisson_ratio, tolerance: 0.05}
