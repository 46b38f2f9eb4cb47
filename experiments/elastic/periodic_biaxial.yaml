# Study 2's biaxial test on the sample of periodic_sample.yaml, in its periodic cell: the servo
# holds both axes at 50 kPa, then raises sigma_yy by 0.5 kPa (ramped over 0.1 s from 0.05 s,
# then held while the dashpots settle it) with sigma_xx held: the paper's increment on top with a
# constant confinement, without walls or a platen. E and nu come from the cell's strains and
# stresses between 0.05 s and the end (analysis elastic_cell).
# Why 0.5 kPa and not the walled test's 5 kPa: on this isotropic sample 5 kPa is not elastic. On
# one 3,000-grain sample (seed 3; poisson_convergence/periodic_increment.yaml) 5 kPa gave
# E = 5.016e6 Pa, nu = 0.5167; 0.5 kPa gave 8.847e6, 0.3854; 0.05 kPa 8.859e6, 0.3834: the
# response is linear up to 0.5 kPa (E within 0.14 %, nu within 0.5 %), and at 5 kPa (a tenth
# of the confinement, against contacts with mu_t = 0.1) the grains slide.
#   dssi run experiments/elastic/periodic_sample.yaml -o out/elastic/periodic_sample
#   dssi run experiments/elastic/periodic_biaxial.yaml -o out/elastic/periodic_biaxial
name: elastic-periodic-biaxial
dt: 5.0e-5
duration: 0.6
search: {skin: 0.0006}
materials:
  # Table 2 stiffness and friction, the dashpots and EPSD rolling of biaxial.yaml
  soil: {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
particles:
  - state: {file: ../../out/elastic/periodic_sample/state.csv}
periodic:
  x: {stress: 50000, max_strain_rate: 1}
  y: {stress: [50000, {ramp: {t0: 0.05, t1: 0.15, to: 500}}], max_strain_rate: 1}
record:
  every: 0.002
  quantities: [kinetic_energy, kinetic_energy_rattlers, contacts, cell.ex, cell.ey, cell.sxx, cell.syy]
analysis:
  elastic_cell: {initial_time: 0.05, paper_young: 1.04e8, paper_poisson: 0.305}
