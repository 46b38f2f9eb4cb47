# The soil layer of studies 4-6 (seed paper section 4, Table 3), settled once under gravity and
# saved as state.csv for the foundation scenes. Run:
#   dssi run experiments/soil_bed/table3_bed.yaml -o out/soil_bed/table3
# Choices (the paper leaves them open; see README.md): a box 0.6 m wide of fixed disks of
# D_b = 0.0025 m, 3,000 soil disks of diameter uniform in [6, 9] mm, rained from a loose random
# packing and settled until the kinetic energy is below 1e-7 of the potential energy.
# Settling uses heavier dashpots than Table 3 (zeta about 0.3 instead of 0.04): with Table 3's
# own values the low-friction bed (mu_t = 0.1) keeps rearranging at KE ~ 1e-5 of PE for seconds.
# Rolling resistance settles as EPSD (type C), which comes to rest; the paper's constant torque
# (type A) chatters at rest and keeps the bed at KE ~ 1e-5 of PE. The studies load this state with
# Table 3's own values: only the dashpots and the rolling model differ here.
name: table3-soil-bed
thickness: 1.0
gravity: [0, -9.81]
dt: 3.0e-5              # Table 3
duration: 3.0           # at most; stops when settled
search: {skin: 0.0006}
save_state: true
stop: {kinetic_energy_ratio: 1.0e-7, after: 0.3}
materials:
  soil:     {density: 12105, k_n: 9.0e5, k_t: 1.9e5, c_n: 400, c_t: 150, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
  boundary: {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 500, c_t: 54, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
pairs:
  # soil against the boundary takes the soil's (the compliant side's) contact parameters
  - {materials: [soil, boundary], k_n: 9.0e5, k_t: 1.9e5, c_n: 400, c_t: 150}
particles:
  - box: {material: boundary, group: boundary, lower: [0, 0], upper: [0.6, 0.6], radius: 0.00125}
  - random: {material: soil, group: soil, lower: [0.0005, 0.0005], upper: [0.5995, 0.42],
             count: 3000, diameter: [0.006, 0.009], seed: 1}
record:
  every: 0.005
  quantities: [kinetic_energy, potential_energy, contacts, group.soil.height]
