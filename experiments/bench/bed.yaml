# Benchmark bed: 20,000 disks from a hexagonal lattice settling under gravity in a box
# of fixed disks, with friction, rolling resistance and damping. tools/bench_kernel.sh derives
# a frictionless variant from it with sed (mu_t and mu_r set to 0).
name: bench-bed
# The lattice's first row starts inside the box's floor disks (their centres 5 mm apart, radii
# 5 mm each), as it has in every measurement of docs/performance.md: kept, so that those stay
# comparable, and said here rather than refused.
allow_initial_overlap: true
gravity: [0, -9.81]
dt: 1.0e-5
steps: 2000
search: {skin: 0.002}
materials:
  soil: {density: 2500, k_n: 1.0e6, c_n: 50, k_t: 2.857e5, c_t: 25, mu_t: 0.4, mu_r: 0.1, rolling: constant}
particles:
  - box: {material: soil, group: walls, lower: [0, 0], upper: [2.0, 1.6], radius: 0.005}
  - lattice: {material: soil, group: bed, kind: hexagonal, origin: [0.005, 0.005], columns: 200,
              rows: 100, radius: 0.005, spacing: 0.01, radius_jitter: 0.1, seed: 3}
record: {every: 0.01, quantities: [kinetic_energy, contacts]}
