# Study 2's random Table 2 sample made in a cell periodic on both axes (no walls, no gravity):
# 1,500 grains of 6-9 mm placed at random in a 0.37 m square (area fraction 0.48), squeezed by
# the cell's servo to 50 kPa on both axes (the biaxial test's confinement; the target ramped over
# 0.2 s), then held until the grains are at rest: kinetic energy below 1e-6 J, under 1e-4 of the
# work the 0.5 kPa test increment does (about 0.014 J, nearly all of it the confinement's on the
# volume change), leaving out the rattlers: grains that touch
# nothing, caged in the packing, where nothing damps them (without gravity a caged grain spun
# up by the compression spins for ever: one such grain held 99.3 % of the kinetic energy of the
# first sample made, 1.07e-3 J at 29 rad/s). Settling dashpots and EPSD rolling as in
# biaxial_sample.yaml. Saved for periodic_biaxial.yaml.
name: elastic-periodic-sample
dt: 5.0e-5
duration: 3.0
search: {skin: 0.0006}
save_state: true
stop: {kinetic_energy_below: 1.0e-6, after: 0.4, without_rattlers: true}
materials:
  soil: {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
particles:
  - random: {material: soil, group: soil, lower: [0, 0], upper: [0.37, 0.37], count: 1500,
             diameter: [0.006, 0.009], seed: 2}
periodic:
  x: {from: 0, to: 0.37, stress: {ramp: {t0: 0, t1: 0.2, to: 50000}}, max_strain_rate: 1}
  y: {from: 0, to: 0.37, stress: {ramp: {t0: 0, t1: 0.2, to: 50000}}, max_strain_rate: 1}
record:
  every: 0.01
  quantities: [kinetic_energy, kinetic_energy_rattlers, contacts, cell.lx, cell.ly, cell.sxx, cell.syy]
