# The closed form's own case, for the fast variant (column_fast.yaml, run in the test suite): a
# column of twelve 1 kg disks on a fixed base, bonded so that each contact is a linear spring in
# tension and compression (k = 1e4 N/m), carrying a "foundation" disk whose mass the matrix sets,
# kicked downward at 0.01 m/s, no gravity, no damping. Its lowest mode is a discrete rod with a
# tip mass: tests/test_matrix_run.cpp computes it exactly and compares the recorded ringing.
name: foundation-column
dt: 1.0e-4
duration: 10.0
materials:
  soil: {density: 127.32395447351627, k_n: 1.0e4, bonded: true}   # 1 kg per disk of 0.05 m
particles:
  - disk: {material: soil, group: base, x: 0, y: 0, radius: 0.05, fixed: true}
  - lattice: {material: soil, group: soil, kind: rectangular, origin: [0, 0.1], columns: 1, rows: 12,
              radius: 0.05, spacing: 0.1}
  - disk: {material: soil, group: foundation, x: 0, y: 1.3, radius: 0.05, mass: 12.0, vy: -0.01}
record:
  every: 5.0e-4
  quantities: [group.foundation.uy]
analysis:
  natural_frequency: {quantity: group.foundation.uy, from: 0.0, to: 10.0}
