# Fig. 6 in a closed box of flat walls: study 2's biaxial test of the random Table 2 sample
# (elastic/biaxial_flat.yaml) with 300 to 20,000 grains in the same 0.28 m box, three seeds each.
# The box is closed (the platen spans past the side walls: no grain escapes, the cause of the
# disk box's unrest from 10,000 grains, README.md), the side walls and the platen are force
# servos at 50 kPa, and the increment takes 0.5 kPa off: the servos bring the sample to its
# state along its virgin compression, which a load increment would continue plastically
# (README.md, "The flat-walled box"). The grains shrink with the count as in random.yaml, and
# dt, the search skin and the dashpots with them.
#   dssi matrix run experiments/poisson_convergence/random_flat.yaml -o out/poisson_random_flat
name: poisson-convergence-random-flat
scene: ../elastic/biaxial_flat.yaml
needs:
  sample:
    scene: ../elastic/biaxial_flat_sample.yaml
    derive:
      particles[0].random.count: count
      particles[0].random.seed: seed
      particles[0].random.diameter[0]: "0.006 * sqrt(1500 / count)"
      particles[0].random.diameter[1]: "0.009 * sqrt(1500 / count)"
      dt: "5.0e-5 * min(1, sqrt(1500 / count))"
      search.skin: "0.0006 * sqrt(1500 / count)"
      materials.soil.c_n: "800 * sqrt(1500 / count)"
      materials.soil.c_t: "300 * sqrt(1500 / count)"
      materials.boundary.c_n: "800 * sqrt(1500 / count)"
      materials.boundary.c_t: "300 * sqrt(1500 / count)"
axes:
  count: {values: [300, 1000, 3000, 10000, 20000]}
  seed: {values: [1, 2, 3]}
derive:
  particles[0].state.file: sample.state
  dt: "5.0e-5 * min(1, sqrt(1500 / count))"
  search.skin: "0.0006 * sqrt(1500 / count)"
  materials.soil.c_n: "800 * sqrt(1500 / count)"
  materials.soil.c_t: "300 * sqrt(1500 / count)"
  materials.boundary.c_n: "800 * sqrt(1500 / count)"
  materials.boundary.c_t: "300 * sqrt(1500 / count)"
tables:
  - name: convergence
    x: count
    y: [poisson_ratio, young_modulus, poisson_ratio_affine, young_modulus_affine]
    stabilise: {y: poisson_ratio, tolerance: 0.05}
