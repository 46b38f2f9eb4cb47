# Study 2, phase 1, in a box of flat walls: the soil sample of biaxial_sample.yaml (fig. 5,
# L_i = 0.28 m wide, Table 2 soil) rained into a box whose floor and sides are flat walls
# (engine/wall.hpp) instead of rows of 2.5 mm disks, and settled under gravity; saved for
# biaxial_flat.yaml, whose walls of the same names take over the wall contacts' history.
#   dssi run experiments/elastic/biaxial_flat_sample.yaml -o out/elastic/flat_sample
name: elastic-flat-sample
gravity: [0, -9.81]
dt: 5.0e-5
duration: 3.0
search: {skin: 0.0006}
save_state: true
stop: {kinetic_energy_ratio: 1.0e-7, after: 0.3}
materials:
  soil:     {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
  boundary: {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1}
particles:
  - random: {material: soil, group: soil, lower: [0.0002, 0.0002], upper: [0.2798, 0.49], count: 1500,
             diameter: [0.006, 0.009], seed: 2}
walls:
  - {name: floor, material: boundary, plane: {point: [0, 0], normal: [0, 1]}}
  - {name: left, material: boundary, segment: {from: [0, 0], to: [0, 0.6]}}
  - {name: right, material: boundary, segment: {from: [0.28, 0], to: [0.28, 0.6]}}
record:
  every: 0.01
  quantities: [kinetic_energy, potential_energy, contacts, group.soil.height, group.soil.width]
