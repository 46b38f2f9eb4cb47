# Fig. 6, the Poisson ratio's stabilisation with the particle count: study 2's biaxial test of
# the random Table 2 soil sample (elastic/biaxial.yaml) with 100 to 20,000 grains in the same
# 0.28 m box, three seeds each. The grains shrink with the count (diameters 6-9 mm at 1500,
# scaled by sqrt(1500 / count)), so the sample's size and the stresses stay those of study 2;
# dt, the search skin and the dashpots scale with the grain size: the critical step goes with
# sqrt(m / k), and c ~ sqrt(k m) keeps every contact's damping ratio that of study 2 (with fixed
# dashpots the 20,000-grain sample's contacts would be damped at zeta = 0.83, and its critical
# step 30 % shorter still).
#   dssi matrix run experiments/poisson_convergence/random.yaml -o out/poisson_random
name: poisson-convergence-random
scene: ../elastic/biaxial.yaml
needs:
  sample:
    scene: ../elastic/biaxial_sample.yaml
    derive:
      particles[3].random.count: count
      particles[3].random.seed: seed
      particles[3].random.diameter[0]: "0.006 * sqrt(1500 / count)"
      particles[3].random.diameter[1]: "0.009 * sqrt(1500 / count)"
      dt: "5.0e-5 * min(1, sqrt(1500 / count))"
      search.skin: "0.0006 * sqrt(1500 / count)"
      materials.soil.c_n: "800 * sqrt(1500 / count)"
      materials.soil.c_t: "300 * sqrt(1500 / count)"
      materials.boundary.c_n: "800 * sqrt(1500 / count)"
      materials.boundary.c_t: "300 * sqrt(1500 / count)"
axes:
  count: {values: [100, 300, 1000, 3000, 10000, 20000]}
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
