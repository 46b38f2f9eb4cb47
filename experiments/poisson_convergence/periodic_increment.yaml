# Is the biaxial increment elastic? One periodic sample (3,000 grains, seed 3, as in
# random_periodic.yaml) tested with increments of 0.05, 0.5 and 5 kPa on sigma_yy, and with 0.05
# and 0.5 kPa taken off: where E and nu do not depend on the increment, the response is linear;
# where loading and unloading agree, it is elastic (a plastic path answers a load increment
# softly and an unloading stiffly: the flat-walled box, README.md).
#   dssi matrix run experiments/poisson_convergence/periodic_increment.yaml -o out/periodic_increment
name: periodic-increment
scene: ../elastic/periodic_biaxial.yaml
needs:
  sample:
    scene: ../elastic/periodic_sample.yaml
    set:
      particles[0].random.count: 3000
      particles[0].random.seed: 3
    derive:
      particles[0].random.diameter[0]: "0.006 * sqrt(1500 / 3000)"
      particles[0].random.diameter[1]: "0.009 * sqrt(1500 / 3000)"
      dt: "5.0e-5 * sqrt(1500 / 3000)"
      search.skin: "0.0006 * sqrt(1500 / 3000)"
      materials.soil.c_n: "800 * sqrt(1500 / 3000)"
      materials.soil.c_t: "300 * sqrt(1500 / 3000)"
axes:
  increment: {values: [-500, -50, 50, 500, 5000]}
derive:
  particles[0].state.file: sample.state
  periodic.y.stress[1].ramp.to: increment
  dt: "5.0e-5 * sqrt(1500 / 3000)"
  search.skin: "0.0006 * sqrt(1500 / 3000)"
  materials.soil.c_n: "800 * sqrt(1500 / 3000)"
  materials.soil.c_t: "300 * sqrt(1500 / 3000)"
tables:
  - name: increment
    x: increment
    y: [poisson_ratio, young_modulus, cell_strain_y]
