# The soil layer of study 3 (seed paper section 3.2, Table 2), settled once under gravity and
# saved as state.csv for the foundation scenes. Run:
#   dssi run experiments/soil_bed/table2_bed.yaml -o out/soil_bed/table2
# Choices (the paper leaves them open; see README.md): a box 0.6 m wide of fixed disks of
# D_b = 0.0025 m, 3,000 soil disks of diameter uniform in [6, 9] mm, rained from a loose random
# packing and settled until the kinetic energy is below 1e-7 of the potential energy.
# Settling uses heavier dashpots than Table 2 (zeta about 0.23 instead of 0.02) and EPSD rolling
# resistance, for the reasons measured on the Table 3 bed (table3_bed.yaml). The study loads
# this state with Table 2's stiffness and friction.
name: table2-soil-bed
thickness: 1.0
gravity: [0, -9.81]
dt: 5.0e-5              # Table 2
duration: 3.0           # at most; stops when settled
search: {skin: 0.0006}
save_state: true
stop: {kinetic_energy_ratio: 1.0e-7, after: 0.3}
materials:
  soil:     {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
  boundary: {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
pairs:
  # soil against the boundary takes the soil's (the compliant side's) contact parameters
  - {materials: [soil, boundary], k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300}
particles:
  - box: {material: boundary, group: boundary, lower: [0, 0], upper: [0.6, 0.6], radius: 0.00125}
  - random: {material: soil, group: soil, lower: [0.0005, 0.0005], upper: [0.5995, 0.42],
             count: 3000, diameter: [0.006, 0.009], seed: 1}
record:
  every: 0.005
  quantities: [kinetic_energy, potential_energy, contacts, group.soil.height]
