# A bonded hexagonal patch of 12 x 12 disks on a fixed row, dropped under gravity with no
# damping and k_t = 0, so that its critical step is exact (docs/physics.md, critical step) and
# nothing damps an instability: the scene of the dt sweep at the extremes (dt_extremes.yaml).
name: accuracy-lattice
gravity: [0, -9.81]
accuracy: 0.5
allow_unstable_dt: true
duration: 0.2
materials:
  lattice: {density: 2500, k_n: 1.0e6, bonded: true}
particles:
  - lattice: {material: lattice, group: floor, kind: hexagonal, origin: [0, 0], columns: 12, rows: 1,
              radius: 0.005, spacing: 0.01, fixed: true}
  - lattice: {material: lattice, group: patch, kind: hexagonal, origin: [0, 0.0086602540378443865],
              columns: 12, rows: 12, radius: 0.005, spacing: 0.01, shift_first_row: true}
record:
  every: 1.0e-3
  quantities: [kinetic_energy, group.patch.uy]
analysis:
  mean: {quantity: group.patch.uy, from: 0.1, to: 0.2, name: mean_settlement}
