# Study 2, phase 1: the soil sample of fig. 5 (L_i = 0.28 m wide), Table 2 soil, rained into a
# fixed box and settled under gravity; saved as state.csv for the biaxial test (biaxial.yaml).
#   dssi run experiments/elastic/biaxial_sample.yaml -o out/elastic/sample
name: elastic-sample
gravity: [0, -9.81]
dt: 5.0e-5              # Table 2
duration: 3.0
search: {skin: 0.0006}
save_state: true
stop: {kinetic_energy_ratio: 1.0e-7, after: 0.3}
materials:
  # settling as for the soil beds: heavier dashpots and EPSD rolling, which come to rest
  soil:     {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
  boundary: {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1}
particles:
  # the box's inner faces at x = 0 and x = 0.28; walls of D_b = 2.5 mm disks as in the paper
  - row: {material: boundary, group: bottom, start: [-0.01, -0.00125], count: 121, radius: 0.00125, fixed: true}
  - row: {material: boundary, group: left, start: [-0.00125, 0.00125], direction: [0, 1], count: 200, radius: 0.00125, fixed: true}
  - row: {material: boundary, group: right, start: [0.28125, 0.00125], direction: [0, 1], count: 200, radius: 0.00125, fixed: true}
  - random: {material: soil, group: soil, lower: [0.0002, 0.0002], upper: [0.2798, 0.49], count: 1500,
             diameter: [0.006, 0.009], seed: 2}
record:
  every: 0.01
  quantities: [kinetic_energy, potential_energy, contacts, group.soil.height, group.soil.width]
