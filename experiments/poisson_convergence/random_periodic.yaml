# Fig. 6 on the representative sample: study 2's random Table 2 soil in a cell periodic on both
# axes (elastic/periodic_sample.yaml, then elastic/periodic_biaxial.yaml: 50 kPa on both axes,
# then 0.5 kPa more on y with sigma_xx held), 300 to 20,000 grains in the same cell, three seeds
# each. No walls, no platen, no gravity: nothing for a grain to escape through, and no surface
# layer. The grains shrink with the count (6-9 mm at 1,500, scaled by sqrt(1500 / count)), and dt,
# the skin and the dashpots scale as in random.yaml. The settling target stays 1e-6 J (rattlers
# left out), under 1e-4 of the increment's work, which does not shrink with the grains.
#   dssi matrix run experiments/poisson_convergence/random_periodic.yaml -o out/poisson_random_periodic
name: poisson-convergence-random-periodic
scene: ../elastic/periodic_biaxial.yaml
needs:
  sample:
    scene: ../elastic/periodic_sample.yaml
    derive:
      particles[0].random.count: count
      particles[0].random.seed: seed
      particles[0].random.diameter[0]: "0.006 * sqrt(1500 / count)"
      particles[0].random.diameter[1]: "0.009 * sqrt(1500 / count)"
      dt: "5.0e-5 * min(1, sqrt(1500 / count))"
      search.skin: "0.0006 * sqrt(1500 / count)"
      materials.soil.c_n: "800 * sqrt(1500 / count)"
      materials.soil.c_t: "300 * sqrt(1500 / count)"
axes:
  count: {values: [300, 1000, 3000, 10000, 20000]}
  seed: {values: [1, 2, 3]}
derive:
  particles[0].state.file: sample.state
  dt: "5.0e-5 * min(1, sqrt(1500 / count))"
  search.skin: "0.0006 * sqrt(1500 / count)"
  materials.soil.c_n: "800 * sqrt(1500 / count)"
  materials.soil.c_t: "300 * sqrt(1500 / count)"
tables:
  - name: convergence
    x: count
    y: [poisson_ratio, young_modulus]
    stabilise: {y: poisson_ratio, tolerance: 0.05}
